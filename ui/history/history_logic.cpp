// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/history/history_logic.h"

#include "db/history_queries.h"

#include <QCoreApplication>
#include <QLocale>
#include <QUndoCommand>

#include <cmath>
#include <functional>
#include <tuple>

namespace armrehab::ui {
namespace {

QString deg(double v, int decimals = 1) { return QLocale().toString(v, 'f', decimals) + QStringLiteral("°"); }
QString signedDeg(double v) {
    return (v > 0 ? QStringLiteral("+") : QString()) + QLocale().toString(v, 'f', 1) + QStringLiteral("°");
}
QString dateText(const QDateTime& t) { return QLocale().toString(t.toLocalTime().date(), QLocale::ShortFormat); }

/// The id of the patient's score on `day`, if any.
std::optional<qint64> scoreIdOn(db::Repository& repo, qint64 patientId, const QDate& day) {
    for (const db::FuglMeyerScore& s : repo.fuglMeyerHistory(patientId)) {
        if (s.assessedOn == day) return s.id;
    }
    return std::nullopt;
}

// Each command first runs when created (so a refused edit never reaches the
// stack); QUndoStack::push() then calls redo(), which skips that first time.
class FuglMeyerCommand : public QUndoCommand {
public:
    FuglMeyerCommand(HistoryLogic& logic, const QString& text, std::function<void()> doIt, std::function<void()> undoIt)
        : QUndoCommand(text), m_logic(logic), m_do(std::move(doIt)), m_undo(std::move(undoIt)) {}
    void redo() override {
        if (m_first) {
            m_first = false;
            return;
        }
        m_logic.applyFuglMeyerChange(m_do);
    }
    void undo() override { m_logic.applyFuglMeyerChange(m_undo); }

private:
    HistoryLogic& m_logic;
    std::function<void()> m_do;
    std::function<void()> m_undo;
    bool m_first = true;
};

}  // namespace

QString historyJointName(int jointIndex) {
    switch (jointIndex) {
        case 0: return QCoreApplication::translate("armrehab::ui::HistoryLogic", "Shoulder abduction");
        case 1: return QCoreApplication::translate("armrehab::ui::HistoryLogic", "Shoulder flexion");
        case 2: return QCoreApplication::translate("armrehab::ui::HistoryLogic", "Shoulder rotation");
        case 3: return QCoreApplication::translate("armrehab::ui::HistoryLogic", "Elbow flexion");
        case 4: return QCoreApplication::translate("armrehab::ui::HistoryLogic", "Forearm pronation");
        default: return QStringLiteral("q%1").arg(jointIndex + 1);
    }
}

// --- FuglMeyerModel -----------------------------------------------------------------------

FuglMeyerModel::FuglMeyerModel(HistoryLogic& logic, QObject* parent) : QAbstractTableModel(parent), m_logic(logic) {}

int FuglMeyerModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_logic.data().fuglMeyer.size());
}
int FuglMeyerModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

const db::FuglMeyerScore& FuglMeyerModel::scoreAt(int row) const {
    return m_logic.data().fuglMeyer.at(static_cast<std::size_t>(row));
}

QVariant FuglMeyerModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const db::FuglMeyerScore& s = scoreAt(index.row());
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
            case Date: return QLocale().toString(s.assessedOn, QLocale::ShortFormat);
            case Score: return QLocale().toString(s.motorScore);
            case Notes: return s.notes;
            default: return {};
        }
    }
    if (role == Qt::EditRole) {
        switch (index.column()) {
            case Date: return s.assessedOn;
            case Score: return s.motorScore;
            case Notes: return s.notes;
            default: return {};
        }
    }
    if (role == Qt::TextAlignmentRole && index.column() == Score) return int(Qt::AlignRight | Qt::AlignVCenter);
    return {};
}

QVariant FuglMeyerModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case Date: return tr("Date");
        case Score: return tr("FMA-UE motor (0–66)");
        case Notes: return tr("Notes");
        default: return {};
    }
}

Qt::ItemFlags FuglMeyerModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) return Qt::NoItemFlags;
    return Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsEditable;
}

bool FuglMeyerModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || !index.isValid() || index.row() >= rowCount()) return false;
    const db::FuglMeyerScore s = scoreAt(index.row());
    QDate date = s.assessedOn;
    int score = s.motorScore;
    QString notes = s.notes;
    switch (index.column()) {
        case Date: date = value.toDate(); break;
        case Score: {
            bool ok = false;
            score = value.toInt(&ok);
            if (!ok) return false;
            break;
        }
        case Notes: notes = value.toString(); break;
        default: return false;
    }
    return m_logic.editFuglMeyer(s.assessedOn, date, score, notes);
}

void FuglMeyerModel::reset() {
    beginResetModel();
    endResetModel();
}

// --- HistoryLogic -------------------------------------------------------------------------

HistoryLogic::HistoryLogic(db::Repository& repository, QObject* parent)
    : QObject(parent), m_repository(repository), m_fmaModel(std::make_unique<FuglMeyerModel>(*this)) {}

HistoryLogic::~HistoryLogic() = default;

std::pair<QDate, QDate> historyPeriodRange(HistoryPeriod preset, const QDate& today) {
    switch (preset) {
        case HistoryPeriod::Last30Days: return {today.addDays(-30), today};
        case HistoryPeriod::Last3Months: return {today.addMonths(-3), today};
        case HistoryPeriod::All:
        case HistoryPeriod::Custom: break;
    }
    return {QDate(), QDate()};
}

QString historyPeriodName(HistoryPeriod period) {
    switch (period) {
        case HistoryPeriod::Last30Days: return HistoryLogic::tr("Last 30 days");
        case HistoryPeriod::Last3Months: return HistoryLogic::tr("Last 3 months");
        case HistoryPeriod::All: return HistoryLogic::tr("All sessions");
        case HistoryPeriod::Custom: return HistoryLogic::tr("Custom period");
    }
    return {};
}

void HistoryLogic::setToday(std::function<QDate()> today) {
    m_today = today ? std::move(today) : std::function<QDate()>(&QDate::currentDate);
}

void HistoryLogic::setPeriodPreset(HistoryPeriod preset) {
    if (preset == HistoryPeriod::Custom) return;  // a custom period comes with its dates (setPeriod)
    m_preset = preset;
    std::tie(m_from, m_to) = historyPeriodRange(preset, m_today());
    reload();
}

void HistoryLogic::setPatient(qint64 patientId) {
    m_patientId = patientId;
    m_undo.clear();
    // A preset follows the calendar: "last 30 days" of today, not of the day it was chosen.
    if (m_preset != HistoryPeriod::Custom) std::tie(m_from, m_to) = historyPeriodRange(m_preset, m_today());
    reload();
}

void HistoryLogic::setPeriod(const QDate& from, const QDate& to) {
    if (from.isValid() && to.isValid() && from > to) {
        emit errorOccurred(tr("The period starts (%1) after it ends (%2).")
                               .arg(QLocale().toString(from, QLocale::ShortFormat),
                                    QLocale().toString(to, QLocale::ShortFormat)));
        return;
    }
    m_preset = HistoryPeriod::Custom;
    m_from = from;
    m_to = to;
    reload();
}

void HistoryLogic::setParams(const ProgressParams& params) {
    m_params = params;
    reload();
}

void HistoryLogic::reload() {
    m_data = ProgressData{};
    m_loaded = false;
    if (m_patientId != 0) {
        try {
            m_data = loadProgressData(m_repository, m_patientId, m_from, m_to, m_params);
            m_loaded = true;
        } catch (const std::exception& e) {
            emit errorOccurred(tr("Cannot load the patient's history: %1").arg(QString::fromUtf8(e.what())));
        }
    }
    m_fmaModel->reset();
    emit dataChanged();
}

const std::vector<RomSessionPoint>& HistoryLogic::romSeries(int jointIndex, RomSeries series) const {
    static const std::vector<RomSessionPoint> kNone;
    if (jointIndex < 0 || jointIndex >= kJointCount) return kNone;
    const JointProgress& j = m_data.joints[static_cast<std::size_t>(jointIndex)];
    switch (series) {
        case RomSeries::Free: return j.free;
        case RomSeries::Restrained: return j.restrained;
        case RomSeries::Unaffected: return j.unaffected;
    }
    return kNone;
}

QString HistoryLogic::romPointText(int jointIndex, RomSeries series, int index) const {
    const auto& points = romSeries(jointIndex, series);
    if (index < 0 || index >= static_cast<int>(points.size())) return {};
    const RomSessionPoint& p = points[static_cast<std::size_t>(index)];
    QString kind;
    switch (series) {
        case RomSeries::Free: kind = tr("without trunk restraint"); break;
        case RomSeries::Restrained: kind = tr("with trunk restraint"); break;
        case RomSeries::Unaffected: kind = tr("unaffected side"); break;
    }
    QString text = tr("%1, %2\n%3: %4 (%n trial(s))", nullptr, p.trials)
                       .arg(dateText(p.startedAt), kind, historyJointName(jointIndex), deg(p.rangeDeg));
    if (series != RomSeries::Unaffected && index > 0) {
        const JointProgress& j = m_data.joints[static_cast<std::size_t>(jointIndex)];
        const double change = p.rangeDeg - points.front().rangeDeg;
        text += QLatin1Char('\n') + tr("Change since baseline: %1 (MDC %2)").arg(signedDeg(change), deg(j.mdcDeg));
    }
    return text;
}

QString HistoryLogic::compensationPointText(int sessionIndex) const {
    if (sessionIndex < 0 || sessionIndex >= static_cast<int>(m_data.sessions.size())) return {};
    const SessionProgress& s = m_data.sessions[static_cast<std::size_t>(sessionIndex)];
    QString text = tr("%1: %n compensation event(s)", nullptr, s.compensationEvents).arg(dateText(s.startedAt));
    text += QLatin1Char('\n') + tr("%n alert(s)", nullptr, s.compensationAlerts);
    if (auto rate = s.compensationPerMovement()) {
        text += QLatin1Char('\n') + tr("%1 per movement (%n movement(s))", nullptr, s.movements)
                                        .arg(QLocale().toString(*rate, 'f', 2));
    }
    return text;
}

QString HistoryLogic::fuglMeyerPointText(int index) const {
    if (index < 0 || index >= static_cast<int>(m_data.fuglMeyer.size())) return {};
    const db::FuglMeyerScore& s = m_data.fuglMeyer[static_cast<std::size_t>(index)];
    QString text = tr("%1: FMA-UE motor %2 / 66").arg(QLocale().toString(s.assessedOn, QLocale::ShortFormat))
                       .arg(QLocale().toString(s.motorScore));
    if (!s.notes.isEmpty()) text += QLatin1Char('\n') + s.notes;
    return text;
}

QString HistoryLogic::changeSummary(int jointIndex) const {
    if (jointIndex < 0 || jointIndex >= kJointCount) return {};
    const JointProgress& j = m_data.joints[static_cast<std::size_t>(jointIndex)];
    QStringList lines;
    auto line = [&](const std::optional<RomChange>& c, const QString& kind) {
        if (!c) {
            lines << tr("%1: fewer than two sessions, no change to show").arg(kind);
            return;
        }
        lines << tr("%1: %2 → %3, change %4 — %5")
                     .arg(kind, deg(c->baselineDeg), deg(c->latestDeg), signedDeg(c->changeDeg),
                          c->beyondMdc ? tr("beyond the MDC of %1: a real change").arg(deg(j.mdcDeg))
                                       : tr("within the MDC of %1: not a detectable change").arg(deg(j.mdcDeg)));
    };
    line(j.freeChange, tr("Without trunk restraint"));
    line(j.restrainedChange, tr("With trunk restraint"));
    return lines.join(QLatin1Char('\n'));
}

QString HistoryLogic::mdcStatement(int jointIndex) const {
    if (jointIndex < 0 || jointIndex >= kJointCount) return {};
    const JointProgress& j = m_data.joints[static_cast<std::size_t>(jointIndex)];
    if (j.mdcMeasured) {
        return tr("MDC95 %1, measured from %n pair(s) of repeated trials of this patient.", nullptr, j.mdcPairs)
            .arg(deg(j.mdcDeg));
    }
    if (m_params.romMdcDeg) return tr("MDC %1, set by the clinic.").arg(deg(j.mdcDeg));
    return tr("MDC %1 (default: too few repeated trials to measure it).").arg(deg(j.mdcDeg));
}

std::optional<qint64> HistoryLogic::nearestSession(const QDateTime& at) const {
    std::optional<qint64> best;
    qint64 bestMs = 0;
    for (const SessionProgress& s : m_data.sessions) {
        const qint64 ms = std::abs(s.startedAt.msecsTo(at));
        if (!best || ms < bestMs) {
            best = s.id;
            bestMs = ms;
        }
    }
    return best;
}

void HistoryLogic::openSession(qint64 sessionId) {
    if (m_data.session(sessionId)) emit sessionActivated(sessionId);
}

bool HistoryLogic::applyFuglMeyerChange(const std::function<void()>& change) {
    try {
        change();
    } catch (const std::exception& e) {
        emit errorOccurred(tr("The Fugl-Meyer score was not saved: %1").arg(QString::fromUtf8(e.what())));
        reload();
        return false;
    }
    reload();
    return true;
}

bool HistoryLogic::addFuglMeyer(const QDate& assessedOn, int motorScore, const QString& notes) {
    if (m_patientId == 0) return false;
    db::FuglMeyerScore s;
    s.patientId = m_patientId;
    s.assessedOn = assessedOn;
    s.motorScore = motorScore;
    s.assessorId = m_repository.actor().userId;
    s.notes = notes;
    db::Repository& repo = m_repository;
    const qint64 patient = m_patientId;
    auto doIt = [&repo, s] { repo.addFuglMeyer(s); };
    auto undoIt = [&repo, patient, assessedOn] {
        if (auto id = scoreIdOn(repo, patient, assessedOn)) db::deleteFuglMeyer(repo, *id);
    };
    if (!applyFuglMeyerChange(doIt)) return false;
    m_undo.push(new FuglMeyerCommand(*this, tr("Add Fugl-Meyer score"), doIt, undoIt));
    return true;
}

bool HistoryLogic::editFuglMeyer(const QDate& assessedOn, const QDate& newDate, int motorScore, const QString& notes) {
    if (m_patientId == 0) return false;
    db::Repository& repo = m_repository;
    const qint64 patient = m_patientId;
    const auto id = scoreIdOn(repo, patient, assessedOn);
    if (!id) {
        emit errorOccurred(tr("No Fugl-Meyer score on %1.").arg(QLocale().toString(assessedOn, QLocale::ShortFormat)));
        return false;
    }
    const db::FuglMeyerScore before = db::fuglMeyerScore(repo, *id);
    db::FuglMeyerScore after = before;
    after.assessedOn = newDate;
    after.motorScore = motorScore;
    after.notes = notes;
    auto setTo = [&repo, patient](QDate findOn, db::FuglMeyerScore value) {
        return [&repo, patient, findOn, value]() mutable {
            const auto current = scoreIdOn(repo, patient, findOn);
            if (!current) throw db::NotFoundError("the score to change is no longer stored");
            value.id = *current;
            db::updateFuglMeyer(repo, value);
        };
    };
    auto doIt = setTo(before.assessedOn, after);
    auto undoIt = setTo(after.assessedOn, before);
    if (!applyFuglMeyerChange(doIt)) return false;
    m_undo.push(new FuglMeyerCommand(*this, tr("Edit Fugl-Meyer score"), doIt, undoIt));
    return true;
}

bool HistoryLogic::removeFuglMeyer(const QDate& assessedOn) {
    if (m_patientId == 0) return false;
    db::Repository& repo = m_repository;
    const qint64 patient = m_patientId;
    const auto id = scoreIdOn(repo, patient, assessedOn);
    if (!id) return false;
    db::FuglMeyerScore before = db::fuglMeyerScore(repo, *id);
    auto doIt = [&repo, patient, assessedOn] {
        if (auto current = scoreIdOn(repo, patient, assessedOn)) db::deleteFuglMeyer(repo, *current);
    };
    auto undoIt = [&repo, before] { repo.addFuglMeyer(before); };
    if (!applyFuglMeyerChange(doIt)) return false;
    m_undo.push(new FuglMeyerCommand(*this, tr("Delete Fugl-Meyer score"), doIt, undoIt));
    return true;
}

}  // namespace armrehab::ui
