// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/session/session_summary_dialog.h"

#include "db/repository.h"
#include "ui/export/export_dialog.h"
#include "ui/session/trial_summary_widget.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QTabWidget>
#include <QVBoxLayout>

namespace armrehab::ui {

SessionSummaryDialog::SessionSummaryDialog(db::Repository& repository, qint64 sessionId, QWidget* parent,
                                           qint64 patientId)
    : QDialog(parent) {
    setObjectName(QStringLiteral("sessionSummaryDialog"));
    setWindowTitle(tr("Session summary"));
    auto* layout = new QVBoxLayout(this);
    auto* tabs = new QTabWidget(this);
    const std::vector<db::Trial> trials = repository.sessionTrials(sessionId);
    for (const db::Trial& t : trials) {
        auto* page = new TrialSummaryWidget(tabs);
        db::TrialResults results;
        QString problem;
        try {
            results = repository.trialResults(t.id);
        } catch (const std::exception&) {
            problem = tr("no results were stored for this trial");
        }
        page->showTrial(t.trialIndex, t.trunkRestraint, t.status == QLatin1String("aborted"),
                        t.plannedMovements.value_or(results.movementsDetected), results, problem);
        tabs->addTab(page, t.status == QLatin1String("aborted") ? tr("Trial %1 (aborted)").arg(t.trialIndex)
                                                                : tr("Trial %1").arg(t.trialIndex));
    }
    m_trials = static_cast<int>(trials.size());
    if (trials.empty()) {
        auto* empty = new QLabel(tr("This session has no trials."), this);
        empty->setAlignment(Qt::AlignCenter);
        layout->addWidget(empty);
    }
    layout->addWidget(tabs, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    if (patientId > 0 && !trials.empty()) {
        QPushButton* exportButton = buttons->addButton(tr("&Export…"), QDialogButtonBox::ActionRole);
        exportButton->setObjectName(QStringLiteral("exportSession"));
        exportButton->setToolTip(tr("Research formats: CSV, OpenSim (.mot, .sto, .trc), HL7 FHIR"));
        connect(exportButton, &QPushButton::clicked, this, [this, &repository, patientId, sessionId]() {
            ExportDialog::forStoredSession(repository, patientId, sessionId, this)->open();
        });
    }
    layout->addWidget(buttons);
    resize(900, 640);
}

}  // namespace armrehab::ui
