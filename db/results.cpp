// SPDX-License-Identifier: GPL-3.0-or-later
#include "db/results.h"

#include "db/database.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>

#include <cmath>
#include <numbers>

namespace armrehab::db {
namespace {

QString typeName(const QJsonValue& v) {
    switch (v.type()) {
        case QJsonValue::Null: return QStringLiteral("null");
        case QJsonValue::Bool: return QStringLiteral("a boolean");
        case QJsonValue::Double: return QStringLiteral("a number");
        case QJsonValue::String: return QStringLiteral("a string");
        case QJsonValue::Array: return QStringLiteral("an array");
        case QJsonValue::Object: return QStringLiteral("an object");
        case QJsonValue::Undefined: break;
    }
    return QStringLiteral("nothing");
}

class Reader {
public:
    explicit Reader(QString fileName) : m_file(std::move(fileName)) {}

    [[noreturn]] void fail(const QString& path, const QString& problem) const {
        throw DatabaseError(QStringLiteral("%1: %2: %3").arg(m_file, path, problem).toStdString());
    }

    double number(const QJsonValue& v, const QString& path) const {
        if (!v.isDouble()) fail(path, QStringLiteral("expected a number, got %1").arg(typeName(v)));
        return v.toDouble();
    }

    /// The first present key of `keys`, as a number, or empty.
    std::optional<double> optNumber(const QJsonObject& o, std::initializer_list<const char*> keys,
                                    const QString& path) const {
        for (const char* k : keys) {
            const QJsonValue v = o.value(QLatin1String(k));
            if (v.isUndefined() || v.isNull()) continue;
            return number(v, path + QLatin1Char('.') + QLatin1String(k));
        }
        return std::nullopt;
    }

    double reqNumber(const QJsonObject& o, std::initializer_list<const char*> keys, const QString& path) const {
        auto v = optNumber(o, keys, path);
        if (!v) fail(path, QStringLiteral("expected the key '%1', got none").arg(QLatin1String(*keys.begin())));
        return *v;
    }

    /// Empty when the joint has no data (min and max null: `rom` writes
    /// non-finite values as null when a joint was never observed).
    std::optional<JointRange> range(Joint joint, const QJsonValue& v, const QString& path) const {
        if (!v.isObject()) fail(path, QStringLiteral("expected an object, got %1").arg(typeName(v)));
        const QJsonObject o = v.toObject();
        const auto min = optNumber(o, {"min", "min_rad"}, path);
        const auto max = optNumber(o, {"max", "max_rad"}, path);
        if (!min && !max) return std::nullopt;
        if (!min || !max) fail(path, QStringLiteral("expected both min and max, got only one"));
        JointRange r;
        r.joint = joint;
        r.minRad = *min;
        r.maxRad = *max;
        const auto given = optNumber(o, {"range", "range_rad"}, path);
        r.rangeRad = given ? *given : r.maxRad - r.minRad;
        return r;
    }

    std::vector<JointRange> joints(const QJsonValue& v, const QString& path) const {
        std::vector<JointRange> out;
        if (v.isObject()) {
            const QJsonObject o = v.toObject();
            for (auto it = o.begin(); it != o.end(); ++it) {
                const auto joint = jointFromName(it.key());
                if (!joint) continue;  // extra keys are ignored (contract)
                if (auto r = range(*joint, it.value(), path + QLatin1Char('.') + it.key())) out.push_back(*r);
            }
        } else if (v.isArray()) {
            const QJsonArray a = v.toArray();
            for (qsizetype i = 0; i < a.size(); ++i) {
                const QString p = QStringLiteral("%1[%2]").arg(path).arg(i);
                if (!a[i].isObject()) fail(p, QStringLiteral("expected an object, got %1").arg(typeName(a[i])));
                const QJsonValue name = a[i].toObject().value(QLatin1String("joint"));
                const auto joint = jointFromName(name.toString());
                if (!joint) {
                    fail(p + QStringLiteral(".joint"),
                         QStringLiteral("expected q1..q5 or a joint name, got '%1'").arg(name.toString()));
                }
                if (auto r = range(*joint, a[i], p)) out.push_back(*r);
            }
        } else if (!v.isUndefined() && !v.isNull()) {
            fail(path, QStringLiteral("expected an object or an array, got %1").arg(typeName(v)));
        }
        return out;
    }

private:
    QString m_file;
};

int lineOfOffset(const QByteArray& text, int offset) {
    int line = 1;
    for (int i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') ++line;
    }
    return line;
}

}  // namespace

QString jointName(Joint joint) {
    switch (joint) {
        case Joint::ShoulderAbduction: return QStringLiteral("shoulder_abduction");
        case Joint::ShoulderFlexion: return QStringLiteral("shoulder_flexion");
        case Joint::ShoulderRotation: return QStringLiteral("shoulder_rotation");
        case Joint::ElbowFlexion: return QStringLiteral("elbow_flexion");
        case Joint::ForearmPronation: return QStringLiteral("forearm_pronation");
    }
    return {};
}

std::optional<Joint> jointFromName(const QString& name) {
    static const QString kModelNames[] = {QStringLiteral("q1"), QStringLiteral("q2"), QStringLiteral("q3"),
                                          QStringLiteral("q4"), QStringLiteral("q5")};
    for (std::size_t i = 0; i < std::size(kAllJoints); ++i) {
        if (name == kModelNames[i] || name == jointName(kAllJoints[i])) return kAllJoints[i];
    }
    return std::nullopt;
}

TrialResults parseRomJson(const QByteArray& json, const QString& fileName) {
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError) {
        throw DatabaseError(QStringLiteral("%1: line %2: not valid JSON: %3")
                                .arg(fileName)
                                .arg(lineOfOffset(json, error.offset))
                                .arg(error.errorString())
                                .toStdString());
    }
    const Reader r(fileName);
    if (!doc.isObject()) r.fail(QStringLiteral("top level"), QStringLiteral("expected an object, got an array"));
    const QJsonObject root = doc.object();
    const QJsonValue format = root.value(QLatin1String("format"));
    if (!format.isUndefined() && format.toString() != QLatin1String("armrehab-rom")) {
        r.fail(QStringLiteral("format"), QStringLiteral("expected \"armrehab-rom\", got %1").arg(typeName(format)));
    }
    TrialResults out;
    out.source = fileName;
    const QJsonValue jointsValue = root.contains(QLatin1String("joints")) ? root.value(QLatin1String("joints"))
                                                                          : root.value(QLatin1String("rom"));
    out.rom = r.joints(jointsValue, QStringLiteral("joints"));
    if (out.rom.empty()) {
        r.fail(QStringLiteral("joints"), QStringLiteral("expected the ROM of at least one joint (q1..q5), got none"));
    }

    const QJsonValue movements = root.value(QLatin1String("movements"));
    // `rom` writes the count under "movements" and the detail under "per_movement".
    const QJsonValue detail = root.contains(QLatin1String("per_movement")) ? root.value(QLatin1String("per_movement"))
                                                                            : movements;
    if (detail.isArray()) {
        const QJsonArray a = detail.toArray();
        for (qsizetype i = 0; i < a.size(); ++i) {
            const QString p = QStringLiteral("%1[%2]")
                                  .arg(detail == movements ? QStringLiteral("movements") : QStringLiteral("per_movement"))
                                  .arg(i);
            if (!a[i].isObject()) r.fail(p, QStringLiteral("expected an object, got %1").arg(typeName(a[i])));
            const QJsonObject m = a[i].toObject();
            MovementResult mr;
            mr.index = static_cast<int>(i);
            mr.tStartS = r.optNumber(m, {"start", "t_start", "t_start_s"}, p);
            mr.tEndS = r.optNumber(m, {"end", "t_end", "t_end_s"}, p);
            if (auto t = r.optNumber(m, {"target", "target_index"}, p)) mr.targetIndex = static_cast<int>(*t);
            mr.maxShoulderDisplacementM =
                r.optNumber(m, {"max_shoulder_displacement_m", "max_shoulder_displacement", "shoulder_displacement_m"}, p);
            mr.rom = r.joints(m.value(QLatin1String("joints")), p + QStringLiteral(".joints"));
            out.movements.push_back(std::move(mr));
        }
        out.movementsDetected = static_cast<int>(a.size());
    }
    if (movements.isDouble()) {
        out.movementsDetected = static_cast<int>(r.number(movements, QStringLiteral("movements")));
    } else if (auto n = r.optNumber(root, {"movements_detected", "num_movements", "movement_count"},
                                    QStringLiteral("top level"))) {
        out.movementsDetected = static_cast<int>(*n);
    } else if (!detail.isArray()) {
        r.fail(QStringLiteral("movements"), QStringLiteral("expected the number of movements, got %1")
                                                .arg(typeName(movements)));
    }
    out.maxShoulderDisplacementM = r.optNumber(
        root, {"max_shoulder_displacement_m", "shoulder_displacement_max_m", "max_shoulder_displacement"},
        QStringLiteral("top level"));

    const QJsonValue events = root.contains(QLatin1String("compensation_events"))
                                  ? root.value(QLatin1String("compensation_events"))
                                  : root.value(QLatin1String("compensation"));
    if (events.isArray()) {
        const QJsonArray a = events.toArray();
        for (qsizetype i = 0; i < a.size(); ++i) {
            const QString p = QStringLiteral("compensation_events[%1]").arg(i);
            if (!a[i].isObject()) r.fail(p, QStringLiteral("expected an object, got %1").arg(typeName(a[i])));
            const QJsonObject e = a[i].toObject();
            CompensationEvent ce;
            ce.tStartS = r.reqNumber(e, {"start", "t_start", "t_start_s"}, p);
            ce.tEndS = r.reqNumber(e, {"end", "t_end", "t_end_s"}, p);
            ce.peakDisplacementM = r.reqNumber(e, {"peak_displacement_m", "peak_displacement", "peak_m", "peak"}, p);
            // `rom` numbers movements from 1 ("movement"); the database from 0.
            if (auto m = r.optNumber(e, {"movement_index"}, p)) {
                ce.movementIndex = static_cast<int>(*m);
            } else if (auto m1 = r.optNumber(e, {"movement"}, p)) {
                ce.movementIndex = static_cast<int>(*m1) - 1;
            }
            out.compensationEvents.push_back(ce);
        }
    } else if (!events.isUndefined() && !events.isNull()) {
        r.fail(QStringLiteral("compensation_events"),
               QStringLiteral("expected an array, got %1").arg(typeName(events)));
    }
    validateTrialResults(out, fileName);
    return out;
}

void validateTrialResults(const TrialResults& results, const QString& context) {
    auto fail = [&](const QString& what) { throw DatabaseError((context + QStringLiteral(": ") + what).toStdString()); };
    auto checkRanges = [&](const std::vector<JointRange>& rom, const QString& where) {
        for (const JointRange& j : rom) {
            const QString name = where + jointName(j.joint);
            if (!std::isfinite(j.minRad) || !std::isfinite(j.maxRad) || !std::isfinite(j.rangeRad)) {
                fail(name + QStringLiteral(": expected finite angles, got NaN or infinity"));
            }
            if (j.maxRad < j.minRad || j.rangeRad < 0.0) {
                fail(QStringLiteral("%1: expected min <= max and range >= 0, got min %2, max %3, range %4 rad")
                         .arg(name)
                         .arg(j.minRad)
                         .arg(j.maxRad)
                         .arg(j.rangeRad));
            }
            // Joint angles beyond ±2π are not anatomical; most likely degrees.
            if (std::abs(j.minRad) > 2.0 * std::numbers::pi || std::abs(j.maxRad) > 2.0 * std::numbers::pi) {
                fail(QStringLiteral("%1: expected radians within ±2π, got min %2, max %3 (degrees?)")
                         .arg(name)
                         .arg(j.minRad)
                         .arg(j.maxRad));
            }
        }
    };
    checkRanges(results.rom, QStringLiteral("joints."));
    for (const MovementResult& m : results.movements) {
        checkRanges(m.rom, QStringLiteral("movements[%1].joints.").arg(m.index));
    }
    if (results.movementsDetected < 0) {
        fail(QStringLiteral("expected a movement count >= 0, got %1").arg(results.movementsDetected));
    }
    if (results.maxShoulderDisplacementM &&
        (!std::isfinite(*results.maxShoulderDisplacementM) || *results.maxShoulderDisplacementM < 0.0)) {
        fail(QStringLiteral("expected a shoulder displacement >= 0 m, got %1").arg(*results.maxShoulderDisplacementM));
    }
    for (std::size_t i = 0; i < results.compensationEvents.size(); ++i) {
        const CompensationEvent& e = results.compensationEvents[i];
        if (!(e.tEndS >= e.tStartS) || !std::isfinite(e.peakDisplacementM) || e.peakDisplacementM < 0.0) {
            fail(QStringLiteral("compensation_events[%1]: expected start <= end and a peak >= 0 m, got %2..%3 s, "
                                "peak %4 m")
                     .arg(i)
                     .arg(e.tStartS)
                     .arg(e.tEndS)
                     .arg(e.peakDisplacementM));
        }
    }
}

}  // namespace armrehab::db
