// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/main_window.h"

#include "core/version.h"
#include "db/database.h"
#include "db/repository.h"
#include "devices/live_session.h"
#include "ui/accounts/accounts_controller.h"
#include "ui/alerts/alert_sound.h"
#include "ui/alerts/compensation_banner.h"
#include "ui/alerts/compensation_map.h"
#include "ui/alerts/compensation_monitor.h"
#include "ui/app_environment.h"
#include "ui/live/device_session_player.h"
#include "ui/live/simulated_patient_player.h"
#include "ui/plots/live_plots_widget.h"
#include "ui/plots/previous_rom.h"
#include "ui/export/export_dialog.h"
#include "ui/game/roulette_game.h"
#include "ui/history/history_logic.h"
#include "ui/history/history_view.h"
#include "ui/report/report_printing.h"
#include "ui/report/report_renderer.h"
#include "ui/game/roulette_widget.h"
#include "ui/game/roulette_window.h"
#include "ui/patients/patient_browser.h"
#include "ui/patients/patient_editor.h"
#include "ui/patients/patient_widgets.h"
#include "ui/session/session_page.h"
#include "ui/session/session_summary_dialog.h"
#include "ui/session/trial_summary_widget.h"
#include "ui/session/session_runner.h"
#include "ui/settings/app_settings.h"
#include "ui/settings/settings_dialog.h"
#include "ui/view3d/arm_scene.h"
#include "ui/view3d/gl_support.h"
#include "ui/view3d/view3d_panel.h"
#include "ui/view3d/vtk_view_widget.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QFileDialog>
#include <QIcon>
#include <QKeySequence>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>
#include <QTranslator>
#include <QVBoxLayout>

#include <cmath>

namespace armrehab::ui {

MainWindow::MainWindow(db::Database& database, QWidget* parent)
    : QMainWindow(parent), m_database(database) {
    setObjectName(QStringLiteral("mainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/armrehab.svg")));

    m_settings = new AppSettings(nullptr, this);
    m_accounts = std::make_unique<AccountsController>(m_database, db::UserStoreParams{}, this);
    m_runner = new SessionRunner(nullptr, this);

    // Nothing of a patient is on screen until someone has logged in.
    m_pages = new QStackedWidget(this);
    m_lockedNotice = new QLabel(m_pages);
    m_lockedNotice->setObjectName(QStringLiteral("lockedNotice"));
    m_lockedNotice->setAlignment(Qt::AlignCenter);
    m_lockedNotice->setWordWrap(true);
    QFont big = m_lockedNotice->font();
    big.setPointSizeF(big.pointSizeF() * 1.5);
    m_lockedNotice->setFont(big);
    m_pages->addWidget(m_lockedNotice);

    m_tabs = new QTabWidget(m_pages);
    m_tabs->setObjectName(QStringLiteral("workspace"));
    m_pages->addWidget(m_tabs);
    setCentralWidget(m_pages);

    // The session tab: the setup form or the phase bar in a side panel, the
    // live area (banner, 3D arm, game) beside it, the plots under both.
    m_sessionPage = new SessionPage(*m_runner, m_tabs);
    m_sessionPage->setSessionsDirectory(sessionsDirectory());
    // Live area: the compensation banner over the 3D arm and the game.
    auto* liveArea = new QWidget;
    auto* liveLayout = new QVBoxLayout(liveArea);
    liveLayout->setContentsMargins(0, 0, 0, 0);
    m_monitor = new CompensationMonitor(this);
    m_banner = new CompensationBanner(liveArea);
    m_banner->setMonitor(m_monitor);
    // Its full height where there is room, its minimum (five lines) on a
    // 768 px screen (#10).
    m_banner->setSizePolicy(m_banner->sizePolicy().horizontalPolicy(), QSizePolicy::Maximum);
    liveLayout->addWidget(m_banner);
    m_sound = new AlertSound(this);
    m_sound->setMonitor(m_monitor);
    auto* top = new QSplitter(Qt::Horizontal, liveArea);
    m_view3d = new View3DPanel(top);
    top->addWidget(m_view3d);
    m_game = new RouletteWidget(top);
    m_game->setObjectName(QStringLiteral("gameView"));
    // Here the game is the therapist's preview (the patient plays it full
    // screen on a second monitor, or in a tab): it may be as low as the 3D
    // view, so that the session page fits a 1366 × 768 screen (#10).
    m_game->setMinimumHeight(240);
    top->addWidget(m_game);
    // The 3D view and the game side by side in halves.
    top->setChildrenCollapsible(false);
    top->setSizes({1000, 1000});
    liveLayout->addWidget(top, 1);
    // The three charts side by side under the side panel, the 3D view and
    // the game, across the page (the panel keeps refreshing them wherever
    // they are).
    m_plots = new LivePlotsPanel(this);
    m_plots->hide();
    auto* charts = new QSplitter(Qt::Horizontal);
    charts->setObjectName(QStringLiteral("liveCharts"));
    charts->addWidget(m_plots->anglesChart());
    charts->addWidget(m_plots->romChart());
    charts->addWidget(m_plots->displacementChart());
    // The angles chart's legend names five joints: it gets the most width.
    charts->setStretchFactor(0, 3);
    charts->setStretchFactor(1, 2);
    charts->setStretchFactor(2, 2);
    m_sessionPage->setLiveArea(liveArea);
    m_sessionPage->setLiveCharts(charts);
    m_map = new CompensationMapWidget;
    m_sessionPage->summary()->setCompensationMap(m_map);
    // The patients tab is built for each logged-in user (it holds the user's
    // audited repository); a placeholder keeps its place meanwhile.
    m_patientsTab = new QWidget(m_tabs);
    m_patientsTab->setObjectName(QStringLiteral("patientsTab"));
    new QVBoxLayout(m_patientsTab);
    m_tabs->addTab(m_patientsTab, QString());
    m_tabs->addTab(m_sessionPage, QString());

    createActions();

    m_statusUser = new QLabel(this);
    m_statusUser->setObjectName(QStringLiteral("statusUser"));
    statusBar()->addPermanentWidget(m_statusUser);
    m_statusDatabase = new QLabel(this);
    m_statusDatabase->setObjectName(QStringLiteral("statusDatabase"));
    statusBar()->addPermanentWidget(m_statusDatabase);
    m_statusLive = new QLabel(this);
    m_statusLive->setObjectName(QStringLiteral("statusLive"));
    statusBar()->addWidget(m_statusLive, 1);
    restoreWindowState();

    // The session's frames go to the 3D view and the plots.
    connect(m_runner, &SessionRunner::frameReady, this, &MainWindow::showFrame);
    connect(m_runner, &SessionRunner::frameReady, m_plots, &LivePlotsPanel::addFrame);
    connect(m_runner, &SessionRunner::frameReady, m_monitor, &CompensationMonitor::addFrame);
    connect(m_runner, &SessionRunner::phaseChanged, this, [this](SessionPhase phase) {
        if (phase == SessionPhase::Preparing) {
            m_player->stop();  // the session's own frames replace the demo
            m_statusLive->clear();
            m_plots->model().clear();
            m_monitor->reset();
            // ROM so far against the patient's previous session.
            if (db::Repository* repo = m_accounts->session().repository()) {
                try {
                    m_plots->model().setPreviousSession(previousSessionRom(*repo, m_runner->plan().patientId, {}));
                } catch (const std::exception& e) {
                    qWarning("previous session: %s", e.what());
                }
            }
        }
        if (phase == SessionPhase::Dock && m_runner->meta()) {
            if (m_runner->meta()->exercise) m_view3d->setExercise(*m_runner->meta()->exercise);
            m_view3d->setArmSide(m_runner->meta()->side);
        }
        if (phase == SessionPhase::TrialRunning && m_runner->progress().movementsDone == 0) {
            m_plots->resetTrial();
            m_monitor->reset();
        }
    });
    connect(m_runner, &SessionRunner::gameChanged, m_game, [this](RouletteGame* game) {
        m_game->setGame(game);
        if (m_gameWindow) m_gameWindow->view()->setGame(game);
    });
    connect(m_runner, &SessionRunner::gameEvent, this, [this](const core::SessionEvent& e) {
        if (e.kind == core::SessionEventKind::TargetShown) {
            m_view3d->setHighlightedTarget(e.target);
            const RouletteGame* game = m_runner->game();
            m_monitor->setMovement(game ? game->completedMovements() : 0, e.target);
        } else if (e.kind == core::SessionEventKind::TargetDelivered || e.kind == core::SessionEventKind::TrialEnd ||
                   e.kind == core::SessionEventKind::TrialAbort) {
            m_monitor->setMovement({}, {});
            m_view3d->setHighlightedTarget(-1);
        }
    });
    connect(m_runner, &SessionRunner::frameReady, m_game, [this]() {
        m_game->refresh();
        if (m_gameWindow) m_gameWindow->view()->refresh();
    });
    connect(m_monitor, &CompensationMonitor::levelChanged, this, [this](AlertLevel level, double) {
        m_view3d->setCompensationLevel(level == AlertLevel::Alert     ? ArmScene::Compensation::Alert
                                       : level == AlertLevel::Caution ? ArmScene::Compensation::Caution
                                                                      : ArmScene::Compensation::None);
        m_runner->setCompensationCue(level == AlertLevel::Alert && m_settings->values().gameCueEnabled);
    });
    connect(m_runner, &SessionRunner::trialStored, this, [this](const TrialRecord& record) {
        CompensationMap map;
        if (record.analysis) map.addTrialResults(record.analysis->results, m_compensationLevels.alertM);
        m_map->setMap(map);
    });
    connect(m_runner, &SessionRunner::problem, this,
            [this](const QString& message) { statusBar()->showMessage(message, 15000); });

    // When nothing runs, the virtual patient shows the whole chain working
    // (simulated devices → online reconstruction → 3D view). A window started
    // for a live session never starts it (startLiveSession before show()).
    m_player = new SimulatedPatientPlayer(this);
    connect(m_player, &SimulatedPatientPlayer::frameReady, this, &MainWindow::showFrame);
    connect(m_player, &SimulatedPatientPlayer::statusChanged, m_statusLive, &QLabel::setText);
    m_demoWanted = QSettings().value(QStringLiteral("simulation/enabled"), true).toBool();

    AccountSession& session = m_accounts->session();
    connect(&session, &AccountSession::loggedIn, this, &MainWindow::onLoggedIn);
    connect(&session, &AccountSession::aboutToLogOut, this, [this]() {
        // The repository goes away with the user: store what runs first.
        if (m_runner->isActive()) m_runner->abort();
        m_runner->setRepository(nullptr);
        destroyPatientViews();
    });
    connect(&session, &AccountSession::loggedOut, this, &MainWindow::onLoggedOut);
    connect(&session, &AccountSession::locked, this, [this]() { m_pages->setCurrentWidget(m_lockedNotice); });
    connect(&session, &AccountSession::unlocked, this, [this]() { m_pages->setCurrentWidget(m_tabs); });
    connect(m_settings, &AppSettings::changed, this, &MainWindow::applySettings);
    connect(m_settings, &AppSettings::languageChanged, this, &MainWindow::switchLanguage);
    applySettings(m_settings->values());
    retranslate();
    onLoggedOut();
}

MainWindow::~MainWindow() {
    // The runner's recording and worker threads end before the repository goes.
    delete m_runner;
    m_runner = nullptr;
}

bool MainWindow::logInAtStart() { return m_accounts->logInAtStart(); }

void MainWindow::logInAs(const db::Actor& actor, const QString& displayName) {
    m_accounts->session().logIn(actor, displayName);
}

void MainWindow::buildPatientViews(db::Repository& repository) {
    destroyPatientViews();
    QLayout* layout = m_patientsTab->layout();
    layout->setContentsMargins(0, 0, 0, 0);
    m_patientViews = new QSplitter(Qt::Horizontal, m_patientsTab);
    m_patientViews->setObjectName(QStringLiteral("patientViews"));
    layout->addWidget(m_patientViews);
    m_browser = new PatientBrowser(repository, m_patientViews);
    m_patientList = new PatientListWidget(*m_browser, m_patientViews);
    m_patientViews->addWidget(m_patientList);
    auto* right = new QWidget(m_patientViews);
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    auto* record = new QTabWidget(right);
    record->setObjectName(QStringLiteral("patientRecordTabs"));
    m_editor = new PatientEditor(repository, &QDate::currentDate, m_patientViews);
    m_editorWidget = new PatientEditorWidget(*m_editor, record);
    m_history = new SessionHistoryWidget(repository, record);
    m_progressLogic = new HistoryLogic(repository, m_patientViews);
    m_progressView = new HistoryView(*m_progressLogic, record);
    m_progressView->setObjectName(QStringLiteral("progressView"));
    record->addTab(m_editorWidget, tr("Record"));
    record->addTab(m_history, tr("History"));
    record->addTab(m_progressView, tr("Progress"));
    connect(m_progressLogic, &HistoryLogic::sessionActivated, this, &MainWindow::openStoredSession);
    connect(m_progressLogic, &HistoryLogic::errorOccurred, this,
            [this](const QString& message) { statusBar()->showMessage(message, 10000); });
    rightLayout->addWidget(record, 1);
    m_startForPatient = new QPushButton(tr("Start a session for this patient"), right);
    m_startForPatient->setObjectName(QStringLiteral("startSessionForPatient"));
    m_startForPatient->setEnabled(false);
    rightLayout->addWidget(m_startForPatient, 0, Qt::AlignRight);
    m_patientViews->addWidget(right);
    m_patientViews->setStretchFactor(0, 2);
    m_patientViews->setStretchFactor(1, 3);

    const auto choose = [this](qint64 id) {
        if (id <= 0) return;
        if (!m_editor->load(id)) {
            statusBar()->showMessage(m_editor->loadError(), 10000);
            return;
        }
        const db::Patient p = m_editor->draft();
        const QString name = p.givenName + QLatin1Char(' ') + p.familyName;
        // Whatever is logged from now on (an exception's text, a path) never
        // shows who the patient is.
        addLogRedaction({p.recordNumber, p.familyName, p.givenName});
        m_history->setPatient(id, name);
        m_progressLogic->setPatient(id);
        m_progressLogic->reload();
        m_sessionPage->setPatient(id, name, p.upperArmLengthM.value_or(0.30), p.forearmLengthM.value_or(0.25),
                                  p.affectedSide);
        m_levelsPatient = m_editor->stored();
        applyCompensationLevels();
        m_startForPatient->setEnabled(true);
        updatePatientActions();
    };
    connect(m_patientList, &PatientListWidget::currentPatientChanged, this, choose);
    connect(m_patientList, &PatientListWidget::patientActivated, this, choose);
    connect(m_patientList, &PatientListWidget::newPatientRequested, this, [this]() {
        m_editor->newPatient();
        m_startForPatient->setEnabled(false);
        m_editorWidget->setFocus();
    });
    connect(m_editor, &PatientEditor::saved, this, [this, choose](qint64 id) {
        m_browser->refresh();
        choose(id);
    });
    connect(m_history, &SessionHistoryWidget::sessionActivated, this, &MainWindow::openStoredSession);
    connect(m_startForPatient, &QPushButton::clicked, this, [this]() { m_tabs->setCurrentWidget(m_sessionPage); });
    connect(m_runner, &SessionRunner::phaseChanged, m_history, [this](SessionPhase phase) {
        if (phase == SessionPhase::TrialSummary || phase == SessionPhase::Finished || phase == SessionPhase::Aborted) {
            m_history->refresh();
            if (m_progressLogic) m_progressLogic->reload();
        }
    });
    m_browser->refresh();
    applyCompensationLevels();  // the new editor's placeholders: the settings' levels
}

void MainWindow::destroyPatientViews() {
    delete m_patientViews;  // children: list, editor and history (each holds the repository)
    m_patientViews = nullptr;
    m_browser = nullptr;
    m_patientList = nullptr;
    m_editor = nullptr;
    m_editorWidget = nullptr;
    m_history = nullptr;
    m_startForPatient = nullptr;
    m_progressLogic = nullptr;
    m_progressView = nullptr;
    updatePatientActions();
}

void MainWindow::openStoredSession(qint64 sessionId) {
    db::Repository* repo = m_accounts->session().repository();
    if (repo == nullptr) return;
    try {
        SessionSummaryDialog dialog(*repo, sessionId, this, m_editor ? m_editor->patientId() : 0);
        dialog.exec();
    } catch (const std::exception& e) {
        statusBar()->showMessage(tr("Cannot open the session: %1").arg(QString::fromUtf8(e.what())), 10000);
    }
}

void MainWindow::updatePatientActions() {
    const bool patient = m_editor != nullptr && m_editor->patientId() > 0 && m_progressLogic != nullptr;
    for (QAction* a : {m_printReport, m_exportReportPdf, m_exportResearch})
        if (a) a->setEnabled(patient);
}

namespace {

ReportOptions reportOptions() {
    ReportOptions o;
    o.clinicName = QSettings().value(QStringLiteral("report/clinic_name")).toString();
    o.locale = QLocale();
    o.pageSize = reportPageSize(QSettings().value(QStringLiteral("report/page"), QStringLiteral("a4")).toString());
    return o;
}

}  // namespace

void MainWindow::writeProgressReport(const QString& pdfPath) {
    if (m_progressLogic == nullptr) throw std::runtime_error("no patient is open");
    const ReportRenderer report(m_progressLogic->data(), reportOptions());
    exportReportPdf(report, pdfPath);
}

void MainWindow::onLoggedIn() {
    AccountSession& session = m_accounts->session();
    m_runner->setRepository(session.repository());
    if (session.repository() != nullptr) buildPatientViews(*session.repository());
    m_tabs->setCurrentWidget(m_patientsTab);
    m_statusUser->setText(tr("Logged in: %1").arg(session.displayName()));
    m_pages->setCurrentWidget(m_tabs);
    if (m_demoWanted && m_live == nullptr && !m_runner->isActive()) m_player->start();
}

void MainWindow::onLoggedOut() {
    clearLogRedactions();
    m_levelsPatient = db::Patient{};  // no patient in focus: the settings' levels
    applyCompensationLevels();
    m_player->stop();
    m_statusUser->setText(tr("Nobody logged in"));
    m_pages->setCurrentWidget(m_lockedNotice);
}

void MainWindow::applySettings(const SettingsValues& values) {
    m_accounts->setIdleLockMinutes(values.idleLockMinutes);
    applyCompensationLevels();
    m_sound->setEnabled(values.soundEnabled);
    // The game for the patient: full screen on a second monitor when one is
    // attached (and the setting allows it), otherwise beside the 3D view.
    const bool wantWindow = values.gameScreen != QLatin1String(SettingsValues::kGameScreenWindow) &&
                            RouletteWindow::patientScreen(QGuiApplication::screens(),
                                                          QGuiApplication::primaryScreen()) != nullptr;
    if (wantWindow && !m_gameWindow) {
        m_gameWindow = new RouletteWindow(this);
        m_gameWindow->setWindowFlag(Qt::Window);
        m_gameWindow->view()->setGame(m_runner->game());
        m_gameWindow->present();
    } else if (!wantWindow && m_gameWindow) {
        delete m_gameWindow;
        m_gameWindow = nullptr;
    }
}

void MainWindow::applyCompensationLevels() {
    const SettingsValues& v = m_settings->values();
    const CompensationLevels global{v.cautionDisplacementM, v.alertDisplacementM, v.alertFractionOfMovement};
    if (m_editor != nullptr) m_editor->setWorkstationLevels(global);
    const EffectiveCompensationLevels e = effectiveCompensationLevels(m_levelsPatient, global);
    if (!e.conflict.isEmpty()) statusBar()->showMessage(e.conflict, 15000);
    m_compensationLevels = e.levels;
    try {
        m_monitor->setParams(monitorParams(e.levels, m_monitor->params()));
    } catch (const std::invalid_argument& ex) {
        qWarning("compensation levels: %s", ex.what());
    }
    m_banner->setLevels(e.levels.cautionM, e.levels.alertM);
    m_sessionPage->setCompensationLevels(e.levels.cautionM, e.levels.alertM, e.levels.alertFraction);
    m_plots->model().setDisplacementLevels(e.levels.cautionM, e.levels.alertM);
}

void MainWindow::openSettings() {
    SettingsDialog dialog(*m_settings, this);
    dialog.exec();
}

namespace {

/// One line per device for the status bar: what a therapist checks at a glance.
QString linkText(const devices::DeviceLinkSnapshot& link) {
    using S = devices::DeviceLinkSnapshot::Status;
    using D = devices::DeviceLinkSnapshot::Device;
    const QString name = link.device == D::UpperArm ? MainWindow::tr("Upper arm")
                         : link.device == D::Shoulder ? MainWindow::tr("Shoulder")
                                                      : MainWindow::tr("Robot");
    QString status;
    switch (link.status) {
        case S::Connecting: status = MainWindow::tr("connecting…"); break;
        case S::Streaming: status = MainWindow::tr("streaming"); break;
        case S::Reconnecting: status = MainWindow::tr("reconnecting…"); break;
        case S::Failed: status = MainWindow::tr("failed: %1").arg(link.lastError); break;
        case S::Stopped: status = MainWindow::tr("stopped"); break;
    }
    QString text = QStringLiteral("%1: %2").arg(name, status);
    const QLocale locale;
    if (link.batteryMilliVolt > 0.0) {
        text += QStringLiteral(" · ") + MainWindow::tr("battery %1 V").arg(locale.toString(link.batteryMilliVolt / 1000.0, 'f', 2));
    }
    if (link.status == S::Streaming || link.status == S::Reconnecting) {
        text += QStringLiteral(" · ") + MainWindow::tr("loss %1 %").arg(locale.toString(link.packetLossPercent, 'f', 1));
        if (link.lastSampleAgeS >= 0.0) {
            text += QStringLiteral(" · ") + MainWindow::tr("last sample %1 s ago").arg(locale.toString(link.lastSampleAgeS, 'f', 1));
        }
    }
    return text;
}

}  // namespace

void MainWindow::startLiveSession(const DeviceSetup& setup) {
    m_demoWanted = false;
    m_player->stop();
    delete m_live;
    m_live = new DeviceSessionPlayer(setup, this);
    connect(m_live, &DeviceSessionPlayer::frameReady, this, &MainWindow::showFrame);
    connect(m_live, &DeviceSessionPlayer::frameReady, m_plots, &LivePlotsPanel::addFrame);
    connect(m_live, &DeviceSessionPlayer::statusChanged, this, [this](const QString& text) {
        if (m_live->framesEmitted() == 0) m_statusLive->setText(text);
    });
    connect(m_live, &DeviceSessionPlayer::problem, this, [this](const QString& message) {
        qWarning("live session: %s", qPrintable(message));
        statusBar()->showMessage(message, 10000);
    });
    // Link quality per device, from the device thread's queued snapshots.
    if (m_statusLinks == nullptr) {
        m_statusLinks = new QLabel(this);
        m_statusLinks->setObjectName(QStringLiteral("statusLinks"));
        statusBar()->addPermanentWidget(m_statusLinks);
    }
    connect(m_live, &DeviceSessionPlayer::linkSnapshot, this, [this](const devices::LiveSessionSnapshot& snapshot) {
        QStringList lines;
        bool trouble = false;
        for (const devices::DeviceLinkSnapshot& link : snapshot.links) {
            lines << linkText(link);
            trouble = trouble || link.status == devices::DeviceLinkSnapshot::Status::Reconnecting ||
                      link.status == devices::DeviceLinkSnapshot::Status::Failed;
        }
        m_statusLinks->setText(lines.join(QStringLiteral("  |  ")));
        m_statusLinks->setStyleSheet(trouble ? QStringLiteral("color: #b00020; font-weight: bold;") : QString());
    });
    m_live->start();
}

void MainWindow::showFrame(const ArmFrame& frame) {
    const QString source = m_runner->isActive() ? tr("Session")
                                                : (m_live ? tr("Live session") : tr("Simulated patient"));
    if (!frame.valid) {
        m_statusLive->setText(tr("%1: a sensor is missing").arg(source));
        return;
    }
    const CompensationLevels& levels = m_compensationLevels;
    const bool alert = frame.shoulderDisplacementM > levels.alertM;
    // Whole degrees in the user's locale; a value that rounds to zero shows
    // as 0, not "-0".
    const QLocale locale;
    const auto deg = [&](int i) {
        return locale.toString(static_cast<int>(std::lround(frame.qRad[i] * 180.0 / M_PI)));
    };
    m_statusLive->setText(tr("%8 · abduction %1° · flexion %2° · rotation %3° · elbow %4° · "
                             "pronation %5° · shoulder moved %6 cm%7")
                              .arg(deg(0), deg(1), deg(2), deg(3), deg(4))
                              .arg(locale.toString(frame.shoulderDisplacementM * 100.0, 'f', 1))
                              .arg(alert ? tr(" — trunk compensation!") : QString())
                              .arg(source));
    m_view3d->showFrame(frame);
    // The live session and the demo have no compensation monitor of their
    // own: colour the arm from the displacement directly.
    if (!m_runner->isActive()) {
        m_view3d->setCompensationLevel(alert ? ArmScene::Compensation::Alert
                                             : (frame.shoulderDisplacementM > levels.cautionM
                                                    ? ArmScene::Compensation::Caution
                                                    : ArmScene::Compensation::None));
    }
}

void MainWindow::createActions() {
    // Every menu title and action text is set again on a language change
    // (retranslate()); each entry keeps its English source.
    const auto remember = [this](QObject* o, const char* source) { m_translatable.push_back({o, source}); };
    QMenu* file = menuBar()->addMenu(tr("&File"));
    remember(file, QT_TR_NOOP("&File"));
    file->addAction(m_accounts->lockAction());
    file->addAction(m_accounts->logOutAction());
    file->addSeparator();
    QAction* settings = file->addAction(tr("&Settings…"), this, &MainWindow::openSettings);
    remember(settings, QT_TR_NOOP("&Settings…"));
    settings->setObjectName(QStringLiteral("actionSettings"));
    settings->setShortcut(QKeySequence::Preferences);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    remember(quit, QT_TR_NOOP("&Quit"));
    quit->setShortcut(QKeySequence::Quit);
    quit->setObjectName(QStringLiteral("actionQuit"));

    QMenu* patient = menuBar()->addMenu(tr("Pa&tient"));
    remember(patient, QT_TR_NOOP("Pa&tient"));
    patient->setObjectName(QStringLiteral("menuPatient"));
    m_printReport = patient->addAction(tr("&Print Progress Report…"), this, [this]() {
        if (m_progressLogic == nullptr) return;
        const ReportRenderer report(m_progressLogic->data(), reportOptions());
        previewReport(report, this);
    });
    remember(m_printReport, QT_TR_NOOP("&Print Progress Report…"));
    m_printReport->setObjectName(QStringLiteral("actionPrintReport"));
    m_printReport->setShortcut(QKeySequence::Print);
    m_exportReportPdf = patient->addAction(tr("Export Progress Report as P&DF…"), this, [this]() {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export the progress report"),
                                                          QDir::home().filePath(tr("progress-report.pdf")),
                                                          tr("PDF documents (*.pdf)"));
        if (path.isEmpty()) return;
        try {
            writeProgressReport(path);
            statusBar()->showMessage(tr("Progress report written to %1").arg(QDir::toNativeSeparators(path)), 10000);
        } catch (const std::exception& e) {
            QMessageBox::warning(this, tr("Export the progress report"), QString::fromUtf8(e.what()));
        }
    });
    remember(m_exportReportPdf, QT_TR_NOOP("Export Progress Report as P&DF…"));
    m_exportReportPdf->setObjectName(QStringLiteral("actionExportReportPdf"));
    m_exportResearch = patient->addAction(tr("Export &Research Data…"), this, [this]() {
        db::Repository* repo = m_accounts->session().repository();
        if (repo == nullptr || m_editor == nullptr || m_editor->patientId() <= 0) return;
        ExportDialog::forPatient(*repo, m_editor->patientId(), this)->open();
    });
    remember(m_exportResearch, QT_TR_NOOP("Export &Research Data…"));
    m_exportResearch->setObjectName(QStringLiteral("actionExportResearch"));
    updatePatientActions();

    QMenu* session = menuBar()->addMenu(tr("&Session"));
    remember(session, QT_TR_NOOP("&Session"));
    session->setObjectName(QStringLiteral("menuSession"));
    session->addAction(m_sessionPage->startTrialAction());
    session->addAction(m_sessionPage->pauseAction());
    session->addAction(m_sessionPage->nextTrialAction());
    session->addAction(m_sessionPage->endSessionAction());
    session->addSeparator();
    session->addAction(m_sessionPage->abortAction());

    QMenu* view = menuBar()->addMenu(tr("&View"));
    remember(view, QT_TR_NOOP("&View"));
    QAction* reset = view->addAction(tr("&Reset 3D View"), m_view3d, &View3DPanel::resetCamera);
    remember(reset, QT_TR_NOOP("&Reset 3D View"));
    reset->setShortcut(QKeySequence(Qt::Key_Home));
    reset->setObjectName(QStringLiteral("actionResetView"));
    reset->setEnabled(m_view3d->hasLiveView());
    view->addActions(m_view3d->cameraActions());
    view->addSeparator();
    QAction* fullScreen = view->addAction(tr("&Full Screen"));
    remember(fullScreen, QT_TR_NOOP("&Full Screen"));
    fullScreen->setShortcut(QKeySequence::FullScreen);
    fullScreen->setCheckable(true);
    connect(fullScreen, &QAction::toggled, this, [this](bool on) { on ? showFullScreen() : showNormal(); });

    QMenu* admin = menuBar()->addMenu(tr("&Administration"));
    remember(admin, QT_TR_NOOP("&Administration"));
    admin->addAction(m_accounts->manageUsersAction());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    remember(help, QT_TR_NOOP("&Help"));
    QAction* about = help->addAction(tr("&About ArmRehab"), this, &MainWindow::showAbout);
    remember(about, QT_TR_NOOP("&About ArmRehab"));
    about->setObjectName(QStringLiteral("actionAbout"));
    remember(help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt), QT_TR_NOOP("About &Qt"));
}

void MainWindow::restoreWindowState() {
    const QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("mainWindow/geometry")).toByteArray())) {
        resize(1280, 800);
    }
    restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (m_runner->isActive()) m_runner->abort();  // what was recorded stays; the trial is marked aborted
    QSettings settings;
    settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), saveState());
    event->accept();
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        // After every widget has had its own LanguageChange.
        QMetaObject::invokeMethod(this, &MainWindow::rebuildPatientViewsForLanguage, Qt::QueuedConnection);
    }
    QMainWindow::changeEvent(event);
}

void MainWindow::switchLanguage(const QString& languageCode) {
    // Replace, not add: the previous language's translators go first.
    for (QTranslator* old : qApp->findChildren<QTranslator*>(Qt::FindDirectChildrenOnly)) {
        QCoreApplication::removeTranslator(old);
        delete old;
    }
    QLocale::setDefault(languageCode == QLatin1String("es") ? QLocale(QLocale::Spanish, QLocale::Spain)
                                                            : QLocale(QLocale::English, QLocale::UnitedStates));
    // removeTranslator (from Spanish) and installTranslator (to Spanish) each
    // send every widget a LanguageChange.
    installTranslations(*qApp, languageCode);
}

void MainWindow::rebuildPatientViewsForLanguage() {
    // The patient widgets set their texts once: rebuild them, on the same
    // patient. Unsaved edits are never thrown away for a language: the views
    // then change language at the next log-in.
    db::Repository* repo = m_accounts->session().repository();
    if (repo == nullptr || m_patientViews == nullptr || (m_editor != nullptr && m_editor->isModified())) return;
    const qint64 patient = m_editor != nullptr ? m_editor->patientId() : 0;
    const bool patientsShown = m_tabs->currentWidget() == m_patientsTab;
    buildPatientViews(*repo);
    if (patient > 0 && m_editor->load(patient)) {
        const db::Patient p = m_editor->draft();
        m_history->setPatient(patient, p.givenName + QLatin1Char(' ') + p.familyName);
        m_startForPatient->setEnabled(true);
    }
    if (patientsShown) m_tabs->setCurrentWidget(m_patientsTab);
}

void MainWindow::retranslate() {
    setWindowTitle(tr("ArmRehab"));
    for (const auto& [object, source] : m_translatable) {
        if (auto* menu = qobject_cast<QMenu*>(object)) menu->setTitle(tr(source));
        else if (auto* action = qobject_cast<QAction*>(object)) action->setText(tr(source));
    }
    const AccountSession& session = m_accounts->session();
    m_statusUser->setText(session.isLoggedIn() ? tr("Logged in: %1").arg(session.displayName())
                                               : tr("Nobody logged in"));
    m_lockedNotice->setText(tr("ArmRehab is locked.\nLog in to see patients and run sessions."));
    m_tabs->setTabText(m_tabs->indexOf(m_patientsTab), tr("&Patients"));
    m_tabs->setTabText(m_tabs->indexOf(m_sessionPage), tr("&Session"));
    m_statusDatabase->setText(tr("Database: %1").arg(m_database.location()));
    // The 3D view's state in a tooltip (a temporary status message would hide
    // the live readout), in the language of now (#10).
    m_statusDatabase->setToolTip(m_view3d->hasLiveView()
                                     ? tr("3D view: OpenGL %1.%2 (%3)")
                                           .arg(openGlSupport().majorVersion)
                                           .arg(openGlSupport().minorVersion)
                                           .arg(openGlSupport().renderer)
                                     : tr("3D view unavailable: %1").arg(openGlSupport().reason()));
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About ArmRehab"),
                       tr("<h3>ArmRehab %1</h3>"
                          "<p>Robot-aided upper-limb rehabilitation with live reconstruction of the "
                          "arm from the robot's handle and two wearable sensors.</p>"
                          "<p>Database: %2</p>")
                           .arg(QString::fromLatin1(core::versionString()), m_database.location()));
}

}  // namespace armrehab::ui
