// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/session/session_page.h"

#include "ui/session/trial_summary_widget.h"

#include "db/repository.h"
#include "db/sensor_store.h"
#include "ui/calibration/calibration_wizard.h"

#include <QHostInfo>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QResizeEvent>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QSplitter>
#include <QStackedWidget>
#include <QSizePolicy>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace armrehab::ui {
namespace {

QFont scaled(QFont font, double factor, bool bold) {
    font.setPointSizeF(font.pointSizeF() * factor);
    font.setBold(bold);
    return font;
}

}  // namespace

SessionPage::SessionPage(SessionRunner& runner, QWidget* parent) : QWidget(parent), m_runner(runner) {
    setObjectName(QStringLiteral("sessionPage"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    // On the left, a side panel: the setup form or the phase bar; on the
    // right, always: the live area (the virtual patient's demo while idle) or
    // the trial summary. Side by side, not one above the other, so that the
    // window fits a 1366 × 768 screen (#10: stacked, it needed 1044 px of
    // height); the panel scrolls when it is taller than the page, and the
    // therapist can drag it narrower or closed (the session's actions are
    // also in the Session menu, with shortcuts).
    m_split = new QSplitter(Qt::Horizontal, this);
    m_split->setObjectName(QStringLiteral("sessionSplit"));
    m_panel = new QScrollArea(m_split);
    m_panel->setObjectName(QStringLiteral("sessionPanel"));
    m_panel->setWidgetResizable(true);
    m_panel->setFrameShape(QFrame::NoFrame);
    m_panel->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* panelContent = new QWidget;
    auto* panelLayout = new QVBoxLayout(panelContent);
    panelLayout->setContentsMargins(0, 0, 0, 0);
    m_stack = new QStackedWidget(panelContent);
    m_stack->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Maximum);
    panelLayout->addWidget(m_stack);
    panelLayout->addStretch(1);
    buildSetup();
    buildPhaseBar();
    m_panel->setWidget(panelContent);
    m_body = new QStackedWidget(m_split);
    m_liveArea = new QWidget(m_body);
    m_liveArea->setObjectName(QStringLiteral("liveArea"));
    auto* liveLayout = new QVBoxLayout(m_liveArea);
    liveLayout->setContentsMargins(0, 0, 0, 0);
    m_summary = new TrialSummaryWidget(m_body);
    m_body->addWidget(m_liveArea);
    m_body->addWidget(m_summary);
    m_split->addWidget(m_panel);
    m_split->addWidget(m_body);
    m_split->setStretchFactor(0, 0);
    m_split->setStretchFactor(1, 1);
    m_split->setCollapsible(1, false);
    // Under both, across the whole width, the live charts (setLiveCharts): in
    // a third of the window they keep their joint names whole.
    m_rows = new QSplitter(Qt::Vertical, this);
    m_rows->setObjectName(QStringLiteral("liveSplitter"));
    m_rows->setChildrenCollapsible(false);
    m_rows->addWidget(m_split);
    m_chartsArea = new QWidget(m_rows);
    m_chartsArea->setObjectName(QStringLiteral("liveChartsArea"));
    auto* chartsLayout = new QVBoxLayout(m_chartsArea);
    chartsLayout->setContentsMargins(0, 0, 0, 0);
    m_rows->addWidget(m_chartsArea);
    m_rows->setStretchFactor(0, 3);
    m_rows->setStretchFactor(1, 2);
    connect(m_rows, &QSplitter::splitterMoved, this, [this] { m_rowsMoved = true; });
    layout->addWidget(m_rows, 1);

    // Actions with shortcuts; the window also puts them in its Session menu.
    m_startTrial = new QAction(this);
    m_startTrial->setObjectName(QStringLiteral("actionStartTrial"));
    m_startTrial->setShortcut(QKeySequence(Qt::Key_F5));
    connect(m_startTrial, &QAction::triggered, &m_runner, &SessionRunner::startTrial);
    m_pause = new QAction(this);
    m_pause->setObjectName(QStringLiteral("actionPause"));
    m_pause->setShortcut(QKeySequence(Qt::Key_Space));
    connect(m_pause, &QAction::triggered, this, [this]() {
        if (m_runner.canPause()) m_runner.pause();
        else if (m_runner.canResume()) m_runner.resume();
    });
    m_next = new QAction(this);
    m_next->setObjectName(QStringLiteral("actionNextTrial"));
    m_next->setShortcut(QKeySequence(Qt::Key_F6));
    connect(m_next, &QAction::triggered, this, [this]() {
        const SessionPhase phase = m_runner.phase();
        if (phase == SessionPhase::Finished || phase == SessionPhase::Aborted) {
            m_stack->setCurrentWidget(m_setup);  // a new session starts from the form
            m_setup->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Maximum);
            m_session->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Ignored);
            emit sessionClosed();
            return;
        }
        m_runner.nextTrial();
    });
    m_abort = new QAction(this);
    m_abort->setObjectName(QStringLiteral("actionAbort"));
    m_abort->setShortcut(QKeySequence(Qt::Key_Escape));
    connect(m_abort, &QAction::triggered, this, [this]() {
        if (!m_runner.isActive()) return;
        const auto answer = QMessageBox::question(
            this, tr("Abort the session?"),
            tr("The trial in progress is stored as aborted; everything recorded so far is kept."),
            QMessageBox::Abort | QMessageBox::Cancel, QMessageBox::Cancel);
        if (answer == QMessageBox::Abort) m_runner.abort();
    });
    m_endSession = new QAction(this);
    m_endSession->setObjectName(QStringLiteral("actionEndSession"));
    m_endSession->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    connect(m_endSession, &QAction::triggered, &m_runner, &SessionRunner::finishSession);
    for (QAction* a : {m_startTrial, m_pause, m_next, m_abort, m_endSession}) {
        a->setShortcutContext(Qt::WindowShortcut);
        addAction(a);
    }
    connect(m_startTrialButton, &QPushButton::clicked, m_startTrial, &QAction::trigger);
    connect(m_pauseButton, &QPushButton::clicked, m_pause, &QAction::trigger);
    connect(m_nextButton, &QPushButton::clicked, m_next, &QAction::trigger);
    connect(m_abortButton, &QPushButton::clicked, m_abort, &QAction::trigger);
    connect(m_endButton, &QPushButton::clicked, m_endSession, &QAction::trigger);

    connect(&m_runner, &SessionRunner::phaseChanged, this, &SessionPage::onPhase);
    connect(&m_runner, &SessionRunner::calibrationStarted, this, &SessionPage::openWizard);
    connect(&m_runner, &SessionRunner::progressChanged, this, &SessionPage::onProgress);
    connect(&m_runner, &SessionRunner::trialStored, this, [this](const TrialRecord& r) {
        m_summary->showTrial(r.index, r.trunkRestraint, r.aborted, m_runner.plan().movementsPerTrial,
                             r.analysis ? r.analysis->results : db::TrialResults{}, r.analysisError);
    });
    retranslate();
    onPhase(m_runner.phase());
    connect(m_split, &QSplitter::splitterMoved, this, [this] { m_panelMoved = true; });
    fitPanel();
}

void SessionPage::fitPanel() {
    // The side panel as wide as its fields want (again after a change of
    // language: "Paciente virtual (simulación)" is longer than its English),
    // the live area takes the rest; never against the therapist's own drag.
    if (m_panelMoved) return;
    m_split->setSizes({std::max(m_panel->minimumWidth(), m_panel->widget()->sizeHint().width() +
                                                             m_panel->verticalScrollBar()->sizeHint().width()),
                       100000});
}

void SessionPage::buildSetup() {
    m_setup = new QWidget(m_stack);
    m_setup->setObjectName(QStringLiteral("sessionSetup"));
    auto* outer = new QVBoxLayout(m_setup);
    m_setupTitle = new QLabel(m_setup);
    m_setupTitle->setFont(scaled(m_setupTitle->font(), 1.6, true));
    outer->addWidget(m_setupTitle);
    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    // In the narrow side panel a long label ("Velocidad de reproducción") goes
    // above its field rather than widening the panel.
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    m_patientLabel = new QLabel(m_setup);
    m_patientLabel->setObjectName(QStringLiteral("setupPatient"));
    m_patientLabel->setFont(scaled(m_patientLabel->font(), 1.2, true));
    form->addRow(m_patientLabel);
    m_sideLabel = new QLabel(m_setup);
    m_side = new QComboBox(m_setup);
    m_side->setObjectName(QStringLiteral("setupSide"));
    m_side->setSizeAdjustPolicy(QComboBox::AdjustToContents);  // the panel is as wide as its longest choice
    m_side->addItem(QString(), QStringLiteral("right"));
    m_side->addItem(QString(), QStringLiteral("left"));
    m_sideLabel->setBuddy(m_side);
    form->addRow(m_sideLabel, m_side);
    m_sourceLabel = new QLabel(m_setup);
    m_source = new QComboBox(m_setup);
    m_source->setObjectName(QStringLiteral("setupSource"));
    m_source->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    m_source->addItem(QString(), static_cast<int>(SessionSourceKind::VirtualPatient));
    m_source->addItem(QString(), static_cast<int>(SessionSourceKind::Replay));
    m_source->addItem(QString(), static_cast<int>(SessionSourceKind::Devices));
    m_sourceLabel->setBuddy(m_source);
    form->addRow(m_sourceLabel, m_source);
    auto* replayRow = new QHBoxLayout;
    m_replayFolder = new QLineEdit(m_setup);
    m_replayFolder->setObjectName(QStringLiteral("setupReplayFolder"));
    m_browse = new QPushButton(m_setup);
    replayRow->addWidget(m_replayFolder, 1);
    replayRow->addWidget(m_browse);
    form->addRow(QString(), replayRow);
    connect(m_browse, &QPushButton::clicked, this, [this]() {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Recording to replay"), m_sessionsDirectory);
        if (!dir.isEmpty()) m_replayFolder->setText(dir);
    });
    // Paired devices: the remembered pairing (the wizard's pairing page offers it
    // first and lets the therapist change it) and the robot endpoint.
    m_pairings = new QLabel(m_setup);
    m_pairings->setObjectName(QStringLiteral("setupPairings"));
    m_pairings->setWordWrap(true);
    form->addRow(QString(), m_pairings);
    m_robotLabel = new QLabel(m_setup);
    m_robot = new QLineEdit(m_setup);
    m_robot->setObjectName(QStringLiteral("setupRobot"));
    m_robot->setPlaceholderText(QStringLiteral("localhost:47800"));
    m_robotLabel->setBuddy(m_robot);
    form->addRow(m_robotLabel, m_robot);
    m_speedLabel = new QLabel(m_setup);
    m_speed = new QDoubleSpinBox(m_setup);
    m_speed->setObjectName(QStringLiteral("setupSpeed"));
    m_speed->setRange(0.25, 100.0);
    m_speed->setDecimals(2);
    m_speed->setValue(1.0);
    m_speed->setSuffix(QStringLiteral(" ×"));
    m_speedLabel->setBuddy(m_speed);
    form->addRow(m_speedLabel, m_speed);
    m_trialsLabel = new QLabel(m_setup);
    m_trialCount = new QSpinBox(m_setup);
    m_trialCount->setObjectName(QStringLiteral("setupTrials"));
    m_trialCount->setRange(1, 8);
    m_trialCount->setValue(2);
    m_trialsLabel->setBuddy(m_trialCount);
    form->addRow(m_trialsLabel, m_trialCount);
    m_trialRows = new QVBoxLayout;
    form->addRow(QString(), m_trialRows);
    outer->addLayout(form);
    m_setupProblem = new QLabel(m_setup);
    m_setupProblem->setObjectName(QStringLiteral("setupProblem"));
    m_setupProblem->setWordWrap(true);
    m_setupProblem->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
    outer->addWidget(m_setupProblem);
    m_start = new QPushButton(m_setup);
    m_start->setObjectName(QStringLiteral("setupStart"));
    m_start->setDefault(true);
    m_start->setFont(scaled(m_start->font(), 1.3, true));
    m_start->setMinimumHeight(m_start->fontMetrics().height() * 2);
    outer->addWidget(m_start, 0, Qt::AlignLeft);
    connect(m_start, &QPushButton::clicked, this, &SessionPage::startFromForm);
    connect(m_trialCount, &QSpinBox::valueChanged, this, &SessionPage::rebuildTrialRows);
    connect(m_source, &QComboBox::currentIndexChanged, this, [this]() {
        const auto kind = static_cast<SessionSourceKind>(m_source->currentData().toInt());
        m_replayFolder->setVisible(kind == SessionSourceKind::Replay);
        m_browse->setVisible(kind == SessionSourceKind::Replay);
        m_speed->setEnabled(kind != SessionSourceKind::Devices);
        const bool devices = kind == SessionSourceKind::Devices;
        m_pairings->setVisible(devices);
        m_robot->setVisible(devices);
        m_robotLabel->setVisible(devices);
        if (devices) refreshPairings();
    });
    m_replayFolder->setVisible(false);
    m_browse->setVisible(false);
    m_pairings->setVisible(false);
    m_robot->setVisible(false);
    m_robotLabel->setVisible(false);
    rebuildTrialRows();
    m_stack->addWidget(m_setup);
}

void SessionPage::rebuildTrialRows() {
    const int n = m_trialCount->value();
    while (static_cast<int>(m_restraint.size()) > n) {
        delete m_restraint.back();
        m_restraint.pop_back();
    }
    while (static_cast<int>(m_restraint.size()) < n) {
        auto* box = new QCheckBox(m_setup);
        box->setObjectName(QStringLiteral("setupRestraint%1").arg(m_restraint.size() + 1));
        // Default plan: the first trial with restraint, the others without
        // (the paper's comparison).
        box->setChecked(m_restraint.empty());
        m_trialRows->addWidget(box);
        m_restraint.push_back(box);
    }
    for (std::size_t i = 0; i < m_restraint.size(); ++i) {
        m_restraint[i]->setText(tr("Trial %1 with trunk restraint").arg(i + 1));
    }
}

void SessionPage::buildPhaseBar() {
    m_session = new QWidget(m_stack);
    m_session->setObjectName(QStringLiteral("sessionRunning"));
    auto* layout = new QVBoxLayout(m_session);
    // In the side panel: the phase and its instruction, the meters, the buttons, one under the other.
    auto* bar = new QVBoxLayout;
    auto* text = new QVBoxLayout;
    m_phaseTitle = new QLabel(m_session);
    m_phaseTitle->setObjectName(QStringLiteral("phaseTitle"));
    m_phaseTitle->setFont(scaled(m_phaseTitle->font(), 1.8, true));
    text->addWidget(m_phaseTitle);
    m_instruction = new QLabel(m_session);
    m_instruction->setObjectName(QStringLiteral("phaseInstruction"));
    m_instruction->setWordWrap(true);
    m_instruction->setFont(scaled(m_instruction->font(), 1.2, false));
    text->addWidget(m_instruction);
    bar->addLayout(text);
    auto* meters = new QFormLayout;
    m_timeBar = new QProgressBar(m_session);
    m_timeBar->setObjectName(QStringLiteral("phaseTime"));
    m_timeBar->setRange(0, 1000);
    m_timeBar->setTextVisible(true);
    meters->addRow(m_timeBar);
    m_stillLabel = new QLabel(m_session);
    m_stillness = new QProgressBar(m_session);
    m_stillness->setObjectName(QStringLiteral("phaseStillness"));
    m_stillness->setRange(0, 100);
    m_stillLabel->setBuddy(m_stillness);
    meters->addRow(m_stillLabel, m_stillness);
    m_movements = new QLabel(m_session);
    m_movements->setObjectName(QStringLiteral("phaseMovements"));
    m_movements->setFont(scaled(m_movements->font(), 1.4, true));
    meters->addRow(m_movements);
    bar->addLayout(meters);
    auto* buttons = new QVBoxLayout;
    m_startTrialButton = new QPushButton(m_session);
    m_startTrialButton->setObjectName(QStringLiteral("buttonStartTrial"));
    m_pauseButton = new QPushButton(m_session);
    m_pauseButton->setObjectName(QStringLiteral("buttonPause"));
    m_nextButton = new QPushButton(m_session);
    m_nextButton->setObjectName(QStringLiteral("buttonNextTrial"));
    m_endButton = new QPushButton(m_session);
    m_endButton->setObjectName(QStringLiteral("buttonEndSession"));
    m_abortButton = new QPushButton(m_session);
    m_abortButton->setObjectName(QStringLiteral("buttonAbort"));
    for (QPushButton* b : {m_startTrialButton, m_pauseButton, m_nextButton, m_endButton, m_abortButton}) {
        b->setFont(scaled(b->font(), 1.15, true));
        b->setFocusPolicy(Qt::NoFocus);  // Space belongs to pause/resume, not to a focused button
        buttons->addWidget(b);
    }
    bar->addLayout(buttons);
    layout->addLayout(bar);
    layout->addStretch(1);
    m_stack->addWidget(m_session);
}

void SessionPage::setLiveArea(QWidget* widget) {
    widget->setParent(m_liveArea);
    m_liveArea->layout()->addWidget(widget);
}

void SessionPage::setLiveCharts(QWidget* widget) {
    widget->setParent(m_chartsArea);
    m_chartsArea->layout()->addWidget(widget);
}

void SessionPage::setPatient(qint64 patientId, const QString& displayName, double upperArmLengthM,
                             double forearmLengthM, const QString& affectedSide) {
    m_patientId = patientId;
    m_upperArmM = upperArmLengthM;
    m_forearmM = forearmLengthM;
    m_patientLabel->setProperty("patientName", displayName);
    if (affectedSide == QLatin1String("left") || affectedSide == QLatin1String("right")) {
        m_side->setCurrentIndex(m_side->findData(affectedSide));
    }
    retranslate();
}

void SessionPage::setCompensationLevels(double cautionM, double alertM, double fraction) {
    m_cautionM = cautionM;
    m_alertM = alertM;
    m_fraction = fraction;
}

SessionPlan SessionPage::planFromForm() const {
    SessionPlan plan;
    plan.patientId = m_patientId;
    plan.side = m_side->currentData().toString() == QLatin1String("left") ? core::ArmSide::Left : core::ArmSide::Right;
    plan.upperArmLengthM = m_upperArmM;
    plan.forearmLengthM = m_forearmM;
    plan.source = static_cast<SessionSourceKind>(m_source->currentData().toInt());
    plan.replayFolder = m_replayFolder->text();
    plan.robotEndpoint = m_robot->text().trimmed();
    plan.trunkRestraint.clear();
    for (const QCheckBox* box : m_restraint) plan.trunkRestraint.push_back(box->isChecked());
    plan.speed = m_speed->value();
    plan.sessionsDirectory = m_sessionsDirectory;
    plan.compensation.cautionDisplacementM = m_cautionM;
    plan.compensation.alertDisplacementM = m_alertM;
    plan.compensation.alertFraction = m_fraction;
    plan.compensation.cautionFraction = m_fraction;
    plan.seed = static_cast<std::uint64_t>(QDateTime::currentMSecsSinceEpoch());
    return plan;
}

void SessionPage::startFromForm() {
    const SessionPlan plan = planFromForm();
    if (plan.patientId <= 0) {
        m_setupProblem->setText(tr("Choose a patient in the patient list first."));
        return;
    }
    if (plan.source == SessionSourceKind::Replay && plan.replayFolder.isEmpty()) {
        m_setupProblem->setText(tr("Choose the recording to replay."));
        return;
    }
    m_setupProblem->clear();
    if (plan.source == SessionSourceKind::Devices) emit devicesRequested(plan);
    m_runner.start(plan);
}

void SessionPage::refreshPairings() {
    m_rememberedText.clear();
    db::Repository* repo = m_runner.repository();
    if (repo == nullptr) return retranslate();
    try {
        const db::SensorStore store(repo->database(), repo->actor());
        for (const db::SensorPairing& p : store.pairings(QHostInfo::localHostName())) {
            const QString label = p.sensor.label.isEmpty() ? p.sensor.serial : p.sensor.label;
            m_rememberedText << p.bodySite + QLatin1Char('\t') + label;
            if (p.bodySite == QLatin1String("robot") && m_robot->text().isEmpty()) m_robot->setText(p.sensor.serial);
        }
    } catch (const std::exception&) {
        // Only the suggestion is lost: the wizard's pairing page lists the ports.
    }
    retranslate();
}

void SessionPage::openWizard() {
    auto* logic = m_runner.calibration();
    if (logic == nullptr) return;
    if (m_wizard) m_wizard->deleteLater();
    auto* wizard = new calibration::CalibrationWizard(*logic, m_runner.pairing(), this);
    wizard->setObjectName(QStringLiteral("sessionCalibrationWizard"));
    wizard->setWindowModality(Qt::WindowModal);
    wizard->setAcceptHandler([this](QString* why) { return m_runner.acceptCalibration(why); });
    connect(wizard, &QWizard::rejected, this, [this] {
        if (m_runner.phase() == SessionPhase::Calibrating) m_runner.abort();
    });
    m_wizard = wizard;
    wizard->resize(840, 640);
    wizard->show();
}

void SessionPage::onPhase(SessionPhase phase) {
    const bool setup = phase == SessionPhase::Idle || phase == SessionPhase::Failed;
    m_stack->setCurrentWidget(setup ? m_setup : m_session);
    // The stack takes the height of the page shown, not of the taller one.
    m_setup->setSizePolicy(QSizePolicy::Preferred, setup ? QSizePolicy::Maximum : QSizePolicy::Ignored);
    m_session->setSizePolicy(QSizePolicy::Preferred, setup ? QSizePolicy::Ignored : QSizePolicy::Maximum);
    m_stack->updateGeometry();
    if (phase == SessionPhase::Failed) {
        m_setupProblem->setText(tr("The session could not go on: %1").arg(m_runner.lastProblem()));
    }
    const bool summary = phase == SessionPhase::TrialSummary || phase == SessionPhase::Finished ||
                         phase == SessionPhase::Aborted || phase == SessionPhase::Analysing;
    m_body->setCurrentWidget(summary ? static_cast<QWidget*>(m_summary) : m_liveArea);
    // The summary takes the charts' place too; the body is as tall as the page shown.
    m_chartsArea->setVisible(!summary);
    fitRows();
    m_summary->setSizePolicy(QSizePolicy::Preferred, summary ? QSizePolicy::Preferred : QSizePolicy::Ignored);
    m_liveArea->setSizePolicy(QSizePolicy::Preferred, summary ? QSizePolicy::Ignored : QSizePolicy::Preferred);
    m_body->updateGeometry();
    if (phase == SessionPhase::Calibrating) {
        // The wizard shows its own meters and countdowns.
        m_timeBar->setVisible(false);
        m_stillness->setVisible(false);
        m_stillLabel->setVisible(false);
    }
    // The movement counter belongs to a running trial: the summary has the
    // trial's own count (the game's last progress tick can lag its last delivery).
    if (phase != SessionPhase::TrialRunning && phase != SessionPhase::TrialPaused) m_movements->setVisible(false);
    if (phase != SessionPhase::Calibrating && m_wizard) {
        m_wizard->hide();
        m_wizard->deleteLater();
        m_wizard = nullptr;
    }
    retranslate();
    updateActions();
}

void SessionPage::onProgress(const PhaseProgress& p) {
    if (p.durationS > 0.0) {
        m_timeBar->setVisible(true);
        m_timeBar->setValue(static_cast<int>(std::clamp(p.elapsedS / p.durationS, 0.0, 1.0) * 1000.0));
        m_timeBar->setFormat(tr("%1 s left").arg(QLocale().toString(std::max(0.0, p.durationS - p.elapsedS), 'f', 0)));
    } else {
        m_timeBar->setVisible(false);
    }
    const SessionPhase phase = m_runner.phase();
    const bool calibrating =
        phase == SessionPhase::Dock || phase == SessionPhase::ReferencePose || phase == SessionPhase::Carry;
    m_stillness->setVisible(calibrating);
    m_stillLabel->setVisible(calibrating);
    const int still = static_cast<int>(std::lround(p.stillness * 100.0));
    m_stillness->setValue(still);
    m_stillness->setFormat(still >= 80 ? tr("still") : tr("moving"));
    m_stillness->setStyleSheet(still >= 80 ? QStringLiteral("QProgressBar::chunk { background: #1a7f37; }")
                                           : QStringLiteral("QProgressBar::chunk { background: #d4a017; }"));
    const bool trial = phase == SessionPhase::TrialRunning || phase == SessionPhase::TrialPaused;
    m_movements->setVisible(trial);
    // The movement under way (the first while none is done), not the count done.
    m_movements->setText(tr("Movement %1 of %2")
                             .arg(std::clamp(p.movementsDone + 1, 1, std::max(1, p.movementsPlanned)))
                             .arg(p.movementsPlanned));
}

void SessionPage::updateActions() {
    const SessionPhase phase = m_runner.phase();
    m_startTrial->setEnabled(m_runner.canStartTrial());
    m_pause->setEnabled(m_runner.canPause() || m_runner.canResume());
    m_next->setEnabled(m_runner.canGoOn() || phase == SessionPhase::Finished || phase == SessionPhase::Aborted);
    m_abort->setEnabled(m_runner.isActive());
    m_endSession->setEnabled(phase == SessionPhase::TrialSummary || phase == SessionPhase::ReadyForTrial);
    m_startTrialButton->setVisible(m_startTrial->isEnabled());
    m_pauseButton->setVisible(m_pause->isEnabled());
    m_nextButton->setVisible(m_next->isEnabled());
    m_endButton->setVisible(m_endSession->isEnabled());
    m_abortButton->setVisible(m_abort->isEnabled());
}

void SessionPage::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    fitRows();
}

void SessionPage::fitRows() {
    // The charts get 40 % of the height, and never less than their wrapped
    // titles and legends need (the rest to the 3D view and the game), until
    // the therapist drags the splitter.
    if (m_rowsMoved || m_chartsArea->isHidden()) return;
    const int h = height();
    const int charts = std::max(m_chartsArea->sizeHint().height(), static_cast<int>(0.4 * h));
    m_rows->setSizes({std::max(0, h - charts - m_rows->handleWidth()), charts});
}

void SessionPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void SessionPage::retranslate() {
    m_setupTitle->setText(tr("New session"));
    const QString name = m_patientLabel->property("patientName").toString();
    m_patientLabel->setText(m_patientId > 0 ? tr("Patient: %1").arg(name) : tr("No patient chosen yet"));
    m_sideLabel->setText(tr("&Arm"));
    m_side->setItemText(0, tr("Right arm"));
    m_side->setItemText(1, tr("Left arm"));
    m_sourceLabel->setText(tr("S&ource"));
    m_source->setItemText(0, tr("Virtual patient (simulation)"));
    m_source->setItemText(1, tr("Replay a recording"));
    m_source->setItemText(2, tr("Paired sensors and robot"));
    m_replayFolder->setPlaceholderText(tr("Session folder"));
    m_browse->setText(tr("&Browse…"));
    m_speedLabel->setText(tr("Playback &speed"));
    m_robotLabel->setText(tr("&Robot (host:port)"));
    {
        QStringList parts;
        for (const QString& line : m_rememberedText) {
            const QString site = line.section(QLatin1Char('\t'), 0, 0), label = line.section(QLatin1Char('\t'), 1);
            const QString where = site == QLatin1String("upper_arm") ? tr("upper arm")
                                  : site == QLatin1String("shoulder") ? tr("shoulder")
                                                                      : tr("robot");
            parts << tr("%1: %2").arg(where, label);
        }
        m_pairings->setText(parts.isEmpty()
                                ? tr("No remembered pairing on this workstation: the calibration wizard starts with the "
                                     "pairing (Bluetooth units and serial ports).")
                                : tr("Remembered pairing (offered first in the calibration wizard): %1.")
                                      .arg(parts.join(QStringLiteral("; "))));
    }
    m_trialsLabel->setText(tr("&Trials"));
    for (std::size_t i = 0; i < m_restraint.size(); ++i) {
        m_restraint[i]->setText(tr("Trial %1 with trunk restraint").arg(i + 1));
    }
    m_start->setText(tr("&Start session"));
    m_stillLabel->setText(tr("Stillness"));

    const int trial = m_runner.currentTrial();
    const int trials = static_cast<int>(m_runner.trials().size());
    QString title;
    QString what;
    switch (m_runner.phase()) {
        case SessionPhase::Idle:
        case SessionPhase::Failed: break;
        case SessionPhase::Preparing:
            title = tr("Preparing…");
            what = m_runner.plan().source == SessionSourceKind::VirtualPatient
                       ? tr("Simulating the virtual patient for the game's targets.")
                       : tr("Opening the recording.");
            break;
        case SessionPhase::Calibrating:
            title = tr("Calibration");
            what = m_runner.plan().source == SessionSourceKind::Devices
                       ? tr("Follow the calibration wizard: pair the sensors and the robot, then the self-checks, "
                            "the dock, the placement, the lengths and the reference pose.")
                       : tr("Follow the calibration wizard: the virtual patient does what each step asks.");
            break;
        case SessionPhase::Dock:
            title = tr("Calibration 1/2: sensor on the dock");
            what = tr("Leave the shoulder sensor on the robot's dock and do not touch it.");
            break;
        case SessionPhase::Carry:
            title = tr("Calibration: sensor to the shoulder");
            what = tr("Strap the shoulder sensor on the patient's shoulder.");
            break;
        case SessionPhase::ReferencePose:
            title = tr("Calibration 2/2: reference pose");
            what = tr("The patient holds the reference posture still: upper arm hanging, elbow at 90°, hand on "
                      "the handle.");
            break;
        case SessionPhase::ReadyForTrial:
            title = tr("Ready for trial %1 of %2").arg(trial).arg(trials);
            what = trial > 0 && trial <= trials && m_runner.trials()[static_cast<std::size_t>(trial - 1)].trunkRestraint
                       ? tr("With trunk restraint. Press Start trial (F5) when the patient is ready.")
                       : tr("Without trunk restraint. Press Start trial (F5) when the patient is ready.");
            break;
        case SessionPhase::TrialRunning:
            title = tr("Trial %1 of %2").arg(trial).arg(trials);
            what = tr("Space pauses, Esc aborts.");
            break;
        case SessionPhase::TrialPaused:
            title = tr("Trial %1 paused").arg(trial);
            what = tr("Press Space to resume.");
            break;
        case SessionPhase::Analysing:
            title = tr("Analysing trial %1…").arg(trial);
            what = tr("Reconstructing the recording at full accuracy.");
            break;
        case SessionPhase::TrialSummary:
            title = tr("Trial %1 done").arg(trial);
            what = trial < trials ? tr("Next trial: F6. End the session: Ctrl+E.")
                                  : tr("Last trial done. F6 ends the session.");
            break;
        case SessionPhase::Finished:
            title = tr("Session finished");
            what = tr("The results are stored in the patient's history.");
            break;
        case SessionPhase::Aborted:
            title = tr("Session aborted");
            what = tr("Everything recorded until the abort is kept; the trial is marked aborted.");
            break;
    }
    m_phaseTitle->setText(title);
    m_instruction->setText(what);
    m_startTrialButton->setText(tr("Start trial (F5)"));
    m_pauseButton->setText(m_runner.phase() == SessionPhase::TrialPaused ? tr("Resume (Space)") : tr("Pause (Space)"));
    m_nextButton->setText(m_runner.phase() == SessionPhase::TrialSummary && trial < trials ? tr("Next trial (F6)")
                                                                                          : tr("Done (F6)"));
    m_endButton->setText(tr("End session (Ctrl+E)"));
    m_abortButton->setText(tr("Abort (Esc)"));
    m_startTrial->setText(tr("&Start Trial"));
    m_pause->setText(tr("&Pause / Resume"));
    m_next->setText(tr("&Next Trial"));
    m_abort->setText(tr("&Abort Session"));
    m_endSession->setText(tr("&End Session"));
    // The side panel is as wide as its widest field or button in this
    // language (it scrolls vertically, never sideways).
    if (m_panel != nullptr && m_panel->widget() != nullptr) {
        m_panel->setMinimumWidth(m_panel->widget()->minimumSizeHint().width() +
                                 m_panel->verticalScrollBar()->sizeHint().width());
        fitPanel();
    }
}

}  // namespace armrehab::ui
