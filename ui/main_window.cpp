// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/main_window.h"

#include "core/version.h"
#include "db/database.h"
#include "ui/live/device_session_player.h"
#include "ui/live/simulated_patient_player.h"
#include "ui/view3d/arm_scene.h"
#include "ui/view3d/gl_support.h"
#include "ui/view3d/vtk_view_widget.h"
#include "ui/view3d/view3d_panel.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QIcon>
#include <QKeySequence>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

#include <cmath>

namespace armrehab::ui {

MainWindow::MainWindow(db::Database& database, QWidget* parent)
    : QMainWindow(parent), m_database(database) {
    setObjectName(QStringLiteral("mainWindow"));
    setWindowTitle(tr("ArmRehab"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/armrehab.svg")));

    m_view3d = new View3DPanel(this);
    setCentralWidget(m_view3d);

    auto* patientsDock = new QDockWidget(tr("Patients"), this);
    patientsDock->setObjectName(QStringLiteral("patientsDock"));
    auto* patients = new QListWidget(patientsDock);
    patients->setObjectName(QStringLiteral("patientList"));
    patients->setAccessibleName(tr("Patient list"));
    patientsDock->setWidget(patients);
    addDockWidget(Qt::LeftDockWidgetArea, patientsDock);

    createActions();

    m_statusDatabase = new QLabel(this);
    m_statusDatabase->setObjectName(QStringLiteral("statusDatabase"));
    m_statusDatabase->setText(tr("Database: %1").arg(m_database.location()));
    statusBar()->addPermanentWidget(m_statusDatabase);
    // The 3D view's state in a tooltip: a temporary status message would hide
    // the live readout.
    m_statusDatabase->setToolTip(m_view3d->hasLiveView()
                                     ? tr("3D view: OpenGL %1.%2 (%3)")
                                           .arg(openGlSupport().majorVersion)
                                           .arg(openGlSupport().minorVersion)
                                           .arg(openGlSupport().renderer)
                                     : tr("3D view unavailable: %1").arg(openGlSupport().reason));
    restoreWindowState();

    // No sensors can be paired yet: show the virtual patient, so that the whole
    // chain (simulated devices → online reconstruction → 3D view) is visible.
    m_statusLive = new QLabel(this);
    m_statusLive->setObjectName(QStringLiteral("statusLive"));
    statusBar()->addWidget(m_statusLive, 1);
    m_player = new SimulatedPatientPlayer(this);
    connect(m_player, &SimulatedPatientPlayer::frameReady, this, &MainWindow::showFrame);
    connect(m_player, &SimulatedPatientPlayer::statusChanged, m_statusLive, &QLabel::setText);
    if (QSettings().value(QStringLiteral("simulation/enabled"), true).toBool()) m_player->start();
}

void MainWindow::startLiveSession(const DeviceSetup& setup) {
    m_player->stop();
    delete m_live;
    m_live = new DeviceSessionPlayer(setup, this);
    connect(m_live, &DeviceSessionPlayer::frameReady, this, &MainWindow::showFrame);
    connect(m_live, &DeviceSessionPlayer::statusChanged, this, [this](const QString& text) {
        if (m_live->framesEmitted() == 0) m_statusLive->setText(text);
    });
    connect(m_live, &DeviceSessionPlayer::problem, this, [this](const QString& message) {
        qWarning("live session: %s", qPrintable(message));
        statusBar()->showMessage(message, 10000);
    });
    m_live->start();
}

void MainWindow::showFrame(const ArmFrame& frame) {
    if (!frame.valid) {
        m_statusLive->setText(m_live ? tr("Live session: a sensor is missing") : tr("Simulated patient: a sensor is missing"));
        return;
    }
    constexpr double kAlertM = 0.10;  // Passon et al. 2020 (docs/cli.md)
    const bool alert = frame.shoulderDisplacementM > kAlertM;
    const auto deg = [&](int i) { return QString::number(frame.qRad[i] * 180.0 / M_PI, 'f', 0); };
    m_statusLive->setText(tr("%8 · abduction %1° · flexion %2° · rotation %3° · elbow %4° · "
                             "pronation %5° · shoulder moved %6 cm%7")
                              .arg(deg(0), deg(1), deg(2), deg(3), deg(4))
                              .arg(frame.shoulderDisplacementM * 100.0, 0, 'f', 1)
                              .arg(alert ? tr(" — trunk compensation!") : QString())
                              .arg(m_live ? tr("Live session") : tr("Simulated patient")));
    if (ArmScene* scene = m_view3d->scene()) {
        scene->setArmPoints(frame.shoulder_r, frame.elbow_r, frame.wrist_r);
        scene->setCompensationAlert(alert);
        m_view3d->view()->renderNow();
    }
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    quit->setObjectName(QStringLiteral("actionQuit"));

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* reset = view->addAction(tr("&Reset 3D View"), m_view3d, &View3DPanel::resetCamera);
    reset->setShortcut(QKeySequence(Qt::Key_Home));
    reset->setObjectName(QStringLiteral("actionResetView"));
    reset->setEnabled(m_view3d->hasLiveView());
    QAction* fullScreen = view->addAction(tr("&Full Screen"));
    fullScreen->setShortcut(QKeySequence::FullScreen);
    fullScreen->setCheckable(true);
    connect(fullScreen, &QAction::toggled, this,
            [this](bool on) { on ? showFullScreen() : showNormal(); });

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* about = help->addAction(tr("&About ArmRehab"), this, &MainWindow::showAbout);
    about->setObjectName(QStringLiteral("actionAbout"));
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::restoreWindowState() {
    const QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("mainWindow/geometry")).toByteArray())) {
        resize(1280, 800);
    }
    restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    QSettings settings;
    settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), saveState());
    event->accept();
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
