// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Sensors, their pairings to body sites on a workstation, and per-sensor
// calibrations (issue 13; tables of schema migration 2: sensors,
// sensor_pairings, calibrations). The pairing wizard offers the remembered
// pairings first; the self-checks (magnetometer hard/soft iron, gyroscope
// bias) are stored per sensor with date and performer, so they can be reused
// for a few days. Writes are audited (entity "sensor"/"calibration", no patient).
//
// One SensorStore per connection and thread, like Repository.

#include "db/audit.h"
#include "db/database.h"

#include <QDateTime>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace armrehab::db {

struct SensorRecord {
    qint64 id = 0;
    QString kind;      ///< "shimmer3", "robot"
    QString serial;    ///< unique: Bluetooth MAC, serial path or robot endpoint
    QString label;     ///< e.g. "Shimmer3-5E2A"
    QString firmware;  ///< e.g. "LogAndStream 0.16.13"
    QDateTime createdAt;
};

struct SensorPairing {
    qint64 id = 0;
    SensorRecord sensor;
    QString workstation;  ///< host name of the workstation
    QString bodySite;     ///< "upper_arm", "shoulder", "robot"
    QDateTime pairedAt;
};

struct StoredCalibration {
    qint64 id = 0;
    qint64 sensorId = 0;
    QString kind;  ///< "marg_self_check" (mag + gyro), "acc_six_position"
    QDateTime performedAt;
    std::optional<qint64> performedBy;
    QJsonObject data;
};

class SensorStore {
public:
    SensorStore(const Database& db, Actor actor) : m_db(db), m_actor(std::move(actor)) {}

    /// Inserts the sensor or updates its label and firmware (serial is the key).
    /// @throws DatabaseError for an empty kind or serial ("expected a non-empty serial, got ''").
    qint64 upsertSensor(const QString& kind, const QString& serial, const QString& label = {},
                        const QString& firmware = {});
    std::optional<SensorRecord> sensorBySerial(const QString& serial) const;

    /// Pairs `sensorId` to `bodySite` on `workstation`; the site's previous
    /// pairing there (and the sensor's pairing to any other site there) ends now.
    qint64 pair(qint64 sensorId, const QString& workstation, const QString& bodySite);
    /// Current pairings of a workstation, newest first.
    std::vector<SensorPairing> pairings(const QString& workstation) const;

    /// Stores one calibration of a sensor. @throws DatabaseError for an unknown sensor.
    qint64 addCalibration(qint64 sensorId, const QString& kind, const QJsonObject& data);
    /// The newest calibration of that kind, if any, no older than `maxAgeDays` (< 0: any age).
    std::optional<StoredCalibration> latestCalibration(qint64 sensorId, const QString& kind,
                                                       double maxAgeDays = -1.0) const;

private:
    const Database& m_db;
    Actor m_actor;
};

}  // namespace armrehab::db
