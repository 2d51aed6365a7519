// SPDX-License-Identifier: GPL-3.0-or-later
// Settings: the defaults are the clinical reference's (alert above 10 cm for
// more than 20 % of a movement, a 5 cm caution tier, 10 min idle lock), bad
// values are refused with the field's message, values survive a restart
// (a QSettings file), a hand-edited impossible file falls back to defaults,
// and the dialog disables OK while invalid. Screenshots in English and Spanish.
#include "widget_test_support.h"

#include "ui/settings/app_settings.h"
#include "ui/settings/settings_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace armrehab::ui;
using armrehab::test::saveScreenshot;
using armrehab::test::ScopedLanguage;

namespace {

std::unique_ptr<QSettings> fileSettings(const QTemporaryDir& dir) {
    return std::make_unique<QSettings>(dir.filePath(QStringLiteral("armrehab.ini")), QSettings::IniFormat);
}

bool hasProblem(const std::vector<SettingsProblem>& problems, SettingsProblem::Field field) {
    for (const auto& p : problems) {
        if (p.field == field) return true;
    }
    return false;
}

}  // namespace

class SettingsTest : public QObject {
    Q_OBJECT

private slots:
    void defaults_follow_the_clinical_reference() {
        QTemporaryDir dir;
        AppSettings settings(fileSettings(dir));
        const SettingsValues& v = settings.values();
        // clinical-reference.md: alert > 10 cm for > 20 % of the movement [S22]; caution tier e.g. 5 cm.
        QCOMPARE(v.alertDisplacementM, 0.10);
        QCOMPARE(v.alertFractionOfMovement, 0.20);
        QCOMPARE(v.cautionDisplacementM, 0.05);
        QCOMPARE(v.idleLockMinutes, 10);
        QCOMPARE(v.language, QStringLiteral("en"));
        QVERIFY(v.soundEnabled);
        QVERIFY(v.gameCueEnabled);
        QCOMPARE(v.gameScreen, QStringLiteral("auto"));
        QVERIFY(validateSettings(v).empty());
    }

    void the_alert_must_be_above_the_caution_and_values_in_range() {
        SettingsValues v;
        v.alertDisplacementM = 0.05;  // equal to the caution
        QVERIFY(hasProblem(validateSettings(v), SettingsProblem::Field::Alert));
        v.alertDisplacementM = 0.04;
        QVERIFY(hasProblem(validateSettings(v), SettingsProblem::Field::Alert));
        v = {};
        v.idleLockMinutes = 0;
        QVERIFY(hasProblem(validateSettings(v), SettingsProblem::Field::IdleLock));
        v.idleLockMinutes = SettingsLimits::kMaxIdleLockMinutes + 1;
        QVERIFY(hasProblem(validateSettings(v), SettingsProblem::Field::IdleLock));
        v = {};
        v.cautionDisplacementM = 0.0;
        QVERIFY(hasProblem(validateSettings(v), SettingsProblem::Field::Caution));
        v = {};
        v.alertFractionOfMovement = 1.5;
        QVERIFY(hasProblem(validateSettings(v), SettingsProblem::Field::AlertFraction));
        v = {};
        v.language = QStringLiteral("fr");
        QVERIFY(hasProblem(validateSettings(v), SettingsProblem::Field::Language));
    }

    void applied_values_survive_a_restart_and_announce_themselves() {
        QTemporaryDir dir;
        SettingsValues wanted;
        wanted.language = QStringLiteral("es");
        wanted.cautionDisplacementM = 0.06;
        wanted.alertDisplacementM = 0.12;
        wanted.idleLockMinutes = 5;
        wanted.soundEnabled = false;
        wanted.gameScreen = QStringLiteral("window");
        {
            AppSettings settings(fileSettings(dir));
            QSignalSpy idle(&settings, &AppSettings::idleLockMinutesChanged);
            QSignalSpy language(&settings, &AppSettings::languageChanged);
            QSignalSpy levels(&settings, &AppSettings::compensationLevelsChanged);
            QVERIFY(settings.apply(wanted).empty());
            QCOMPARE(idle.count(), 1);
            QCOMPARE(idle.at(0).at(0).toInt(), 5);
            QCOMPARE(language.count(), 1);
            QCOMPARE(levels.count(), 1);
            QCOMPARE(levels.at(0).at(1).toDouble(), 0.12);
            // Refused values change nothing.
            SettingsValues bad = wanted;
            bad.alertDisplacementM = 0.03;
            QVERIFY(!settings.apply(bad).empty());
            QCOMPARE(settings.values().alertDisplacementM, 0.12);
        }
        AppSettings again(fileSettings(dir));
        QVERIFY(again.values() == wanted);
    }

    void an_impossible_stored_value_falls_back_to_its_default() {
        QTemporaryDir dir;
        {
            auto raw = fileSettings(dir);
            raw->setValue(QLatin1String(AppSettings::kAlertKey), 0.01);  // below the caution
            raw->setValue(QLatin1String(AppSettings::kIdleLockKey), QStringLiteral("never"));
            raw->setValue(QLatin1String(AppSettings::kSoundKey), false);
        }
        AppSettings settings(fileSettings(dir));
        QCOMPARE(settings.values().alertDisplacementM, 0.10);
        QCOMPARE(settings.values().cautionDisplacementM, 0.05);
        QCOMPARE(settings.values().idleLockMinutes, 10);
        QCOMPARE(settings.values().soundEnabled, false);  // valid values are kept
    }

    void the_dialog_disables_ok_while_invalid_and_applies_on_ok() {
        QTemporaryDir dir;
        AppSettings settings(fileSettings(dir));
        SettingsDialog dialog(settings);
        auto* ok = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
        auto* caution = dialog.findChild<QDoubleSpinBox*>(QStringLiteral("caution"));
        auto* alert = dialog.findChild<QDoubleSpinBox*>(QStringLiteral("alert"));
        auto* idle = dialog.findChild<QSpinBox*>(QStringLiteral("idleLock"));
        auto* alertError = dialog.findChild<QLabel*>(QStringLiteral("alertError"));
        QCOMPARE(caution->value(), 5.0);  // shown in cm
        QCOMPARE(alert->value(), 10.0);
        QVERIFY(ok->isEnabled());
        caution->setValue(12.0);
        QVERIFY(!ok->isEnabled());
        QVERIFY(!alertError->isHidden());
        QVERIFY2(alertError->text().contains(QStringLiteral("above the caution")), qPrintable(alertError->text()));
        alert->setValue(15.0);
        QVERIFY(ok->isEnabled());
        QVERIFY(alertError->isHidden());
        idle->setValue(3);
        QTest::mouseClick(ok, Qt::LeftButton);
        QCOMPARE(dialog.result(), int(QDialog::Accepted));
        QCOMPARE(settings.values().cautionDisplacementM, 0.12);
        QCOMPARE(settings.values().alertDisplacementM, 0.15);
        QCOMPARE(settings.values().idleLockMinutes, 3);

        SettingsDialog second(settings);
        QTest::mouseClick(second.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::RestoreDefaults),
                          Qt::LeftButton);
        QVERIFY(second.editedValues() == SettingsValues{});
    }

    void screenshots() {
        for (const QString& language : {QStringLiteral("en"), QStringLiteral("es")}) {
            ScopedLanguage scoped(language);
            QTemporaryDir dir;
            AppSettings settings(fileSettings(dir));
            {
                SettingsDialog dialog(settings);
                QVERIFY(!saveScreenshot(&dialog, QStringLiteral("settings-") + language).isEmpty());
            }
            {
                SettingsDialog dialog(settings);
                dialog.findChild<QDoubleSpinBox*>(QStringLiteral("alert"))->setValue(4.0);
                QVERIFY(!saveScreenshot(&dialog, QStringLiteral("settings-invalid-") + language).isEmpty());
            }
        }
    }
};

ARMREHAB_WIDGET_QTEST_MAIN(SettingsTest)
#include "settings_test.moc"
