// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The application-wide settings a therapist or administrator may change:
// language, trunk-compensation levels, idle lock, sound, the game's cue and
// screen. A logic object without widgets: it reads and writes QSettings,
// validates (ranges, alert above caution) and announces changes. Other
// features observe it (the alerts read the levels, the accounts the idle
// time, the game its screen).
//
// The compensation levels here are the workstation's: a patient's record may
// set their own (db::Patient, edited in the patient editor within
// SettingsLimits), which replace these for that patient's sessions
// (ui/alerts/compensation_levels.h, clinical-reference.md: "all configurable
// per patient").

#include <QObject>
#include <QSettings>
#include <QString>

#include <memory>
#include <vector>

namespace armrehab::ui {

/// One complete set of settings. Lengths in metres, fractions in [0, 1].
struct SettingsValues {
    QString language = QStringLiteral("en");  ///< "en" or "es"
    /// Shoulder displacement from the calibration pose that shows the caution
    /// banner, m. Not evidence-based for stroke (clinical-reference.md: a
    /// therapist-set tier, e.g. 5 cm).
    double cautionDisplacementM = 0.05;
    /// Displacement above which a movement is compensatory, m (10 cm, Passon 2020 [S22]).
    double alertDisplacementM = 0.10;
    /// Fraction of a movement above the alert level that makes it compensatory (20 % [S22]).
    double alertFractionOfMovement = 0.20;
    int idleLockMinutes = 10;       ///< minutes without input before the screen locks
    bool soundEnabled = true;       ///< an alert sound (silent without an audio device)
    bool gameCueEnabled = true;     ///< a cue for the patient in the game when compensating
    /// Where the game is shown: kGameScreenAuto (a second monitor when one is
    /// attached, otherwise a tab), kGameScreenWindow (always a tab of the
    /// main window), or the name of a screen (QScreen::name()).
    QString gameScreen = QString::fromLatin1(kGameScreenAuto);

    static constexpr const char* kGameScreenAuto = "auto";
    static constexpr const char* kGameScreenWindow = "window";

    bool operator==(const SettingsValues&) const = default;
};

/// Limits of the settings (inclusive).
struct SettingsLimits {
    static constexpr double kMinCautionM = 0.01;
    static constexpr double kMaxCautionM = 0.30;
    static constexpr double kMinAlertM = 0.02;
    static constexpr double kMaxAlertM = 0.40;
    static constexpr double kMinAlertFraction = 0.05;
    static constexpr double kMaxAlertFraction = 1.0;
    static constexpr int kMinIdleLockMinutes = 1;
    static constexpr int kMaxIdleLockMinutes = 120;
};

/// A setting that cannot be accepted, and why (translated, for the field).
struct SettingsProblem {
    enum class Field { Language, Caution, Alert, AlertFraction, IdleLock, GameScreen };
    Field field;
    QString message;
};

/// Every problem of `values` (empty when they can be saved).
std::vector<SettingsProblem> validateSettings(const SettingsValues& values);

class AppSettings : public QObject {
    Q_OBJECT
public:
    /// Reads from `storage` (taken over), or from the application's default
    /// QSettings when null. Stored values out of range fall back to their
    /// defaults (a hand-edited file never produces an impossible setting).
    explicit AppSettings(std::unique_ptr<QSettings> storage = nullptr, QObject* parent = nullptr);
    ~AppSettings() override;

    const SettingsValues& values() const { return m_values; }

    /// Validates and, when valid, stores `values` and emits the signals of
    /// what changed. @return the problems (nothing is stored when any).
    std::vector<SettingsProblem> apply(const SettingsValues& values);

    /// Re-reads the storage (e.g. after another window changed it).
    void reload();

    /// The QSettings keys, for the window and the tests.
    static constexpr const char* kLanguageKey = "ui/language";
    static constexpr const char* kCautionKey = "compensation/caution_m";
    static constexpr const char* kAlertKey = "compensation/alert_m";
    static constexpr const char* kAlertFractionKey = "compensation/alert_fraction";
    static constexpr const char* kIdleLockKey = "accounts/idle_lock_minutes";
    static constexpr const char* kSoundKey = "alerts/sound";
    static constexpr const char* kGameCueKey = "alerts/game_cue";
    static constexpr const char* kGameScreenKey = "game/screen";

signals:
    void changed(const armrehab::ui::SettingsValues& values);
    /// The new language takes effect for new windows; the window may re-translate.
    void languageChanged(const QString& languageCode);
    void idleLockMinutesChanged(int minutes);
    void compensationLevelsChanged(double cautionM, double alertM, double alertFraction);

private:
    SettingsValues read() const;

    std::unique_ptr<QSettings> m_storage;
    SettingsValues m_values;
};

}  // namespace armrehab::ui
