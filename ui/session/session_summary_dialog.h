// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A stored session's summary, opened from the patient's session history: one
// tab per trial with what the database holds (TrialSummaryWidget), aborted
// trials marked. Reads through the audited Repository.

#include <QDialog>

namespace armrehab::db {
class Repository;
}

namespace armrehab::ui {

class SessionSummaryDialog : public QDialog {
    Q_OBJECT

public:
    /// `patientId` (> 0) adds "Export…" (research formats, ExportDialog).
    /// @throws db::NotFoundError for an unknown session.
    SessionSummaryDialog(db::Repository& repository, qint64 sessionId, QWidget* parent = nullptr,
                         qint64 patientId = 0);
    [[nodiscard]] int trialCount() const { return m_trials; }

private:
    int m_trials = 0;
};

}  // namespace armrehab::ui
