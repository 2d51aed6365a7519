// SPDX-License-Identifier: GPL-3.0-or-later
// Sensors, pairings and per-sensor calibrations (issue 13) on both engines:
// a pairing replaces the site's previous one, remembered pairings come newest
// first per workstation, calibrations round-trip and age out, bad input is refused.
#include "db/sensor_store.h"

#include "test_support.h"

#include <QJsonArray>
#include <QSqlQuery>

using namespace armrehab::db;
using armrehab::test::EngineTest;

namespace {

class SensorStoreTest : public EngineTest {};

TEST_P(SensorStoreTest, a_sensor_is_stored_once_per_serial_and_updated) {
    const Database db = openMigrated();
    SensorStore store(db, Actor::tool(QStringLiteral("tester")));
    const qint64 a = store.upsertSensor(QStringLiteral("shimmer3"), QStringLiteral("00:06:66:AA:BB:01"),
                                        QStringLiteral("Shimmer3-BB01"));
    const qint64 b = store.upsertSensor(QStringLiteral("shimmer3"), QStringLiteral("00:06:66:AA:BB:01"), {},
                                        QStringLiteral("LogAndStream 0.16.13"));
    EXPECT_EQ(a, b);
    const auto s = store.sensorBySerial(QStringLiteral("00:06:66:AA:BB:01"));
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(s->label, QStringLiteral("Shimmer3-BB01"));  // kept when not given
    EXPECT_EQ(s->firmware, QStringLiteral("LogAndStream 0.16.13"));
    EXPECT_EQ(db.scalar(QStringLiteral("SELECT COUNT(*) FROM sensors")).toInt(), 1);
    EXPECT_THROW(store.upsertSensor(QStringLiteral("shimmer3"), QStringLiteral("  ")), DatabaseError);
    EXPECT_FALSE(store.sensorBySerial(QStringLiteral("nope")).has_value());
}

TEST_P(SensorStoreTest, a_new_pairing_ends_the_sites_previous_one_on_that_workstation_only) {
    const Database db = openMigrated();
    SensorStore store(db, Actor::tool(QStringLiteral("tester")));
    const qint64 u1 = store.upsertSensor(QStringLiteral("shimmer3"), QStringLiteral("/dev/rfcomm0"));
    const qint64 u2 = store.upsertSensor(QStringLiteral("shimmer3"), QStringLiteral("/dev/rfcomm1"));
    const qint64 u3 = store.upsertSensor(QStringLiteral("shimmer3"), QStringLiteral("/dev/rfcomm2"));
    store.pair(u1, QStringLiteral("ws-a"), QStringLiteral("upper_arm"));
    store.pair(u2, QStringLiteral("ws-a"), QStringLiteral("shoulder"));
    store.pair(u3, QStringLiteral("ws-b"), QStringLiteral("upper_arm"));
    // u2 moves to the upper arm on ws-a: u1's pairing and u2's shoulder pairing end.
    store.pair(u2, QStringLiteral("ws-a"), QStringLiteral("upper_arm"));
    const auto a = store.pairings(QStringLiteral("ws-a"));
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0].sensor.id, u2);
    EXPECT_EQ(a[0].bodySite, QStringLiteral("upper_arm"));
    EXPECT_EQ(a[0].sensor.serial, QStringLiteral("/dev/rfcomm1"));
    const auto b = store.pairings(QStringLiteral("ws-b"));
    ASSERT_EQ(b.size(), 1u);
    EXPECT_EQ(b[0].sensor.id, u3);
    // History is kept: four pairings were made, three ended or current elsewhere.
    EXPECT_EQ(db.scalar(QStringLiteral("SELECT COUNT(*) FROM sensor_pairings")).toInt(), 4);
    EXPECT_THROW(store.pair(999, QStringLiteral("ws-a"), QStringLiteral("shoulder")), DatabaseError);
}

TEST_P(SensorStoreTest, calibrations_round_trip_newest_first_and_age_out) {
    const Database db = openMigrated();
    SensorStore store(db, Actor::tool(QStringLiteral("tester")));
    const qint64 id = store.upsertSensor(QStringLiteral("shimmer3"), QStringLiteral("00:06:66:AA:BB:02"));
    EXPECT_FALSE(store.latestCalibration(id, QStringLiteral("marg_self_check")).has_value());
    QJsonObject first{{QStringLiteral("mag_hard_iron_uT"), QJsonArray{1.0, 2.0, 3.0}}};
    QJsonObject second{{QStringLiteral("mag_hard_iron_uT"), QJsonArray{14.25, -9.5, 22.125}}};
    store.addCalibration(id, QStringLiteral("marg_self_check"), first);
    const qint64 c2 = store.addCalibration(id, QStringLiteral("marg_self_check"), second);
    const auto c = store.latestCalibration(id, QStringLiteral("marg_self_check"), 7.0);
    ASSERT_TRUE(c.has_value());
    EXPECT_EQ(c->id, c2);
    EXPECT_EQ(c->data, second);
    EXPECT_FALSE(c->performedBy.has_value());  // a tool actor has no users row
    EXPECT_LT(std::abs(c->performedAt.secsTo(QDateTime::currentDateTimeUtc())), 60);
    // Ten days old: not reusable with a 7-day limit, still there without one.
    db.exec(QStringLiteral("UPDATE calibrations SET performed_at = ? WHERE id = ?"),
            {timestampText(QDateTime::currentDateTimeUtc().addDays(-10)), c2});
    db.exec(QStringLiteral("DELETE FROM calibrations WHERE id <> ?"), {c2});
    EXPECT_FALSE(store.latestCalibration(id, QStringLiteral("marg_self_check"), 7.0).has_value());
    EXPECT_TRUE(store.latestCalibration(id, QStringLiteral("marg_self_check")).has_value());
    EXPECT_FALSE(store.latestCalibration(id, QStringLiteral("acc_six_position")).has_value());
    EXPECT_THROW(store.addCalibration(12345, QStringLiteral("marg_self_check"), first), DatabaseError);
}

ARMREHAB_ON_BOTH_ENGINES(SensorStoreTest);

}  // namespace
