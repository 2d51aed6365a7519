// SPDX-License-Identifier: GPL-3.0-or-later
#include "db/session_import.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace armrehab::db {
namespace {

class MetaReader {
public:
    explicit MetaReader(QString file) : m_file(std::move(file)) {}

    [[noreturn]] void fail(const QString& key, const QString& problem) const {
        throw DatabaseError(QStringLiteral("%1: %2: %3").arg(m_file, key, problem).toStdString());
    }

    QJsonObject object(const QJsonObject& parent, const QString& key, const QString& path) const {
        const QJsonValue v = parent.value(key);
        if (!v.isObject()) fail(path, QStringLiteral("expected an object, got %1").arg(describe(v)));
        return v.toObject();
    }

    double number(const QJsonObject& parent, const QString& key, const QString& path) const {
        const QJsonValue v = parent.value(key);
        if (!v.isDouble()) fail(path, QStringLiteral("expected a number, got %1").arg(describe(v)));
        return v.toDouble();
    }

    void matrix(const QJsonObject& parent, const QString& key, int n) const {
        const QJsonValue v = parent.value(key);
        const QString expected = QStringLiteral("expected a row-major %1x%1 array of numbers").arg(n);
        if (!v.isArray() || v.toArray().size() != n) fail(key, expected + QStringLiteral(", got %1").arg(describe(v)));
        const QJsonArray rows = v.toArray();
        for (int r = 0; r < n; ++r) {
            if (!rows[r].isArray() || rows[r].toArray().size() != n) {
                fail(QStringLiteral("%1[%2]").arg(key).arg(r), expected + QStringLiteral(", got %1").arg(describe(rows[r])));
            }
            for (const QJsonValue& x : rows[r].toArray()) {
                if (!x.isDouble()) fail(QStringLiteral("%1[%2]").arg(key).arg(r), expected);
            }
        }
    }

    void interval(const QJsonObject& root, const QString& key) const {
        const QJsonObject o = object(root, key, key);
        const double t0 = number(o, QStringLiteral("t_start"), key + QStringLiteral(".t_start"));
        const double t1 = number(o, QStringLiteral("t_end"), key + QStringLiteral(".t_end"));
        if (!(t1 > t0)) fail(key, QStringLiteral("expected t_start < t_end, got %1 .. %2 s").arg(t0).arg(t1));
        matrix(o, key == QLatin1String("marg_dock") ? QStringLiteral("R_r_m") : QStringLiteral("R_r_s0"), 3);
    }

    static QString describe(const QJsonValue& v) {
        switch (v.type()) {
            case QJsonValue::Null: return QStringLiteral("null");
            case QJsonValue::Bool: return QStringLiteral("a boolean");
            case QJsonValue::Double: return QStringLiteral("the number %1").arg(v.toDouble());
            case QJsonValue::String: return QStringLiteral("the string '%1'").arg(v.toString());
            case QJsonValue::Array: return QStringLiteral("an array of %1").arg(v.toArray().size());
            case QJsonValue::Object: return QStringLiteral("an object");
            case QJsonValue::Undefined: break;
        }
        return QStringLiteral("nothing");
    }

private:
    QString m_file;
};

}  // namespace

SessionMeta readSessionMeta(const QString& metaFile) {
    QFile file(metaFile);
    if (!file.open(QIODevice::ReadOnly)) {
        throw DatabaseError(QStringLiteral("%1: cannot read: %2").arg(metaFile, file.errorString()).toStdString());
    }
    const QByteArray text = file.readAll();
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(text, &error);
    if (error.error != QJsonParseError::NoError) {
        const int line = static_cast<int>(text.left(error.offset).count('\n')) + 1;
        throw DatabaseError(QStringLiteral("%1: line %2: not valid JSON: %3")
                                .arg(metaFile)
                                .arg(line)
                                .arg(error.errorString())
                                .toStdString());
    }
    const MetaReader r(metaFile);
    if (!doc.isObject()) r.fail(QStringLiteral("top level"), QStringLiteral("expected an object"));
    const QJsonObject root = doc.object();
    if (root.value(QLatin1String("format")).toString() != QLatin1String("armrehab-session")) {
        r.fail(QStringLiteral("format"), QStringLiteral("expected \"armrehab-session\", got %1")
                                             .arg(MetaReader::describe(root.value(QLatin1String("format")))));
    }
    if (root.value(QLatin1String("version")).toInt(-1) != 1 || !root.value(QLatin1String("version")).isDouble()) {
        r.fail(QStringLiteral("version"),
               QStringLiteral("expected 1, got %1").arg(MetaReader::describe(root.value(QLatin1String("version")))));
    }
    SessionMeta meta;
    const QJsonObject subject = r.object(root, QStringLiteral("subject"), QStringLiteral("subject"));
    meta.upperArmLengthM =
        r.number(subject, QStringLiteral("upper_arm_length_m"), QStringLiteral("subject.upper_arm_length_m"));
    meta.forearmLengthM =
        r.number(subject, QStringLiteral("forearm_length_m"), QStringLiteral("subject.forearm_length_m"));
    for (const auto& [key, value] : {std::pair{"subject.upper_arm_length_m", meta.upperArmLengthM},
                                     std::pair{"subject.forearm_length_m", meta.forearmLengthM}}) {
        if (!(value > 0.0 && value < 1.0)) {
            r.fail(QLatin1String(key), QStringLiteral("expected a length in metres in (0, 1), got %1").arg(value));
        }
    }
    meta.side = subject.value(QLatin1String("side")).toString();
    if (meta.side != QLatin1String("left") && meta.side != QLatin1String("right")) {
        r.fail(QStringLiteral("subject.side"), QStringLiteral("expected \"left\" or \"right\", got %1")
                                                   .arg(MetaReader::describe(subject.value(QLatin1String("side")))));
    }
    r.matrix(root, QStringLiteral("T_ee_w"), 4);
    r.matrix(root, QStringLiteral("R_e_acc"), 3);
    r.interval(root, QStringLiteral("marg_dock"));
    r.interval(root, QStringLiteral("reference_pose"));
    const QJsonValue exercise = root.value(QLatin1String("exercise"));
    if (exercise.isObject()) {
        meta.exerciseKind = exercise.toObject().value(QLatin1String("kind")).toString();
        const QJsonValue m = exercise.toObject().value(QLatin1String("movements"));
        if (m.isDouble()) {
            if (m.toDouble() < 0 || m.toDouble() != static_cast<double>(m.toInt())) {
                r.fail(QStringLiteral("exercise.movements"),
                       QStringLiteral("expected a whole number >= 0, got %1").arg(m.toDouble()));
            }
            meta.plannedMovements = m.toInt();
        }
    } else if (!exercise.isUndefined() && !exercise.isNull()) {
        r.fail(QStringLiteral("exercise"), QStringLiteral("expected an object, got %1").arg(MetaReader::describe(exercise)));
    }
    const QJsonValue restraint = root.value(QLatin1String("trunk_restraint"));
    if (restraint.isBool()) {
        meta.trunkRestraint = restraint.toBool();
    } else if (!restraint.isUndefined() && !restraint.isNull()) {
        r.fail(QStringLiteral("trunk_restraint"),
               QStringLiteral("expected true or false, got %1").arg(MetaReader::describe(restraint)));
    }
    const QJsonValue recorded = root.value(QLatin1String("recorded_at"));
    if (recorded.isString()) {
        meta.recordedAt = QDateTime::fromString(recorded.toString(), Qt::ISODateWithMs);
        if (!meta.recordedAt.isValid()) {
            r.fail(QStringLiteral("recorded_at"),
                   QStringLiteral("expected an ISO 8601 date and time, got '%1'").arg(recorded.toString()));
        }
    }
    return meta;
}

SessionImportResult importSessionFolder(Repository& repository, const QString& sessionDir, const QString& recordNumber,
                                        const SessionImportOptions& options) {
    const QFileInfo dirInfo(sessionDir);
    if (!dirInfo.isDir()) {
        throw DatabaseError(
            QStringLiteral("%1: expected a session folder, got %2")
                .arg(sessionDir, dirInfo.exists() ? QStringLiteral("a file") : QStringLiteral("nothing"))
                .toStdString());
    }
    const QDir dir(dirInfo.canonicalFilePath());
    SessionImportResult result;
    result.metaFile = dir.filePath(QStringLiteral("meta.json"));
    if (!QFileInfo::exists(result.metaFile)) {
        throw DatabaseError(
            QStringLiteral("%1: missing; expected a session folder (shared/spec/session-format.md)").arg(result.metaFile).toStdString());
    }
    const SessionMeta meta = readSessionMeta(result.metaFile);
    for (const char* stream : {"robot.csv", "arm_acc.csv", "shoulder_marg.csv"}) {
        if (!QFileInfo(dir.filePath(QLatin1String(stream))).isFile()) {
            throw DatabaseError(QStringLiteral("%1: missing; a session folder holds robot.csv, arm_acc.csv and "
                                               "shoulder_marg.csv")
                                    .arg(dir.filePath(QLatin1String(stream)))
                                    .toStdString());
        }
    }
    std::optional<TrialResults> results;
    const QString resultsFile = dir.filePath(options.resultsFileName);
    if (QFileInfo(resultsFile).isFile()) {
        QFile f(resultsFile);
        if (!f.open(QIODevice::ReadOnly)) {
            throw DatabaseError(QStringLiteral("%1: cannot read: %2").arg(resultsFile, f.errorString()).toStdString());
        }
        results = parseRomJson(f.readAll(), resultsFile);
        result.resultsFile = resultsFile;
    }

    const Database& db = repository.database();
    Transaction tx(db);
    const auto patient = repository.findPatientByRecordNumber(recordNumber);
    if (!patient) {
        throw NotFoundError(QStringLiteral("no patient with record number '%1'; add the patient first "
                                           "(armrehab-cli db add-patient)")
                                .arg(recordNumber)
                                .toStdString());
    }
    if (const auto existing = repository.findSessionByFolder(dir.absolutePath())) {
        // Registered earlier without results and rom.json has appeared since:
        // add the results to the existing trial instead of refusing.
        const QVariant trialId = db.scalar(
            QStringLiteral("SELECT t.id FROM trials t JOIN sessions s ON s.id = t.session_id WHERE s.id = ? "
                           "AND s.patient_id = ? AND t.trial_index = 0 AND NOT EXISTS "
                           "(SELECT 1 FROM trial_results r WHERE r.trial_id = t.id)"),
            {*existing, patient->id});
        if (!results || trialId.isNull()) {
            throw DatabaseError(QStringLiteral("%1 is already registered as session %2")
                                    .arg(dir.absolutePath())
                                    .arg(*existing)
                                    .toStdString());
        }
        results->source = QFileInfo(resultsFile).fileName();
        repository.storeTrialResults(trialId.toLongLong(), *results);
        tx.commit();
        result.patientId = patient->id;
        result.sessionId = *existing;
        result.trialId = trialId.toLongLong();
        result.resultsImported = true;
        return result;
    }
    Session session;
    session.patientId = patient->id;
    session.therapistId = options.therapistId;
    session.startedAt = meta.recordedAt.isValid() ? meta.recordedAt.toUTC()
                                                  : QFileInfo(result.metaFile).lastModified().toUTC();
    session.armSide = meta.side;
    session.recordingFolder = dir.absolutePath();
    session.devices = {{std::nullopt, QStringLiteral("robot"), QStringLiteral("end-effector pose (robot.csv)")},
                       {std::nullopt, QStringLiteral("upper_arm_acc"), QStringLiteral("upper-arm accelerometer (arm_acc.csv)")},
                       {std::nullopt, QStringLiteral("shoulder_marg"), QStringLiteral("shoulder MARG (shoulder_marg.csv)")}};
    // addSession/addTrial/storeTrialResults join this transaction: the import
    // is all or nothing.
    result.patientId = patient->id;
    result.sessionId = repository.addSession(session);
    Trial trial;
    trial.sessionId = result.sessionId;
    trial.trialIndex = 0;
    trial.trunkRestraint = options.trunkRestraint.value_or(meta.trunkRestraint.value_or(false));
    trial.exerciseKind = meta.exerciseKind;
    trial.plannedMovements = meta.plannedMovements;
    result.trialId = repository.addTrial(trial);
    if (results) {
        results->source = QFileInfo(resultsFile).fileName();
        repository.storeTrialResults(result.trialId, *results);
        result.resultsImported = true;
    }
    tx.commit();
    return result;
}

}  // namespace armrehab::db
