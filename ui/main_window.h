// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The therapist's workstation. Until someone logs in (or while the screen is
// locked) it shows no patient data, only the log-in. After log-in: the
// patient list on the left; tabs for the patient's record and history and for
// the session (setup, calibration, trials with the live 3D arm, the game and
// the plots, the end-of-trial summary); compensation alerts over everything;
// link quality and the database in the status bar.
//
// Features live in ui/<feature>/ (a logic object and the widgets that show
// it); this window only puts them together and routes signals.

#include "ui/alerts/compensation_levels.h"

#include "db/audit.h"

#include <QMainWindow>

#include <memory>
#include <utility>
#include <vector>

class QLabel;
class QPushButton;
class QSplitter;
class QStackedWidget;
class QTabWidget;

namespace armrehab::db {
class Database;
class Repository;
}

namespace armrehab::ui {

class View3DPanel;
class SimulatedPatientPlayer;
class DeviceSessionPlayer;
class AccountsController;
class AppSettings;
class SessionRunner;
class SessionPage;
class LivePlotsPanel;
class CompensationMonitor;
class CompensationBanner;
class CompensationMapWidget;
class AlertSound;
class RouletteWidget;
class RouletteWindow;
class PatientBrowser;
class PatientListWidget;
class PatientEditor;
class PatientEditorWidget;
class SessionHistoryWidget;
class HistoryLogic;
class HistoryView;
struct ArmFrame;
struct DeviceSetup;
struct SettingsValues;

class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    /// `database` must outlive the window. `settings` (taken over) null: the
    /// application's QSettings.
    explicit MainWindow(db::Database& database, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Shows the first-run or log-in dialog (modal). @return false when the
    /// user cancelled (the application then quits).
    bool logInAtStart();
    /// Logs `actor` in without a dialog (automation and tests that already
    /// authenticated through the UserStore).
    void logInAs(const db::Actor& actor, const QString& displayName);

    View3DPanel* view3d() const { return m_view3d; }
    /// The virtual patient shown while no session runs.
    SimulatedPatientPlayer* simulatedPatient() const { return m_player; }
    AccountsController* accounts() const { return m_accounts.get(); }
    AppSettings* settings() const { return m_settings; }
    SessionRunner* sessionRunner() const { return m_runner; }
    SessionPage* sessionPage() const { return m_sessionPage; }
    LivePlotsPanel* livePlots() const { return m_plots; }
    CompensationMonitor* compensationMonitor() const { return m_monitor; }
    CompensationBanner* compensationBanner() const { return m_banner; }
    RouletteWidget* gameView() const { return m_game; }
    QTabWidget* workspace() const { return m_tabs; }
    QWidget* patientsTab() const { return m_patientsTab; }
    PatientListWidget* patientList() const { return m_patientList; }
    PatientEditor* patientEditor() const { return m_editor; }
    PatientEditorWidget* patientEditorWidget() const { return m_editorWidget; }
    SessionHistoryWidget* sessionHistory() const { return m_history; }
    /// The patient's progress (ROM over sessions, FMA) on the patient page.
    HistoryLogic* progressLogic() const { return m_progressLogic; }
    HistoryView* progressView() const { return m_progressView; }
    /// The patient menu's report and export actions (enabled with a patient).
    QAction* printReportAction() const { return m_printReport; }
    QAction* exportReportPdfAction() const { return m_exportReportPdf; }
    QAction* exportResearchAction() const { return m_exportResearch; }
    /// Writes the current patient's progress report as PDF (the action's work
    /// without the file dialog). @throws std::runtime_error naming the file.
    void writeProgressReport(const QString& pdfPath);

    /// Replaces the virtual patient with a live session on real devices (or
    /// their emulators), recorded as it runs. Problems are shown in the status
    /// bar and logged; the window keeps working without the devices.
    void startLiveSession(const DeviceSetup& setup);
    /// The live session, when one was started.
    DeviceSessionPlayer* liveSession() const { return m_live; }

protected:
    void closeEvent(QCloseEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    void createActions();
    void restoreWindowState();
    void showAbout();
    void showFrame(const ArmFrame& frame);
    void onLoggedIn();
    void onLoggedOut();
    void buildPatientViews(db::Repository& repository);
    void destroyPatientViews();
    void applySettings(const SettingsValues& values);
    /// The patient in focus's levels where set, the settings' otherwise, to
    /// the monitor, banner, plots and the next session.
    void applyCompensationLevels();
    void openSettings();
    void retranslate();
    /// Installs `languageCode`'s translations now (the settings' language):
    /// every widget gets a LanguageChange; the patient views are rebuilt.
    void switchLanguage(const QString& languageCode);
    void rebuildPatientViewsForLanguage();
    void updatePatientActions();
    void openStoredSession(qint64 sessionId);

    db::Database& m_database;
    std::unique_ptr<AccountsController> m_accounts;
    AppSettings* m_settings = nullptr;
    QStackedWidget* m_pages = nullptr;  // locked | workspace
    QLabel* m_lockedNotice = nullptr;
    QTabWidget* m_tabs = nullptr;
    QWidget* m_patientsTab = nullptr;
    QSplitter* m_patientViews = nullptr;  ///< rebuilt for each logged-in user
    PatientBrowser* m_browser = nullptr;
    PatientListWidget* m_patientList = nullptr;
    PatientEditor* m_editor = nullptr;
    PatientEditorWidget* m_editorWidget = nullptr;
    SessionHistoryWidget* m_history = nullptr;
    QPushButton* m_startForPatient = nullptr;
    HistoryLogic* m_progressLogic = nullptr;
    HistoryView* m_progressView = nullptr;
    QAction* m_printReport = nullptr;
    QAction* m_exportReportPdf = nullptr;
    QAction* m_exportResearch = nullptr;
    View3DPanel* m_view3d = nullptr;
    LivePlotsPanel* m_plots = nullptr;
    CompensationMonitor* m_monitor = nullptr;
    CompensationBanner* m_banner = nullptr;
    CompensationMapWidget* m_map = nullptr;
    AlertSound* m_sound = nullptr;
    RouletteWidget* m_game = nullptr;
    RouletteWindow* m_gameWindow = nullptr;  ///< the game on the patient's screen, when there is one
    SessionRunner* m_runner = nullptr;
    SessionPage* m_sessionPage = nullptr;
    QLabel* m_statusDatabase = nullptr;
    QLabel* m_statusUser = nullptr;
    QLabel* m_statusLive = nullptr;
    QLabel* m_statusLinks = nullptr;  ///< link quality of a live session's devices
    SimulatedPatientPlayer* m_player = nullptr;
    DeviceSessionPlayer* m_live = nullptr;  // set: frames come from real devices
    bool m_demoWanted = true;
    db::Patient m_levelsPatient;             ///< the patient in focus, as stored (their levels)
    CompensationLevels m_compensationLevels;  ///< what applies now
    std::vector<std::pair<QObject*, const char*>> m_translatable;  ///< menus and actions, English source
};

}  // namespace armrehab::ui
