// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/settings/settings_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScreen>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

namespace armrehab::ui {
namespace {

/// A field with its validation message underneath, for a form row.
QWidget* withMessage(QWidget* field, QLabel* message, QWidget* parent) {
    auto* box = new QWidget(parent);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(field);
    layout->addWidget(message);
    return box;
}

}  // namespace

QLabel* SettingsDialog::errorLabel(const char* objectName) {
    auto* label = new QLabel(this);
    label->setObjectName(QLatin1String(objectName));
    label->setWordWrap(true);
    label->setStyleSheet(QStringLiteral("color: #b00020;"));
    label->setVisible(false);
    return label;
}

SettingsDialog::SettingsDialog(AppSettings& settings, QWidget* parent) : QDialog(parent), m_settings(settings) {
    setObjectName(QStringLiteral("settingsDialog"));
    setWindowTitle(tr("Settings"));

    m_language = new QComboBox(this);
    m_language->setObjectName(QStringLiteral("language"));
    // Each language in its own words, so that a user who cannot read the
    // current one still finds theirs.
    m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
    m_language->addItem(QStringLiteral("Español"), QStringLiteral("es"));
    m_languageError = errorLabel("languageError");

    m_caution = new QDoubleSpinBox(this);
    m_caution->setObjectName(QStringLiteral("caution"));
    m_caution->setDecimals(1);
    m_caution->setSingleStep(0.5);
    m_caution->setRange(SettingsLimits::kMinCautionM * 100.0, SettingsLimits::kMaxCautionM * 100.0);
    m_caution->setSuffix(tr(" cm"));
    m_cautionError = errorLabel("cautionError");
    m_cautionNote = new QLabel(tr("A therapist-set tier below the alert; not evidence-based for stroke."), this);
    m_cautionNote->setObjectName(QStringLiteral("cautionNote"));
    m_cautionNote->setWordWrap(true);

    m_alert = new QDoubleSpinBox(this);
    m_alert->setObjectName(QStringLiteral("alert"));
    m_alert->setDecimals(1);
    m_alert->setSingleStep(0.5);
    m_alert->setRange(SettingsLimits::kMinAlertM * 100.0, SettingsLimits::kMaxAlertM * 100.0);
    m_alert->setSuffix(tr(" cm"));
    m_alertError = errorLabel("alertError");

    m_alertFraction = new QSpinBox(this);
    m_alertFraction->setObjectName(QStringLiteral("alertFraction"));
    m_alertFraction->setRange(static_cast<int>(SettingsLimits::kMinAlertFraction * 100.0),
                              static_cast<int>(SettingsLimits::kMaxAlertFraction * 100.0));
    m_alertFraction->setSuffix(tr(" % of the movement"));
    m_alertFractionError = errorLabel("alertFractionError");

    m_idleLock = new QSpinBox(this);
    m_idleLock->setObjectName(QStringLiteral("idleLock"));
    m_idleLock->setRange(SettingsLimits::kMinIdleLockMinutes, SettingsLimits::kMaxIdleLockMinutes);
    m_idleLock->setSuffix(tr(" min"));
    m_idleLockError = errorLabel("idleLockError");

    m_sound = new QCheckBox(tr("Play a sound on alerts"), this);
    m_sound->setObjectName(QStringLiteral("sound"));
    m_gameCue = new QCheckBox(tr("Show a cue to the patient in the game"), this);
    m_gameCue->setObjectName(QStringLiteral("gameCue"));

    m_gameScreen = new QComboBox(this);
    m_gameScreen->setObjectName(QStringLiteral("gameScreen"));
    m_gameScreen->addItem(tr("Second monitor when attached, otherwise a tab"),
                          QString::fromLatin1(SettingsValues::kGameScreenAuto));
    m_gameScreen->addItem(tr("Always a tab of the main window"), QString::fromLatin1(SettingsValues::kGameScreenWindow));
    const auto screens = QGuiApplication::screens();
    for (int i = 0; i < screens.size(); ++i) {
        const QScreen* screen = screens[i];
        const QSize size = screen->size();
        m_gameScreen->addItem(tr("Monitor %1: %2 (%3 × %4)")
                                  .arg(i + 1)
                                  .arg(screen->name())
                                  .arg(size.width())
                                  .arg(size.height()),
                              screen->name());
    }
    m_gameScreenError = errorLabel("gameScreenError");

    auto* general = new QGroupBox(tr("General"), this);
    auto* generalForm = new QFormLayout(general);
    generalForm->addRow(tr("La&nguage:"), withMessage(m_language, m_languageError, general));
    auto* languageNote = new QLabel(tr("The new language applies as soon as the settings are saved."), general);
    languageNote->setWordWrap(true);
    generalForm->addRow(QString(), languageNote);
    generalForm->addRow(tr("&Lock the screen after:"), withMessage(m_idleLock, m_idleLockError, general));

    auto* compensation = new QGroupBox(tr("Trunk compensation"), this);
    auto* compensationForm = new QFormLayout(compensation);
    compensationForm->addRow(tr("&Caution at shoulder displacement:"),
                             withMessage(m_caution, m_cautionError, compensation));
    compensationForm->addRow(QString(), m_cautionNote);
    compensationForm->addRow(tr("&Alert at shoulder displacement:"), withMessage(m_alert, m_alertError, compensation));
    compensationForm->addRow(tr("Alert when above it for &more than:"),
                             withMessage(m_alertFraction, m_alertFractionError, compensation));
    m_scopeNote = new QLabel(tr("Defaults: alert above 10 cm for more than 20 % of a movement (Passon 2020). "
                                "They apply to every patient whose record does not set levels of their own."),
                             compensation);
    m_scopeNote->setObjectName(QStringLiteral("scopeNote"));
    m_scopeNote->setWordWrap(true);
    compensationForm->addRow(m_scopeNote);

    auto* feedback = new QGroupBox(tr("Feedback and game"), this);
    auto* feedbackForm = new QFormLayout(feedback);
    feedbackForm->addRow(m_sound);
    feedbackForm->addRow(m_gameCue);
    feedbackForm->addRow(tr("Show the &game on:"), withMessage(m_gameScreen, m_gameScreenError, feedback));

    m_buttons = new QDialogButtonBox(
        QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);
    m_buttons->button(QDialogButtonBox::Ok)->setDefault(true);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
            [this] { setEditedValues(SettingsValues{}); });

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(general);
    layout->addWidget(compensation);
    layout->addWidget(feedback);
    layout->addWidget(m_buttons);

    setTabOrder(m_language, m_idleLock);
    setTabOrder(m_idleLock, m_caution);
    setTabOrder(m_caution, m_alert);
    setTabOrder(m_alert, m_alertFraction);
    setTabOrder(m_alertFraction, m_sound);
    setTabOrder(m_sound, m_gameCue);
    setTabOrder(m_gameCue, m_gameScreen);
    setTabOrder(m_gameScreen, m_buttons);

    setEditedValues(m_settings.values());
    for (auto* spin : {m_caution, m_alert}) {
        connect(spin, &QDoubleSpinBox::valueChanged, this, &SettingsDialog::revalidate);
    }
    for (auto* spin : {m_alertFraction, m_idleLock}) connect(spin, &QSpinBox::valueChanged, this, &SettingsDialog::revalidate);
    for (auto* combo : {m_language, m_gameScreen}) {
        connect(combo, &QComboBox::currentIndexChanged, this, &SettingsDialog::revalidate);
    }
    revalidate();
}

SettingsValues SettingsDialog::editedValues() const {
    SettingsValues v;
    v.language = m_language->currentData().toString();
    v.cautionDisplacementM = m_caution->value() / 100.0;
    v.alertDisplacementM = m_alert->value() / 100.0;
    v.alertFractionOfMovement = m_alertFraction->value() / 100.0;
    v.idleLockMinutes = m_idleLock->value();
    v.soundEnabled = m_sound->isChecked();
    v.gameCueEnabled = m_gameCue->isChecked();
    v.gameScreen = m_gameScreen->currentData().toString();
    return v;
}

void SettingsDialog::setEditedValues(const SettingsValues& v) {
    const int language = m_language->findData(v.language);
    m_language->setCurrentIndex(language >= 0 ? language : 0);
    m_caution->setValue(v.cautionDisplacementM * 100.0);
    m_alert->setValue(v.alertDisplacementM * 100.0);
    m_alertFraction->setValue(static_cast<int>(std::lround(v.alertFractionOfMovement * 100.0)));
    m_idleLock->setValue(v.idleLockMinutes);
    m_sound->setChecked(v.soundEnabled);
    m_gameCue->setChecked(v.gameCueEnabled);
    int screen = m_gameScreen->findData(v.gameScreen);
    if (screen < 0) {
        // A monitor that is not attached now: keep the choice visible.
        m_gameScreen->addItem(tr("Monitor %1 (not attached)").arg(v.gameScreen), v.gameScreen);
        screen = m_gameScreen->count() - 1;
    }
    m_gameScreen->setCurrentIndex(screen);
    revalidate();
}

void SettingsDialog::revalidate() {
    m_problems = validateSettings(editedValues());
    using F = SettingsProblem::Field;
    const std::pair<F, QLabel*> labels[] = {{F::Language, m_languageError},   {F::Caution, m_cautionError},
                                            {F::Alert, m_alertError},         {F::AlertFraction, m_alertFractionError},
                                            {F::IdleLock, m_idleLockError},   {F::GameScreen, m_gameScreenError}};
    for (const auto& [field, label] : labels) {
        QString text;
        for (const SettingsProblem& p : m_problems) {
            if (p.field == field) text = p.message;
        }
        label->setText(text);
        label->setVisible(!text.isEmpty());
    }
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(m_problems.empty());
}

void SettingsDialog::accept() {
    m_problems = m_settings.apply(editedValues());
    if (!m_problems.empty()) {
        revalidate();
        return;
    }
    QDialog::accept();
}

}  // namespace armrehab::ui
