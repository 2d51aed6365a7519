// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/settings/app_settings.h"

#include <QCoreApplication>
#include <QLocale>

#include <cmath>

namespace armrehab::ui {
namespace {


QString cm(double metres) { return QLocale().toString(metres * 100.0, 'f', 0); }
QString percent(double fraction) { return QLocale().toString(fraction * 100.0, 'f', 0); }

bool inRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo - 1e-12 && v <= hi + 1e-12; }

}  // namespace

std::vector<SettingsProblem> validateSettings(const SettingsValues& v) {
    using F = SettingsProblem::Field;
    using L = SettingsLimits;
    std::vector<SettingsProblem> out;
    if (v.language != QLatin1String("en") && v.language != QLatin1String("es")) {
        out.push_back({F::Language, QCoreApplication::translate("armrehab::ui::AppSettings", "Choose English or Spanish.")});
    }
    if (!inRange(v.cautionDisplacementM, L::kMinCautionM, L::kMaxCautionM)) {
        out.push_back({F::Caution, QCoreApplication::translate("armrehab::ui::AppSettings", "Enter a caution level between %1 and %2 cm.")
                                       .arg(cm(L::kMinCautionM), cm(L::kMaxCautionM))});
    }
    if (!inRange(v.alertDisplacementM, L::kMinAlertM, L::kMaxAlertM)) {
        out.push_back({F::Alert, QCoreApplication::translate("armrehab::ui::AppSettings", "Enter an alert level between %1 and %2 cm.")
                                     .arg(cm(L::kMinAlertM), cm(L::kMaxAlertM))});
    } else if (!(v.alertDisplacementM > v.cautionDisplacementM)) {
        out.push_back({F::Alert, QCoreApplication::translate("armrehab::ui::AppSettings", "The alert level must be above the caution level (%1 cm).")
                                     .arg(cm(v.cautionDisplacementM))});
    }
    if (!inRange(v.alertFractionOfMovement, L::kMinAlertFraction, L::kMaxAlertFraction)) {
        out.push_back({F::AlertFraction, QCoreApplication::translate("armrehab::ui::AppSettings", "Enter a share of the movement between %1 and %2 %.")
                                             .arg(percent(L::kMinAlertFraction), percent(L::kMaxAlertFraction))});
    }
    if (v.idleLockMinutes < L::kMinIdleLockMinutes || v.idleLockMinutes > L::kMaxIdleLockMinutes) {
        out.push_back({F::IdleLock, QCoreApplication::translate("armrehab::ui::AppSettings", "Enter between %1 and %2 minutes.")
                                        .arg(L::kMinIdleLockMinutes)
                                        .arg(L::kMaxIdleLockMinutes)});
    }
    if (v.gameScreen.trimmed().isEmpty()) {
        out.push_back({F::GameScreen, QCoreApplication::translate("armrehab::ui::AppSettings", "Choose where the game is shown.")});
    }
    return out;
}

AppSettings::AppSettings(std::unique_ptr<QSettings> storage, QObject* parent)
    : QObject(parent), m_storage(storage ? std::move(storage) : std::make_unique<QSettings>()) {
    m_values = read();
}

AppSettings::~AppSettings() = default;

SettingsValues AppSettings::read() const {
    const SettingsValues defaults;
    SettingsValues v;
    const QSettings& s = *m_storage;
    auto number = [&s](const char* key, double fallback) {
        bool ok = false;
        const double x = s.value(QLatin1String(key), fallback).toDouble(&ok);
        return ok ? x : fallback;
    };
    v.language = s.value(QLatin1String(kLanguageKey), defaults.language).toString();
    v.cautionDisplacementM = number(kCautionKey, defaults.cautionDisplacementM);
    v.alertDisplacementM = number(kAlertKey, defaults.alertDisplacementM);
    v.alertFractionOfMovement = number(kAlertFractionKey, defaults.alertFractionOfMovement);
    v.idleLockMinutes = static_cast<int>(std::lround(number(kIdleLockKey, defaults.idleLockMinutes)));
    v.soundEnabled = s.value(QLatin1String(kSoundKey), defaults.soundEnabled).toBool();
    v.gameCueEnabled = s.value(QLatin1String(kGameCueKey), defaults.gameCueEnabled).toBool();
    v.gameScreen = s.value(QLatin1String(kGameScreenKey), defaults.gameScreen).toString();
    // A stored value that fails validation (hand-edited file, older version)
    // is replaced by its default, field by field.
    using F = SettingsProblem::Field;
    for (const SettingsProblem& p : validateSettings(v)) {
        switch (p.field) {
            case F::Language: v.language = defaults.language; break;
            case F::Caution:
            case F::Alert:
                v.cautionDisplacementM = defaults.cautionDisplacementM;
                v.alertDisplacementM = defaults.alertDisplacementM;
                break;
            case F::AlertFraction: v.alertFractionOfMovement = defaults.alertFractionOfMovement; break;
            case F::IdleLock: v.idleLockMinutes = defaults.idleLockMinutes; break;
            case F::GameScreen: v.gameScreen = defaults.gameScreen; break;
        }
    }
    return v;
}

void AppSettings::reload() {
    m_storage->sync();
    const SettingsValues before = m_values;
    m_values = read();
    if (!(before == m_values)) emit changed(m_values);
}

std::vector<SettingsProblem> AppSettings::apply(const SettingsValues& v) {
    auto problems = validateSettings(v);
    if (!problems.empty()) return problems;
    const SettingsValues before = m_values;
    QSettings& s = *m_storage;
    s.setValue(QLatin1String(kLanguageKey), v.language);
    s.setValue(QLatin1String(kCautionKey), v.cautionDisplacementM);
    s.setValue(QLatin1String(kAlertKey), v.alertDisplacementM);
    s.setValue(QLatin1String(kAlertFractionKey), v.alertFractionOfMovement);
    s.setValue(QLatin1String(kIdleLockKey), v.idleLockMinutes);
    s.setValue(QLatin1String(kSoundKey), v.soundEnabled);
    s.setValue(QLatin1String(kGameCueKey), v.gameCueEnabled);
    s.setValue(QLatin1String(kGameScreenKey), v.gameScreen);
    s.sync();
    m_values = v;
    if (before == v) return {};
    if (before.language != v.language) emit languageChanged(v.language);
    if (before.idleLockMinutes != v.idleLockMinutes) emit idleLockMinutesChanged(v.idleLockMinutes);
    if (before.cautionDisplacementM != v.cautionDisplacementM || before.alertDisplacementM != v.alertDisplacementM ||
        before.alertFractionOfMovement != v.alertFractionOfMovement) {
        emit compensationLevelsChanged(v.cautionDisplacementM, v.alertDisplacementM, v.alertFractionOfMovement);
    }
    emit changed(v);
    return {};
}

}  // namespace armrehab::ui
