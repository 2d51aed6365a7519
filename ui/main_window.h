// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The therapist's main window: patients on the left, the live 3D arm in the
// centre, session status at the bottom.

#include <QMainWindow>

class QLabel;

namespace armrehab::db {
class Database;
}

namespace armrehab::ui {

class View3DPanel;
class SimulatedPatientPlayer;
class DeviceSessionPlayer;
struct ArmFrame;
struct DeviceSetup;

class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    /// `database` must outlive the window.
    explicit MainWindow(db::Database& database, QWidget* parent = nullptr);
    ~MainWindow() override;

    View3DPanel* view3d() const { return m_view3d; }
    /// The virtual patient shown while no sensors are paired.
    SimulatedPatientPlayer* simulatedPatient() const { return m_player; }

    /// Replaces the virtual patient with a live session on real devices (or
    /// their emulators), recorded as it runs. Problems are shown in the status
    /// bar and logged; the window keeps working without the devices.
    void startLiveSession(const DeviceSetup& setup);
    /// The live session, when one was started.
    DeviceSessionPlayer* liveSession() const { return m_live; }

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createActions();
    void restoreWindowState();
    void showAbout();
    void showFrame(const ArmFrame& frame);

    db::Database& m_database;
    View3DPanel* m_view3d = nullptr;
    QLabel* m_statusDatabase = nullptr;
    QLabel* m_statusLive = nullptr;
    SimulatedPatientPlayer* m_player = nullptr;
    DeviceSessionPlayer* m_live = nullptr;  // set: frames come from real devices
};

}  // namespace armrehab::ui
