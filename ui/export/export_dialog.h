// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The research-export dialog: format, destination, pseudonymisation and (for
// a patient) the period; it only shows ExportDialogLogic. Opened from a
// session's summary and from the patient page:
//
//     auto* d = ExportDialog::forPatient(repo, patientId, this);
//     d->open();            // deletes itself when closed
#include "ui/export/export_dialog_logic.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDateEdit;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace armrehab::ui {

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    /// Each factory creates the dialog with Qt::WA_DeleteOnClose.
    static ExportDialog* forFolder(const QString& sessionDir, QWidget* parent = nullptr);
    static ExportDialog* forStoredSession(db::Repository& repo, qint64 patientId, qint64 sessionId,
                                          QWidget* parent = nullptr);
    static ExportDialog* forPatient(db::Repository& repo, qint64 patientId, QWidget* parent = nullptr);

    /// Takes ownership of `logic`.
    ExportDialog(ExportDialogLogic* logic, QWidget* parent = nullptr);

    ExportDialogLogic& logic() { return *m_logic; }
    /// The folder the suggested destinations are in (default: the user's documents).
    void setBaseFolder(const QString& dir);
    /// The last run's message ("Exported N files …" or the error), for tests.
    QString statusText() const;
    /// Starts the export (the Export button); returns whether it succeeded.
    bool exportNow();

signals:
    void exported(const armrehab::ui::ExportResult& result);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void refresh();
    void browse();

    ExportDialogLogic* m_logic;
    QString m_baseFolder;
    bool m_destinationEdited = false;
    QLabel* m_subject = nullptr;
    QLabel* m_formatLabel = nullptr;
    QComboBox* m_format = nullptr;
    QLabel* m_description = nullptr;
    QLabel* m_destinationLabel = nullptr;
    QLineEdit* m_destination = nullptr;
    QPushButton* m_browse = nullptr;
    QCheckBox* m_pseudonymise = nullptr;
    QLabel* m_pseudonymLabel = nullptr;
    QLineEdit* m_pseudonym = nullptr;
    QCheckBox* m_fromOn = nullptr;
    QDateEdit* m_from = nullptr;
    QCheckBox* m_toOn = nullptr;
    QDateEdit* m_to = nullptr;
    QLabel* m_status = nullptr;
    QDialogButtonBox* m_buttons = nullptr;
    QPushButton* m_export = nullptr;
    QString m_lastValidation;
};

}  // namespace armrehab::ui
