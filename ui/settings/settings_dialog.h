// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The settings dialog: shows an AppSettings, validates as the user types
// (the message next to the field, OK disabled while invalid) and applies on OK.
// A new language applies at once (the window installs it on AppSettings::languageChanged).

#include "ui/settings/app_settings.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace armrehab::ui {

class SettingsDialog : public QDialog {
    Q_OBJECT
public:
    explicit SettingsDialog(AppSettings& settings, QWidget* parent = nullptr);

    /// What the fields hold now (not yet applied).
    SettingsValues editedValues() const;
    /// Fills the fields (e.g. "Restore defaults").
    void setEditedValues(const SettingsValues& values);
    /// The problems of the current fields (shown next to them).
    const std::vector<SettingsProblem>& problems() const { return m_problems; }

    void accept() override;

private:
    void revalidate();
    QLabel* errorLabel(const char* objectName);

    AppSettings& m_settings;
    std::vector<SettingsProblem> m_problems;
    QComboBox* m_language = nullptr;
    QDoubleSpinBox* m_caution = nullptr;
    QDoubleSpinBox* m_alert = nullptr;
    QSpinBox* m_alertFraction = nullptr;
    QSpinBox* m_idleLock = nullptr;
    QCheckBox* m_sound = nullptr;
    QCheckBox* m_gameCue = nullptr;
    QComboBox* m_gameScreen = nullptr;
    QLabel* m_languageError = nullptr;
    QLabel* m_cautionError = nullptr;
    QLabel* m_alertError = nullptr;
    QLabel* m_alertFractionError = nullptr;
    QLabel* m_idleLockError = nullptr;
    QLabel* m_gameScreenError = nullptr;
    QLabel* m_cautionNote = nullptr;
    QLabel* m_scopeNote = nullptr;
    QDialogButtonBox* m_buttons = nullptr;
};

}  // namespace armrehab::ui
