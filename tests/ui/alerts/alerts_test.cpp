// SPDX-License-Identifier: GPL-3.0-or-later
// Compensation alerts: the monitor on synthetic displacement traces whose
// crossings are known analytically, the banner and the compensation map
// checked by pixels at places derived from their geometry, the alert sound
// on a machine without audio, screenshots (EN/ES).

#include "widget_test_support.h"

#include "ui/alerts/alert_sound.h"
#include "ui/alerts/compensation_banner.h"
#include "ui/alerts/compensation_levels.h"
#include "ui/alerts/compensation_map.h"
#include "ui/alerts/compensation_monitor.h"

#include "db/results.h"

#include <QAudioDevice>
#include <QImage>
#include <QMediaDevices>
#include <QSignalSpy>
#include <QPainter>
#include <QTest>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <vector>

using namespace armrehab;
using ui::AlertLevel;

namespace {

constexpr double kDt = 0.02;  // 50 Hz display ticks

ui::ArmFrame frameAt(double tS, double displacementM) {
    ui::ArmFrame f;
    f.tS = tS;
    f.valid = true;
    f.shoulderDisplacementM = displacementM;
    return f;
}

struct Recorder {
    std::vector<std::pair<AlertLevel, double>> levels;
    std::vector<ui::LiveCompensationEvent> events;
    std::vector<ui::MovementAssessment> movements;
    explicit Recorder(ui::CompensationMonitor& m) {
        QObject::connect(&m, &ui::CompensationMonitor::levelChanged,
                         [this](AlertLevel l, double t) { levels.emplace_back(l, t); });
        QObject::connect(&m, &ui::CompensationMonitor::compensationEvent,
                         [this](const ui::LiveCompensationEvent& e) { events.push_back(e); });
        QObject::connect(&m, &ui::CompensationMonitor::movementAssessed,
                         [this](const ui::MovementAssessment& a) { movements.push_back(a); });
    }
};

// Feeds d(t) for t = t0, t0 + dt, ..., t1 (inclusive, integer steps).
void feed(ui::CompensationMonitor& m, double t0, double t1, const std::function<double(double)>& d) {
    const int n = static_cast<int>(std::lround((t1 - t0) / kDt));
    for (int k = 0; k <= n; ++k) {
        const double t = t0 + k * kDt;
        m.addFrame(frameAt(t, d(t)));
    }
}

// Up at 1 cm/s from 0 to 15 cm over [0, 15] s, then down to 0 at 30 s.
double ramp(double t) { return t <= 15.0 ? 0.01 * t : 0.15 - 0.01 * (t - 15.0); }

QString levelName(AlertLevel l) {
    return l == AlertLevel::Alert ? QStringLiteral("Alert") : l == AlertLevel::Caution ? QStringLiteral("Caution")
                                                                                        : QStringLiteral("Normal");
}

// The colour covering most of a (2·half+1)² patch around `centre` (text may cross it).
QRgb dominantColour(const QImage& image, QPoint centre, int half) {
    std::map<QRgb, int> counts;
    for (int y = centre.y() - half; y <= centre.y() + half; ++y)
        for (int x = centre.x() - half; x <= centre.x() + half; ++x) ++counts[image.pixel(x, y) | 0xFF000000u];
    QRgb best = 0;
    int bestN = -1;
    for (const auto& [c, n] : counts)
        if (n > bestN) {
            best = c;
            bestN = n;
        }
    return best;
}

QString hex(QRgb c) { return QColor(c).name(); }

// WCAG 2 relative luminance of an sRGB colour.
double relativeLuminance(QColor c) {
    auto lin = [](int v) {
        const double s = v / 255.0;
        return s <= 0.03928 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
    };
    return 0.2126 * lin(c.red()) + 0.7152 * lin(c.green()) + 0.0722 * lin(c.blue());
}

}  // namespace

class AlertsTest : public QObject {
    Q_OBJECT
private slots:
    void levelsChangeAtTheThresholdsWithHysteresisOnARamp() {
        ui::CompensationMonitor monitor;  // defaults: 5 / 10 cm, 1 cm hysteresis, 0.5 s
        Recorder rec(monitor);
        feed(monitor, 0.0, 30.0, ramp);
        // Analytic crossings of the ramp (first 50 Hz sample strictly beyond):
        //   up:   d > 5 cm after t = 5 s, > 10 cm after 10 s, shown 0.5 s later;
        //   down: d < 10 − 1 cm after t = 21 s, < 5 − 1 cm after 26 s, at once.
        const std::vector<std::pair<AlertLevel, double>> expected = {
            {AlertLevel::Caution, 5.5}, {AlertLevel::Alert, 10.5}, {AlertLevel::Caution, 21.0}, {AlertLevel::Normal, 26.0}};
        QCOMPARE(rec.levels.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            QVERIFY2(rec.levels[i].first == expected[i].first &&
                         std::abs(rec.levels[i].second - expected[i].second) <= kDt + 1e-6,
                     qPrintable(QStringLiteral("change %1: expected %2 at %3 s (± one frame), got %4 at %5 s")
                                    .arg(i)
                                    .arg(levelName(expected[i].first))
                                    .arg(expected[i].second)
                                    .arg(levelName(rec.levels[i].first))
                                    .arg(rec.levels[i].second)));
        }
    }

    // Issue 10: the levels come from the patient where set, else from the
    // workstation; a combination without caution < alert falls back to the
    // workstation's pair and says so.
    void effectiveLevelsTakeThePatientsWhereSet() {
        const ui::CompensationLevels global{0.05, 0.10, 0.20};
        db::Patient none;
        const auto g = ui::effectiveCompensationLevels(none, global);
        QVERIFY(g.levels == global);
        QVERIFY(!g.anyFromPatient());
        QVERIFY(g.conflict.isEmpty());

        db::Patient alertOnly;
        alertOnly.alertDisplacementM = 0.07;
        const auto a = ui::effectiveCompensationLevels(alertOnly, global);
        QVERIFY((a.levels == ui::CompensationLevels{0.05, 0.07, 0.20}));
        QVERIFY(a.alertFromPatient && !a.cautionFromPatient && !a.fractionFromPatient);

        db::Patient all;
        all.cautionDisplacementM = 0.03;
        all.alertDisplacementM = 0.06;
        all.alertFraction = 0.4;
        const auto p = ui::effectiveCompensationLevels(all, global);
        QVERIFY((p.levels == ui::CompensationLevels{0.03, 0.06, 0.4}));
        QVERIFY(p.cautionFromPatient && p.alertFromPatient && p.fractionFromPatient);

        // The patient's caution (8 cm) is not below a workstation alert of 7 cm.
        db::Patient conflicting;
        conflicting.cautionDisplacementM = 0.08;
        conflicting.alertFraction = 0.3;
        const auto c = ui::effectiveCompensationLevels(conflicting, ui::CompensationLevels{0.05, 0.07, 0.20});
        QVERIFY((c.levels == ui::CompensationLevels{0.05, 0.07, 0.3}));
        QVERIFY(!c.cautionFromPatient && !c.alertFromPatient && c.fractionFromPatient);
        QVERIFY2(c.conflict.contains(QStringLiteral("8.0 cm")), qPrintable(c.conflict));
    }

    // The monitor of a session with the patient's levels (3 / 7 cm, hysteresis
    // 1 cm, 0.5 s): on the 1 cm/s ramp the analytic crossings move from the
    // workstation's 5.5 / 10.5 / 21 / 26 s to 3.5 / 7.5 / 24 / 28 s.
    void theMonitorUsesThePatientsLevels() {
        db::Patient patient;
        patient.cautionDisplacementM = 0.03;
        patient.alertDisplacementM = 0.07;
        const auto levels = ui::effectiveCompensationLevels(patient, {0.05, 0.10, 0.20}).levels;
        ui::CompensationMonitor monitor(ui::monitorParams(levels));
        QCOMPARE(monitor.params().cautionM, 0.03);
        QCOMPARE(monitor.params().alertM, 0.07);
        QCOMPARE(monitor.params().hysteresisM, 0.01);
        Recorder rec(monitor);
        feed(monitor, 0.0, 30.0, ramp);
        const std::vector<std::pair<AlertLevel, double>> expected = {
            {AlertLevel::Caution, 3.5}, {AlertLevel::Alert, 7.5}, {AlertLevel::Caution, 24.0}, {AlertLevel::Normal, 28.0}};
        QCOMPARE(rec.levels.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            QVERIFY2(rec.levels[i].first == expected[i].first &&
                         std::abs(rec.levels[i].second - expected[i].second) <= kDt + 1e-6,
                     qPrintable(QStringLiteral("change %1: expected %2 at %3 s, got %4 at %5 s")
                                    .arg(i)
                                    .arg(levelName(expected[i].first))
                                    .arg(expected[i].second)
                                    .arg(levelName(rec.levels[i].first))
                                    .arg(rec.levels[i].second)));
        }
        // A caution of 1.5 cm still gets a valid monitor: the hysteresis shrinks below it.
        db::Patient low;
        low.cautionDisplacementM = 0.015;
        const auto lowParams = ui::monitorParams(ui::effectiveCompensationLevels(low, {0.05, 0.10, 0.20}).levels);
        QVERIFY(lowParams.hysteresisM < lowParams.cautionM);
        ui::CompensationMonitor lowMonitor(lowParams);  // would throw on hysteresis ≥ caution
    }

    // The patient's share of a movement decides its classification: on the
    // ramp as one 30 s movement, above 7 cm on (7, 23) s = 53 % and above 3 cm
    // on (3, 27) s = 80 %. With 20 % (workstation) it is an alert; with the
    // patient's 60 % only a caution.
    void theMovementRuleUsesThePatientsShare() {
        for (const double share : {0.20, 0.60}) {
            db::Patient patient;
            patient.cautionDisplacementM = 0.03;
            patient.alertDisplacementM = 0.07;
            if (share != 0.20) patient.alertFraction = share;
            ui::CompensationMonitor monitor(
                ui::monitorParams(ui::effectiveCompensationLevels(patient, {0.05, 0.10, 0.20}).levels));
            Recorder rec(monitor);
            monitor.addFrame(frameAt(0.0, 0.0));
            monitor.setMovement(0, 2);
            feed(monitor, kDt, 30.0, ramp);
            monitor.setMovement({}, {});
            QCOMPARE(rec.movements.size(), std::size_t{1});
            const ui::MovementAssessment& a = rec.movements.front();
            QVERIFY2(std::abs(a.fractionAboveAlert - 16.0 / 30.0) < 2 * kDt / 30.0 &&
                         std::abs(a.fractionAboveCaution - 24.0 / 30.0) < 2 * kDt / 30.0,
                     qPrintable(QStringLiteral("expected 0.533 / 0.800, got %1 / %2")
                                    .arg(a.fractionAboveAlert)
                                    .arg(a.fractionAboveCaution)));
            QCOMPARE(levelName(a.ruleLevel), share == 0.20 ? QStringLiteral("Alert") : QStringLiteral("Caution"));
        }
    }

    void noiseAroundAThresholdDoesNotFlicker() {
        // ±0.6 cm of 7 Hz noise on the ramp: with the 1 cm hysteresis the
        // level still changes exactly four times.
        auto noisy = [](double t) { return std::max(0.0, ramp(t) + 0.006 * std::sin(2.0 * std::numbers::pi * 7.0 * t)); };
        ui::CompensationMonitor monitor;
        Recorder rec(monitor);
        feed(monitor, 0.0, 30.0, noisy);
        QCOMPARE(rec.levels.size(), std::size_t{4});
        QCOMPARE(rec.events.size(), std::size_t{1});
        // The same trace without hysteresis nor duration rule flickers: the check above can fail.
        ui::CompensationMonitor::Params raw;
        raw.hysteresisM = 0.0;
        raw.minDurationS = 0.0;
        ui::CompensationMonitor bare(raw);
        Recorder bareRec(bare);
        feed(bare, 0.0, 30.0, noisy);
        QVERIFY2(bareRec.levels.size() > 8,
                 qPrintable(QStringLiteral("expected flicker without hysteresis, got %1 changes").arg(bareRec.levels.size())));
    }

    void eventsCarryTheMovementAndTargetGiven() {
        ui::CompensationMonitor monitor;
        Recorder rec(monitor);
        monitor.addFrame(frameAt(0.0, 0.0));
        monitor.setMovement(3, 5);
        feed(monitor, kDt, 30.0, ramp);
        monitor.setMovement(4, 6);
        QCOMPARE(rec.events.size(), std::size_t{1});
        const ui::LiveCompensationEvent& e = rec.events.front();
        QVERIFY(e.movementIndex == 3);
        QVERIFY(e.targetIndex == 5);
        QVERIFY(e.level == AlertLevel::Alert);
        // Start back-dated to the first sample above 5 cm; end at the first one below 4 cm.
        QVERIFY2(std::abs(e.startS - 5.0) <= kDt + 1e-6 && std::abs(e.endS - 26.0) <= kDt + 1e-6,
                 qPrintable(QStringLiteral("expected 5…26 s, got %1…%2 s").arg(e.startS).arg(e.endS)));
        QVERIFY2(std::abs(e.peakDisplacementM - 0.15) < 1e-9,
                 qPrintable(QStringLiteral("expected a 0.15 m peak, got %1").arg(e.peakDisplacementM)));
        // Movement 3 spans 0…30 s: above 5 cm on (5, 25) s = 2/3, above 10 cm on (10, 20) s = 1/3.
        QCOMPARE(rec.movements.size(), std::size_t{1});
        const ui::MovementAssessment& a = rec.movements.front();
        QVERIFY(a.movementIndex == 3 && a.targetIndex == 5);
        QVERIFY2(std::abs(a.fractionAboveCaution - 2.0 / 3.0) < 2 * kDt / 30.0 &&
                     std::abs(a.fractionAboveAlert - 1.0 / 3.0) < 2 * kDt / 30.0,
                 qPrintable(QStringLiteral("expected shares 0.667 / 0.333, got %1 / %2")
                                .arg(a.fractionAboveCaution)
                                .arg(a.fractionAboveAlert)));
        QVERIFY(a.ruleLevel == AlertLevel::Alert);  // 33 % > 20 % above 10 cm
    }

    void aSpikeShorterThanTheDurationRuleIsNoAlert() {
        // 2 cm baseline; 0.3 s at 20 cm (< 0.5 s) inside a 3 s movement (10 % < 20 %).
        auto spike = [](double t) { return (t >= 1.0 && t < 1.3 - 1e-9) ? 0.20 : 0.02; };
        ui::CompensationMonitor monitor;
        Recorder rec(monitor);
        monitor.addFrame(frameAt(0.0, 0.02));
        monitor.setMovement(0, 1);
        feed(monitor, kDt, 3.0, spike);
        monitor.setMovement({}, {});
        QVERIFY2(rec.levels.empty(), qPrintable(QStringLiteral("expected no level change, got %1").arg(rec.levels.size())));
        QVERIFY(rec.events.empty());
        QCOMPARE(rec.movements.size(), std::size_t{1});
        QVERIFY2(std::abs(rec.movements[0].fractionAboveAlert - 0.1) < 0.01,
                 qPrintable(QStringLiteral("expected 10 %% above the alert level, got %1").arg(rec.movements[0].fractionAboveAlert)));
        QVERIFY(rec.movements[0].ruleLevel == AlertLevel::Normal);

        // Without the duration rule the same spike is an alert: the rule is what suppresses it.
        ui::CompensationMonitor::Params noRule;
        noRule.minDurationS = 0.0;
        ui::CompensationMonitor eager(noRule);
        Recorder eagerRec(eager);
        feed(eager, 0.0, 3.0, spike);
        QVERIFY(!eagerRec.levels.empty() && eagerRec.levels.front().first == AlertLevel::Alert);

        // Held 0.7 s (> 0.5 s): an alert from 0.5 s after the onset.
        ui::CompensationMonitor held;
        Recorder heldRec(held);
        feed(held, 0.0, 3.0, [](double t) { return (t >= 1.0 && t < 1.7 - 1e-9) ? 0.20 : 0.02; });
        QVERIFY(heldRec.levels.size() == 2 && heldRec.levels[0].first == AlertLevel::Alert);
        QVERIFY(std::abs(heldRec.levels[0].second - 1.5) <= 1e-6);
        QCOMPARE(heldRec.events.size(), std::size_t{1});
        QVERIFY(std::abs(heldRec.events[0].startS - 1.0) <= 1e-6);
    }

    void invalidFramesAreIgnoredAndBadSettingsRejected() {
        ui::CompensationMonitor monitor;
        Recorder rec(monitor);
        feed(monitor, 0.0, 1.0, [](double) { return 0.01; });
        for (int k = 0; k < 100; ++k) {
            ui::ArmFrame bad = frameAt(1.0 + k * kDt, 0.5);
            bad.valid = false;
            monitor.addFrame(bad);
            monitor.addFrame(frameAt(1.0 + k * kDt, std::numeric_limits<double>::quiet_NaN()));
        }
        QVERIFY(rec.levels.empty());
        QCOMPARE(monitor.ignoredFrames(), quint64{200});
        ui::CompensationMonitor::Params p;
        p.cautionM = 0.12;  // above the alert level
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, monitor.setParams(p));
        p = {};
        p.ruleFraction = 1.5;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ui::CompensationMonitor{p});
        p = {};
        p.cautionM = 0.03;  // a per-patient setting: the ramp now cautions after 3 cm
        monitor.setParams(p);
        QCOMPARE(monitor.params().cautionM, 0.03);
    }

    void bannerShowsEachLevelsTextAndColour() {
        ui::CompensationBanner banner;
        banner.resize(960, 150);
        banner.show();
        QVERIFY(QTest::qWaitForWindowExposed(&banner));
        const struct {
            AlertLevel level;
            double displacementM;
            const char* word;
            const char* shot;
        } cases[] = {{AlertLevel::Normal, 0.02, "OK", "alerts-banner-normal"},
                     {AlertLevel::Caution, 0.068, "CAUTION", "alerts-banner-caution"},
                     {AlertLevel::Alert, 0.123, "ALERT", "alerts-banner-alert"}};
        for (const auto& c : cases) {
            banner.setLevel(c.level, c.displacementM);
            QVERIFY(banner.title().contains(QLatin1String(c.word)));
            QCOMPARE(banner.accessibleName(), banner.title());
            QCOMPARE(banner.accessibleDescription(), banner.detail());
            const QImage image = banner.grab().toImage();
            const QPoint centre(image.width() / 2, image.height() / 2);
            const QRgb got = dominantColour(image, centre, 10);
            const QRgb want = ui::CompensationBanner::backgroundColour(c.level).rgb();
            QVERIFY2(got == want, qPrintable(QStringLiteral("%1: expected %2 at the centre, got %3")
                                                 .arg(levelName(c.level), hex(want), hex(got))));
            test::saveScreenshot(&banner, QString::fromLatin1(c.shot) + QStringLiteral("-en"));
            test::ScopedLanguage es("es");
            test::saveScreenshot(&banner, QString::fromLatin1(c.shot) + QStringLiteral("-es"));
        }
        QVERIFY(banner.detail().contains(QStringLiteral("12.3")));
        // A narrow window: the title and the detail shrink to fit, nothing is cut.
        banner.resize(560, 130);
        test::saveScreenshot(&banner, "alerts-banner-alert-narrow-en");
        {
            test::ScopedLanguage es("es");
            banner.setLevel(AlertLevel::Caution, 0.071);
            test::saveScreenshot(&banner, "alerts-banner-caution-narrow-es");
        }
        // Caution and alert differ in luminance, not only in hue (colour-blind
        // safe): WCAG contrast between the two backgrounds ≥ 3, and each
        // background against its text ≥ 4.5 (readable from afar).
        const auto contrast = [](QColor a, QColor b) {
            const double la = relativeLuminance(a);
            const double lb = relativeLuminance(b);
            return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
        };
        const QColor caution = ui::CompensationBanner::backgroundColour(AlertLevel::Caution);
        const QColor alert = ui::CompensationBanner::backgroundColour(AlertLevel::Alert);
        QVERIFY2(contrast(caution, alert) >= 3.0,
                 qPrintable(QStringLiteral("expected caution/alert contrast >= 3, got %1").arg(contrast(caution, alert))));
        for (AlertLevel l : {AlertLevel::Normal, AlertLevel::Caution, AlertLevel::Alert}) {
            const double c = contrast(ui::CompensationBanner::backgroundColour(l), ui::CompensationBanner::textColour(l));
            QVERIFY2(c >= 4.5, qPrintable(QStringLiteral("%1: expected text contrast >= 4.5, got %2").arg(levelName(l)).arg(c)));
        }
    }

    void bannerFollowsTheMonitor() {
        ui::CompensationMonitor monitor;
        ui::CompensationBanner banner;
        banner.setMonitor(&monitor);
        feed(monitor, 0.0, 12.0, ramp);
        QVERIFY(banner.level() == AlertLevel::Alert);
        QVERIFY(banner.detail().contains(QStringLiteral("10 cm")));
        ui::CompensationMonitor::Params p;
        p.alertM = 0.08;
        monitor.setParams(p);
        monitor.reset();
        QVERIFY(banner.level() == AlertLevel::Normal);
    }

    void toneWavIsAValidPcmFileOfTheRequestedPitch() {
        const QByteArray wav = ui::makeToneWav({880.0}, 0.5, 22050, 0.5);
        QCOMPARE(wav.left(4), QByteArray("RIFF"));
        QCOMPARE(wav.mid(8, 8), QByteArray("WAVEfmt "));
        QCOMPARE(wav.mid(36, 4), QByteArray("data"));
        const int samples = (wav.size() - 44) / 2;
        QCOMPARE(samples, 11025);
        // Pitch from zero crossings: 2·f·T of them.
        int crossings = 0;
        auto sample = [&](int i) {
            return static_cast<qint16>(static_cast<quint16>(static_cast<unsigned char>(wav[44 + 2 * i])) |
                                       static_cast<quint16>(static_cast<unsigned char>(wav[45 + 2 * i]) << 8));
        };
        for (int i = 1; i < samples; ++i)
            if ((sample(i - 1) < 0) != (sample(i) < 0)) ++crossings;
        QVERIFY2(std::abs(crossings - 880) <= 4, qPrintable(QStringLiteral("expected ~880 zero crossings, got %1").arg(crossings)));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ui::makeToneWav({440.0}, 0.0));
    }

    void soundIsSilentWithoutAnAudioDeviceAndNeverFails() {
        ui::AlertSound sound;
        const bool hasOutput = !QMediaDevices::defaultAudioOutput().isNull();
        QCOMPARE(sound.isAvailable(), hasOutput);
        sound.onLevelChanged(AlertLevel::Caution, 10.0);
        sound.onLevelChanged(AlertLevel::Alert, 11.0);
        sound.onLevelChanged(AlertLevel::Normal, 12.0);
        sound.onLevelChanged(AlertLevel::Alert, 13.0);  // within 5 s of the last alert sound: no repeat
        QTest::qWait(200);                               // let any asynchronous audio error surface
        QCOMPARE(sound.soundsRequested(), 2);
        QCOMPARE(sound.soundsPlayed(), hasOutput ? 2 : 0);
        sound.onLevelChanged(AlertLevel::Normal, 20.0);
        sound.setEnabled(false);
        sound.onLevelChanged(AlertLevel::Alert, 21.0);
        QCOMPARE(sound.soundsRequested(), 2);
        // Driven by a monitor.
        ui::CompensationMonitor monitor;
        sound.setEnabled(true);
        sound.setMonitor(&monitor);
        feed(monitor, 30.0, 42.0, [](double t) { return ramp(t - 30.0); });
        QCOMPARE(sound.soundsRequested(), 4);  // caution then alert
    }

    void mapCountsEventsPerTarget() {
        ui::CompensationMap map;
        map.addEvent(2, AlertLevel::Alert);
        map.addEvent(2, AlertLevel::Caution);
        map.addEvent(std::nullopt, AlertLevel::Alert);
        map.addEvent(9, AlertLevel::Alert);
        QCOMPARE(map.total(2), 2);
        QCOMPARE(map.alertCount(2), 1);
        QCOMPARE(map.unassigned(), 2);
        // Stored results: events → their movement's target; a peak ≥ 10 cm is an alert.
        db::TrialResults results;
        for (int i = 0; i < 8; ++i) {
            db::MovementResult m;
            m.index = i;
            m.targetIndex = (i * 3) % 8;
            results.movements.push_back(m);
        }
        results.compensationEvents.push_back({1.0, 2.0, 0.12, 1});  // movement 1 → target 3, alert
        results.compensationEvents.push_back({3.0, 4.0, 0.07, 1});  // caution
        results.compensationEvents.push_back({5.0, 6.0, 0.11, 4});  // movement 4 → target 4
        ui::CompensationMap fromDb;
        fromDb.addTrialResults(results);
        QCOMPARE(fromDb.alertCount(3), 1);
        QCOMPARE(fromDb.cautionCount(3), 1);
        QCOMPARE(fromDb.alertCount(4), 1);
        QCOMPARE(fromDb.grandTotal(), 3);
    }

    void mapColoursTheSectorsWithEvents() {
        ui::CompensationMap map;
        for (int i = 0; i < 3; ++i) map.addEvent(2, AlertLevel::Alert);  // target 2: the busiest
        map.addEvent(5, AlertLevel::Caution);
        ui::CompensationMapWidget widget;
        widget.resize(520, 620);
        widget.setMap(map);
        widget.show();
        QVERIFY(QTest::qWaitForWindowExposed(&widget));
        const QImage image = widget.grab().toImage();
        const double dpr = image.devicePixelRatio();
        const QRectF disc = widget.discRect();
        const double r = disc.width() / 2.0;
        // Target k's sector centre: half-way out along angle 2πk/8 from +x, y up on screen.
        auto sectorCentre = [&](int k) {
            const double a = 2.0 * std::numbers::pi * k / 8.0;
            const QPointF p = disc.center() + 0.5 * r * QPointF(std::cos(a), -std::sin(a));
            return QPoint(static_cast<int>(std::lround(p.x() * dpr)), static_cast<int>(std::lround(p.y() * dpr)));
        };
        for (int k = 0; k < 8; ++k) {
            const QRgb got = image.pixel(sectorCentre(k)) | 0xFF000000u;
            const QRgb want = ui::CompensationMapWidget::sectorColour(map.total(k), map.maxTotal()).rgb();
            QVERIFY2(got == want, qPrintable(QStringLiteral("target %1 (%2 events): expected %3, got %4")
                                                 .arg(k)
                                                 .arg(map.total(k))
                                                 .arg(hex(want), hex(got))));
        }
        // And the colours mean something: busiest dark red, none grey.
        QCOMPARE(QColor(image.pixel(sectorCentre(2))).name(), QStringLiteral("#b00020"));
        QCOMPARE(QColor(image.pixel(sectorCentre(0))).name(), QStringLiteral("#eeeeee"));
        QVERIFY(QColor(image.pixel(sectorCentre(5))).name() != QStringLiteral("#eeeeee"));
        test::saveScreenshot(&widget, "alerts-map-en");
        {
            test::ScopedLanguage es("es");
            test::saveScreenshot(&widget, "alerts-map-es");
        }
        // In a column narrower than the title's one line (the patient page
        // in Spanish) the whole title is still drawn (wrapped): the title
        // band holds as much ink as the title painted on one line where it
        // has room; a title cut at both ends loses a quarter of it.
        for (const QString& language : {QStringLiteral("en"), QStringLiteral("es")}) {
            test::ScopedLanguage scoped(language);
            const QString title = widget.tr("Compensation events per target direction");
            QFont bold = widget.font();
            bold.setBold(true);
            const int oneLine = QFontMetrics(bold).horizontalAdvance(title);
            const int band = 2 * widget.fontMetrics().height();
            const QColor base = widget.palette().base().color();
            const auto inkIn = [&](const QImage& picture) {
                int n = 0;
                const int rows = static_cast<int>(band * picture.devicePixelRatio());
                for (int y = 0; y < rows; ++y)
                    for (int x = 0; x < picture.width(); ++x) n += QColor(picture.pixel(x, y)) != base ? 1 : 0;
                return n;
            };
            QImage reference(static_cast<int>((oneLine + 40) * dpr), static_cast<int>(band * dpr), QImage::Format_RGB32);
            reference.setDevicePixelRatio(dpr);
            reference.fill(base);
            {
                QPainter painter(&reference);
                painter.setRenderHint(QPainter::Antialiasing, true);
                painter.setFont(bold);
                painter.setPen(widget.palette().color(QPalette::Text));
                painter.drawText(QRectF(0, 0, oneLine + 40, band), Qt::AlignCenter, title);
            }
            const int whole = inkIn(reference);
            widget.resize(oneLine * 3 / 4, 620);
            QCoreApplication::processEvents();
            const int shown = inkIn(widget.grab().toImage());
            QVERIFY2(whole > 0 && std::abs(shown - whole) < whole / 10,
                     qPrintable(QStringLiteral("%1: the title band has %2 ink pixels, the whole title %3").arg(language).arg(shown).arg(whole)));
        }
        widget.resize(520, 620);
        widget.setMap(ui::CompensationMap{});
        QCOMPARE(widget.accessibleDescription(), widget.tr("No compensation events"));
        test::saveScreenshot(&widget, "alerts-map-empty-en");
        test::ScopedLanguage es("es");
        test::saveScreenshot(&widget, "alerts-map-empty-es");
    }
};

ARMREHAB_WIDGET_QTEST_MAIN(AlertsTest)
#include "alerts_test.moc"
