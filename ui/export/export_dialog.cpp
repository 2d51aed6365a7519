// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/export/export_dialog.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressDialog>
#include <QPushButton>
#include <QStandardPaths>
#include <QVBoxLayout>

namespace armrehab::ui {

ExportDialog* ExportDialog::forFolder(const QString& sessionDir, QWidget* parent) {
    auto* d = new ExportDialog(ExportDialogLogic::forFolder(sessionDir), parent);
    d->setAttribute(Qt::WA_DeleteOnClose);
    return d;
}

ExportDialog* ExportDialog::forStoredSession(db::Repository& repo, qint64 patientId, qint64 sessionId,
                                             QWidget* parent) {
    auto* d = new ExportDialog(ExportDialogLogic::forStoredSession(repo, patientId, sessionId), parent);
    d->setAttribute(Qt::WA_DeleteOnClose);
    return d;
}

ExportDialog* ExportDialog::forPatient(db::Repository& repo, qint64 patientId, QWidget* parent) {
    auto* d = new ExportDialog(ExportDialogLogic::forPatient(repo, patientId), parent);
    d->setAttribute(Qt::WA_DeleteOnClose);
    return d;
}

ExportDialog::ExportDialog(ExportDialogLogic* logic, QWidget* parent) : QDialog(parent), m_logic(logic) {
    m_logic->setParent(this);
    m_baseFolder = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    if (m_baseFolder.isEmpty()) m_baseFolder = QDir::homePath();

    auto* layout = new QVBoxLayout(this);
    m_subject = new QLabel(this);
    m_subject->setWordWrap(true);
    QFont bold = m_subject->font();
    bold.setBold(true);
    m_subject->setFont(bold);
    layout->addWidget(m_subject);

    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::ExpandingFieldsGrow);
    m_format = new QComboBox(this);
    for (ExportFormat f : allExportFormats()) m_format->addItem(QString(), static_cast<int>(f));
    m_formatLabel = new QLabel(this);
    m_formatLabel->setBuddy(m_format);
    form->addRow(m_formatLabel, m_format);
    m_description = new QLabel(this);
    m_description->setWordWrap(true);
    m_description->setMinimumHeight(m_description->fontMetrics().lineSpacing() * 2);
    form->addRow(QString(), m_description);

    auto* dest = new QHBoxLayout;
    m_destination = new QLineEdit(this);
    m_destination->setMinimumWidth(m_destination->fontMetrics().averageCharWidth() * 48);
    m_browse = new QPushButton(this);
    dest->addWidget(m_destination, 1);
    dest->addWidget(m_browse);
    m_destinationLabel = new QLabel(this);
    m_destinationLabel->setBuddy(m_destination);
    form->addRow(m_destinationLabel, dest);

    m_pseudonymise = new QCheckBox(this);
    form->addRow(QString(), m_pseudonymise);
    m_pseudonym = new QLineEdit(this);
    m_pseudonymLabel = new QLabel(this);
    m_pseudonymLabel->setBuddy(m_pseudonym);
    form->addRow(m_pseudonymLabel, m_pseudonym);

    if (m_logic->scope() == ExportDialogLogic::Scope::Patient) {
        auto* period = new QHBoxLayout;
        m_fromOn = new QCheckBox(this);
        m_from = new QDateEdit(QDate::currentDate().addMonths(-3), this);
        m_from->setCalendarPopup(true);
        m_toOn = new QCheckBox(this);
        m_to = new QDateEdit(QDate::currentDate(), this);
        m_to->setCalendarPopup(true);
        period->addWidget(m_fromOn);
        period->addWidget(m_from);
        period->addSpacing(12);
        period->addWidget(m_toOn);
        period->addWidget(m_to);
        period->addStretch(1);
        form->addRow(QString(), period);
        auto update = [this] {
            m_from->setEnabled(m_fromOn->isChecked());
            m_to->setEnabled(m_toOn->isChecked());
            m_logic->setPeriod(m_fromOn->isChecked() ? m_from->date() : QDate(),
                               m_toOn->isChecked() ? m_to->date() : QDate());
        };
        connect(m_fromOn, &QCheckBox::toggled, this, update);
        connect(m_toOn, &QCheckBox::toggled, this, update);
        connect(m_from, &QDateEdit::dateChanged, this, update);
        connect(m_to, &QDateEdit::dateChanged, this, update);
        update();
    }
    layout->addLayout(form);

    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_status);
    layout->addStretch(1);

    m_buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    m_export = m_buttons->addButton(QString(), QDialogButtonBox::AcceptRole);
    m_export->setDefault(true);
    layout->addWidget(m_buttons);

    connect(m_format, &QComboBox::currentIndexChanged, this, [this] {
        m_logic->setFormat(static_cast<ExportFormat>(m_format->currentData().toInt()));
        if (!m_destinationEdited) m_destination->setText(m_logic->suggestedDestination(m_baseFolder));
    });
    connect(m_destination, &QLineEdit::textEdited, this, [this] { m_destinationEdited = true; });
    connect(m_destination, &QLineEdit::textChanged, m_logic, &ExportDialogLogic::setDestination);
    connect(m_pseudonymise, &QCheckBox::toggled, this, [this](bool on) {
        m_logic->setPseudonymise(on);
        if (!m_destinationEdited) m_destination->setText(m_logic->suggestedDestination(m_baseFolder));
    });
    connect(m_pseudonym, &QLineEdit::textChanged, m_logic, &ExportDialogLogic::setPseudonym);
    connect(m_browse, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(m_export, &QPushButton::clicked, this, [this] { exportNow(); });
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_logic, &ExportDialogLogic::changed, this, &ExportDialog::refresh);

    m_destination->setText(m_logic->suggestedDestination(m_baseFolder));
    retranslate();
    refresh();
}

void ExportDialog::setBaseFolder(const QString& dir) {
    m_baseFolder = dir;
    if (!m_destinationEdited) m_destination->setText(m_logic->suggestedDestination(m_baseFolder));
}

QString ExportDialog::statusText() const { return m_status->text(); }

void ExportDialog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QDialog::changeEvent(event);
}

void ExportDialog::retranslate() {
    setWindowTitle(tr("Export for research"));
    m_subject->setText(m_logic->subject());
    m_formatLabel->setText(tr("&Format:"));
    for (int i = 0; i < m_format->count(); ++i) {
        m_format->setItemText(i, ExportDialogLogic::formatLabel(static_cast<ExportFormat>(m_format->itemData(i).toInt())));
    }
    m_destinationLabel->setText(tr("&Save to:"));
    m_browse->setText(tr("&Browse…"));
    m_pseudonymise->setText(tr("&Pseudonymise (no name, record number or date of birth)"));
    m_pseudonymLabel->setText(tr("Pseudo&nym:"));
    m_pseudonym->setPlaceholderText(tr("random if left empty"));
    if (m_fromOn) {
        m_fromOn->setText(tr("F&rom"));
        m_toOn->setText(tr("&To"));
    }
    m_export->setText(tr("&Export"));
    refresh();
}

void ExportDialog::refresh() {
    m_description->setText(ExportDialogLogic::formatDescription(m_logic->format()));
    m_pseudonym->setEnabled(m_logic->pseudonymise());
    m_pseudonymLabel->setEnabled(m_logic->pseudonymise());
    const QString why = m_logic->validationMessage();
    m_export->setEnabled(why.isEmpty());
    m_export->setToolTip(why);
    if (!why.isEmpty()) m_status->setText(why);
    else if (m_status->text() == m_lastValidation) m_status->clear();
    m_lastValidation = why;
}

void ExportDialog::browse() {
    QString chosen;
    if (m_logic->destinationIsFolder()) {
        chosen = QFileDialog::getExistingDirectory(this, tr("Export into folder"), m_baseFolder);
    } else {
        chosen = QFileDialog::getSaveFileName(this, tr("Export to file"), m_destination->text());
    }
    if (chosen.isEmpty()) return;
    m_destinationEdited = true;
    m_destination->setText(chosen);
}

bool ExportDialog::exportNow() {
    QProgressDialog progress(tr("Exporting…"), tr("Cancel"), 0, 1, this);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(500);
    try {
        const ExportResult r = m_logic->run([&](int done, int total) {
            progress.setMaximum(std::max(total, 1));
            progress.setValue(done);
            QApplication::processEvents();
            return !progress.wasCanceled();
        });
        QString text = tr("Exported %n file(s) to %1.", "", static_cast<int>(r.files.size()))
                           .arg(QDir::toNativeSeparators(m_logic->destination()));
        if (!r.warnings.isEmpty()) {
            text += QLatin1Char('\n') + tr("Left out: %1").arg(r.warnings.join(QStringLiteral("; ")));
        }
        m_status->setText(text);
        emit exported(r);
        return true;
    } catch (const std::exception& e) {
        m_status->setText(tr("The export failed: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
}

}  // namespace armrehab::ui
