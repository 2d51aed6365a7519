// SPDX-License-Identifier: GPL-3.0-or-later
#include "db/sensor_store.h"

#include <QJsonDocument>
#include <QSqlQuery>

namespace armrehab::db {
namespace {

const QString kSensorColumns = QStringLiteral("s.id, s.kind, s.serial, s.label, s.firmware, s.created_at");

SensorRecord readSensor(const QSqlQuery& q, int first) {
    SensorRecord s;
    s.id = q.value(first).toLongLong();
    s.kind = q.value(first + 1).toString();
    s.serial = q.value(first + 2).toString();
    s.label = q.value(first + 3).toString();
    s.firmware = q.value(first + 4).toString();
    s.createdAt = timestampFromColumn(q.value(first + 5));
    return s;
}

QVariant optionalId(const std::optional<qint64>& id) { return id ? QVariant(*id) : QVariant(QMetaType(QMetaType::LongLong)); }

}  // namespace

qint64 SensorStore::upsertSensor(const QString& kind, const QString& serial, const QString& label,
                                 const QString& firmware) {
    if (kind.trimmed().isEmpty())
        throw DatabaseError(QStringLiteral("sensor: expected a non-empty kind, got '%1'").arg(kind).toStdString());
    if (serial.trimmed().isEmpty())
        throw DatabaseError(QStringLiteral("sensor: expected a non-empty serial, got '%1'").arg(serial).toStdString());
    Transaction tx(m_db);
    qint64 id = 0;
    if (const auto existing = sensorBySerial(serial)) {
        id = existing->id;
        m_db.exec(QStringLiteral("UPDATE sensors SET kind = ?, label = ?, firmware = ? WHERE id = ?"),
                  {kind, label.isEmpty() ? existing->label : label,
                   firmware.isEmpty() ? existing->firmware : firmware, id});
        writeAudit(m_db, m_actor, QStringLiteral("update"), QStringLiteral("sensor"), id, std::nullopt);
    } else {
        id = m_db.insert(QStringLiteral("INSERT INTO sensors (kind, serial, label, firmware, created_at) "
                                        "VALUES (?, ?, ?, ?, ?) RETURNING id"),
                         {kind, serial, label, firmware, nowUtcText()});
        writeAudit(m_db, m_actor, QStringLiteral("create"), QStringLiteral("sensor"), id, std::nullopt);
    }
    tx.commit();
    return id;
}

std::optional<SensorRecord> SensorStore::sensorBySerial(const QString& serial) const {
    QSqlQuery q = m_db.exec(QStringLiteral("SELECT ") + kSensorColumns + QStringLiteral(" FROM sensors s WHERE s.serial = ?"),
                            {serial});
    if (!q.next()) return std::nullopt;
    return readSensor(q, 0);
}

qint64 SensorStore::pair(qint64 sensorId, const QString& workstation, const QString& bodySite) {
    Transaction tx(m_db);
    if (m_db.scalar(QStringLiteral("SELECT COUNT(*) FROM sensors WHERE id = ?"), {sensorId}).toInt() == 0)
        throw DatabaseError(QStringLiteral("pairing: expected an existing sensor id, got %1").arg(sensorId).toStdString());
    const QString now = nowUtcText();
    m_db.exec(QStringLiteral("UPDATE sensor_pairings SET unpaired_at = ? WHERE workstation = ? AND unpaired_at IS NULL "
                             "AND (body_site = ? OR sensor_id = ?)"),
              {now, workstation, bodySite, sensorId});
    const qint64 id = m_db.insert(QStringLiteral("INSERT INTO sensor_pairings (sensor_id, workstation, body_site, paired_at) "
                                                 "VALUES (?, ?, ?, ?) RETURNING id"),
                                  {sensorId, workstation, bodySite, now});
    writeAudit(m_db, m_actor, QStringLiteral("pair"), QStringLiteral("sensor"), sensorId, std::nullopt,
               QStringLiteral("%1 on %2").arg(bodySite, workstation));
    tx.commit();
    return id;
}

std::vector<SensorPairing> SensorStore::pairings(const QString& workstation) const {
    QSqlQuery q = m_db.exec(QStringLiteral("SELECT p.id, p.workstation, p.body_site, p.paired_at, ") + kSensorColumns +
                                QStringLiteral(" FROM sensor_pairings p JOIN sensors s ON s.id = p.sensor_id "
                                               "WHERE p.workstation = ? AND p.unpaired_at IS NULL "
                                               "ORDER BY p.paired_at DESC, p.id DESC"),
                            {workstation});
    std::vector<SensorPairing> out;
    while (q.next()) {
        SensorPairing p;
        p.id = q.value(0).toLongLong();
        p.workstation = q.value(1).toString();
        p.bodySite = q.value(2).toString();
        p.pairedAt = timestampFromColumn(q.value(3));
        p.sensor = readSensor(q, 4);
        out.push_back(p);
    }
    return out;
}

qint64 SensorStore::addCalibration(qint64 sensorId, const QString& kind, const QJsonObject& data) {
    Transaction tx(m_db);
    if (m_db.scalar(QStringLiteral("SELECT COUNT(*) FROM sensors WHERE id = ?"), {sensorId}).toInt() == 0)
        throw DatabaseError(
            QStringLiteral("calibration: expected an existing sensor id, got %1").arg(sensorId).toStdString());
    const qint64 id = m_db.insert(
        QStringLiteral("INSERT INTO calibrations (sensor_id, kind, performed_at, performed_by, data_json) "
                       "VALUES (?, ?, ?, ?, ?) RETURNING id"),
        {sensorId, kind, nowUtcText(), optionalId(m_actor.userId),
         QString::fromUtf8(QJsonDocument(data).toJson(QJsonDocument::Compact))});
    writeAudit(m_db, m_actor, QStringLiteral("create"), QStringLiteral("calibration"), id, std::nullopt, kind);
    tx.commit();
    return id;
}

std::optional<StoredCalibration> SensorStore::latestCalibration(qint64 sensorId, const QString& kind,
                                                                double maxAgeDays) const {
    QSqlQuery q = m_db.exec(QStringLiteral("SELECT id, sensor_id, kind, performed_at, performed_by, data_json "
                                           "FROM calibrations WHERE sensor_id = ? AND kind = ? "
                                           "ORDER BY performed_at DESC, id DESC"),
                            {sensorId, kind});
    if (!q.next()) return std::nullopt;
    StoredCalibration c;
    c.id = q.value(0).toLongLong();
    c.sensorId = q.value(1).toLongLong();
    c.kind = q.value(2).toString();
    c.performedAt = timestampFromColumn(q.value(3));
    if (!q.value(4).isNull()) c.performedBy = q.value(4).toLongLong();
    c.data = QJsonDocument::fromJson(q.value(5).toString().toUtf8()).object();
    if (maxAgeDays >= 0.0 &&
        static_cast<double>(c.performedAt.secsTo(QDateTime::currentDateTimeUtc())) > maxAgeDays * 86400.0)
        return std::nullopt;
    return c;
}

}  // namespace armrehab::db
