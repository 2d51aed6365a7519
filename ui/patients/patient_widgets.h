// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The patients feature's widgets; each only shows its logic.
//  * PatientListWidget: search (Ctrl+F), affected-side and active filters
//    (active patients by default), sortable table, New patient (Ctrl+N),
//    Deactivate / Reactivate the current patient; "Create the first patient"
//    on an empty database.
//  * PatientEditorWidget: the record editor with the message next to each
//    field, Save (Ctrl+S) disabled while invalid, Undo (Ctrl+Z) / Redo
//    (Ctrl+Shift+Z, Ctrl+Y) of field edits.
//  * SessionHistoryWidget: one patient's sessions; Enter or double-click emits
//    sessionActivated(sessionId) (the window opens the summary).

#include "ui/patients/patient_browser.h"
#include "ui/patients/patient_editor.h"

#include "db/models.h"

#include <QWidget>

#include <map>

class QAction;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QScrollArea;
class QStackedWidget;
class QTableView;

namespace armrehab::ui {

class PatientListWidget : public QWidget {
    Q_OBJECT
public:
    explicit PatientListWidget(PatientBrowser& browser, QWidget* parent = nullptr);

    QLineEdit* searchField() const { return m_search; }
    QComboBox* sideFilter() const { return m_side; }
    /// Active / inactive / all patients (data: int of ActiveFilter).
    QComboBox* activeFilter() const { return m_active; }
    /// Deactivates the current patient, or reactivates an inactive one
    /// (its text says which).
    QAction* toggleActiveAction() const { return m_toggleActive; }
    /// The last deactivation/reactivation message ("… deactivated").
    QLabel* noticeLabel() const { return m_notice; }
    QTableView* table() const { return m_table; }
    QAction* newPatientAction() const { return m_newPatient; }
    QAction* findAction() const { return m_find; }
    /// The empty-database page is shown (instead of the table).
    bool showsEmptyState() const;
    QPushButton* createFirstButton() const { return m_createFirst; }
    QLabel* countLabel() const { return m_count; }
    /// The patient of the current row, or 0.
    qint64 currentPatientId() const;

signals:
    void patientActivated(qint64 patientId);
    void currentPatientChanged(qint64 patientId);
    void newPatientRequested();

private:
    void updateState();
    void updateToggleAction();
    void toggleActive();

    PatientBrowser& m_browser;
    QLineEdit* m_search = nullptr;
    QComboBox* m_side = nullptr;
    QComboBox* m_active = nullptr;
    QAction* m_toggleActive = nullptr;
    QLabel* m_notice = nullptr;
    QTableView* m_table = nullptr;
    QStackedWidget* m_pages = nullptr;
    QPushButton* m_createFirst = nullptr;
    QLabel* m_count = nullptr;
    QLabel* m_noMatch = nullptr;
    QAction* m_newPatient = nullptr;
    QAction* m_find = nullptr;
};

class PatientEditorWidget : public QWidget {
    Q_OBJECT
public:
    explicit PatientEditorWidget(PatientEditor& editor, QWidget* parent = nullptr);

    QWidget* fieldWidget(PatientEditor::Field field) const;
    QLabel* messageLabel(PatientEditor::Field field) const;
    QPushButton* saveButton() const { return m_save; }
    QAction* saveAction() const { return m_saveAction; }
    QAction* undoAction() const { return m_undoAction; }
    QAction* redoAction() const { return m_redoAction; }
    QLabel* statusLabel() const { return m_status; }
    /// "Sessions of this patient use: caution … (this patient / workstation) …".
    QLabel* levelsSummary() const { return m_levelsSummary; }
    /// The fields' scroll area (title, status and buttons are outside it).
    QScrollArea* fieldsScrollArea() const { return m_scroll; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void showValue(PatientEditor::Field field, const QVariant& value);
    void updateState();
    void updateLevels();
    void addChoice(QComboBox* combo, const QStringList& codes);

    PatientEditor& m_editor;
    std::map<PatientEditor::Field, QWidget*> m_fields;
    std::map<PatientEditor::Field, QLabel*> m_messages;
    QPushButton* m_save = nullptr;
    QAction* m_saveAction = nullptr;
    QAction* m_undoAction = nullptr;
    QAction* m_redoAction = nullptr;
    QLabel* m_status = nullptr;
    QLabel* m_title = nullptr;
    QLabel* m_levelsHeading = nullptr;
    QLabel* m_levelsSummary = nullptr;
    QScrollArea* m_scroll = nullptr;
    bool m_updating = false;
};

class SessionHistoryWidget : public QWidget {
    Q_OBJECT
public:
    explicit SessionHistoryWidget(db::Repository& repository, QWidget* parent = nullptr);

    /// Shows the sessions of `patientId` (0 = none); `patientName` for the title.
    void setPatient(qint64 patientId, const QString& patientName = {});
    void refresh();
    db::SessionHistoryModel* model() const { return m_model; }
    QTableView* table() const { return m_table; }
    QPushButton* openButton() const { return m_open; }
    bool showsEmptyState() const;

signals:
    void sessionActivated(qint64 sessionId);

private:
    void updateState();
    void activateCurrent();

    db::SessionHistoryModel* m_model = nullptr;
    QTableView* m_table = nullptr;
    QLabel* m_title = nullptr;
    QLabel* m_empty = nullptr;
    QPushButton* m_open = nullptr;
};

}  // namespace armrehab::ui
