// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/history/progress_data.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

namespace armrehab::ui {
namespace {


QDate sessionDate(const QDateTime& t) { return t.toUTC().date(); }

bool inPeriod(const QDate& d, const QDate& from, const QDate& to) {
    return (!from.isValid() || d >= from) && (!to.isValid() || d <= to);
}

/// The patient's other arm, when the affected side is one arm.
QString otherSide(const QString& affected) {
    if (affected == QLatin1String("left")) return QStringLiteral("right");
    if (affected == QLatin1String("right")) return QStringLiteral("left");
    return {};
}

std::optional<RomChange> changeOf(const std::vector<RomSessionPoint>& series, double mdcDeg) {
    if (series.size() < 2) return std::nullopt;
    RomChange c;
    c.baselineSessionId = series.front().sessionId;
    c.latestSessionId = series.back().sessionId;
    c.baselineDeg = series.front().rangeDeg;
    c.latestDeg = series.back().rangeDeg;
    c.changeDeg = c.latestDeg - c.baselineDeg;
    c.beyondMdc = std::abs(c.changeDeg) >= mdcDeg;
    return c;
}

}  // namespace

double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

std::optional<int> ageInYears(const QDate& dob, const QDate& onDate) {
    if (!dob.isValid() || !onDate.isValid() || onDate < dob) return std::nullopt;
    int years = onDate.year() - dob.year();
    if (onDate.month() < dob.month() || (onDate.month() == dob.month() && onDate.day() < dob.day())) --years;
    return years;
}

AgeGroup ageGroupFor(std::optional<int> ageYears) {
    if (!ageYears) return AgeGroup::Unknown;
    return *ageYears >= 65 ? AgeGroup::Older : AgeGroup::Adult;
}

NormativeBand normativeBand(db::Joint joint, AgeGroup group) {
    // Means in degrees from clinical-reference.md (Norkin & White Table A.1,
    // Gill 2020, Zwerus 2017), as arcs of the model's joints.
    const bool older = group == AgeGroup::Older;
    switch (joint) {
        case db::Joint::ShoulderAbduction:
            // Adult: AAOS 180, Boone & Azen 184. Older: community cohort 149.7 (F) … Walker 165.
            return older ? NormativeBand{149.7, 165.0, "Walker; Gill 2020"} : NormativeBand{180.0, 184.0, "AAOS; Boone & Azen"};
        case db::Joint::ShoulderFlexion:
            // Adult: Boone & Azen 167, AAOS 180. Older: community cohort 158.5 (F) … Walker 165.
            return older ? NormativeBand{158.5, 165.0, "Walker; Gill 2020"} : NormativeBand{167.0, 180.0, "Boone & Azen; AAOS"};
        case db::Joint::ShoulderRotation:
            // Internal + external: AAOS 70 + 90, Boone & Azen 69 + 104; Walker 62 + 81.
            return older ? NormativeBand{143.0, 143.0, "Walker"} : NormativeBand{160.0, 173.0, "AAOS; Boone & Azen"};
        case db::Joint::ElbowFlexion:
            // Flexion minus the extension deficit: Boone & Azen 143 (+1), AAOS 150; Walker 143 − 4.
            return older ? NormativeBand{139.0, 139.0, "Walker"} : NormativeBand{144.0, 150.0, "Boone & Azen; AAOS"};
        case db::Joint::ForearmPronation:
            // Pronation + supination: Boone & Azen 76 + 82, AAOS 80 + 80, Zwerus 80 + 87; Walker 71 + 74.
            return older ? NormativeBand{145.0, 145.0, "Walker"} : NormativeBand{158.0, 167.0, "Boone & Azen; AAOS; Zwerus 2017"};
    }
    return {};
}

std::optional<double> SessionProgress::compensationPerMovement() const {
    if (movements <= 0) return std::nullopt;
    return static_cast<double>(compensationEvents) / static_cast<double>(movements);
}

int DirectionCounts::total(int k) const {
    if (k < 0 || k >= directions()) return 0;
    return caution[static_cast<std::size_t>(k)] + alert[static_cast<std::size_t>(k)];
}

int DirectionCounts::maxTotal() const {
    int m = 0;
    for (int k = 0; k < directions(); ++k) m = std::max(m, total(k));
    return m;
}

int DirectionCounts::grandTotal() const {
    int n = unassigned;
    for (int k = 0; k < directions(); ++k) n += total(k);
    return n;
}

const SessionProgress* ProgressData::session(qint64 id) const {
    for (const SessionProgress& s : sessions) {
        if (s.id == id) return &s;
    }
    return nullptr;
}

ProgressData buildProgressData(const db::Patient& patient, const QDate& from, const QDate& to,
                               const std::vector<db::SessionSummary>& sessionRows,
                               const std::array<std::vector<db::RomPoint>, kJointCount>& rom,
                               const std::vector<db::TrialOverview>& trials,
                               const std::vector<db::CompensationRecord>& compensation,
                               const std::vector<db::FuglMeyerScore>& fuglMeyer, const ProgressParams& params) {
    if (from.isValid() && to.isValid() && from > to) {
        throw std::invalid_argument(("progress period: expected the first day on or before the last, got " +
                                     from.toString(Qt::ISODate) + " to " + to.toString(Qt::ISODate))
                                        .toStdString());
    }
    ProgressData d;
    d.patient = patient;
    d.params = params;

    std::vector<db::SessionSummary> rows;
    for (const db::SessionSummary& s : sessionRows) {
        if (inPeriod(sessionDate(s.startedAt), from, to)) rows.push_back(s);
    }
    std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
        return a.startedAt != b.startedAt ? a.startedAt < b.startedAt : a.id < b.id;
    });
    d.from = from.isValid() ? from : (rows.empty() ? QDate() : sessionDate(rows.front().startedAt));
    d.to = to.isValid() ? to : (rows.empty() ? QDate() : sessionDate(rows.back().startedAt));
    d.ageYears = ageInYears(patient.dateOfBirth, d.to.isValid() ? d.to : QDate::currentDate());
    d.ageGroup = ageGroupFor(d.ageYears);

    const QString other = otherSide(patient.affectedSide);
    std::map<qint64, std::size_t> rowOf;
    for (const db::SessionSummary& s : rows) {
        SessionProgress p;
        p.id = s.id;
        p.startedAt = s.startedAt;
        p.therapist = s.therapist;
        p.armSide = s.armSide;
        p.affectedSide = other.isEmpty() || s.armSide != other;
        p.trials = s.trials;
        p.movements = s.movements;
        p.compensationEvents = s.compensationEvents;
        p.maxShoulderDisplacementM = s.maxShoulderDisplacementM;
        rowOf[s.id] = d.sessions.size();
        d.sessions.push_back(std::move(p));
    }
    for (const db::TrialOverview& t : trials) {
        auto it = rowOf.find(t.sessionId);
        if (it != rowOf.end() && t.trunkRestraint) ++d.sessions[it->second].restrainedTrials;
    }

    // Compensation per direction (affected side only: the map is about the
    // patient's compensation while training the affected arm).
    int directions = std::max(1, params.directions);
    for (const db::CompensationRecord& c : compensation) {
        if (rowOf.count(c.sessionId) && c.targetIndex && *c.targetIndex >= directions && *c.targetIndex < 64)
            directions = *c.targetIndex + 1;
    }
    d.directions.caution.assign(static_cast<std::size_t>(directions), 0);
    d.directions.alert.assign(static_cast<std::size_t>(directions), 0);
    for (const db::CompensationRecord& c : compensation) {
        auto it = rowOf.find(c.sessionId);
        if (it == rowOf.end()) continue;
        const bool alert = c.peakDisplacementM >= params.alertM;
        SessionProgress& s = d.sessions[it->second];
        if (alert) ++s.compensationAlerts;
        if (!s.affectedSide) continue;
        if (!c.targetIndex || *c.targetIndex < 0 || *c.targetIndex >= directions) {
            ++d.directions.unassigned;
        } else {
            auto& counts = alert ? d.directions.alert : d.directions.caution;
            ++counts[static_cast<std::size_t>(*c.targetIndex)];
        }
    }

    for (int j = 0; j < kJointCount; ++j) {
        JointProgress& jp = d.joints[static_cast<std::size_t>(j)];
        jp.joint = db::kAllJoints[j];
        jp.band = normativeBand(jp.joint, d.ageGroup);
        // Per session and kind: sum and count of the trials' ranges.
        struct Acc {
            double sum = 0.0;
            int n = 0;
        };
        std::map<qint64, std::array<Acc, 3>> acc;  // free, restrained, unaffected
        double sumSq = 0.0;
        int pairs = 0;
        std::map<std::pair<qint64, bool>, double> lastOfKind;  // (session, restrained) → previous trial's range
        for (const db::RomPoint& r : rom[static_cast<std::size_t>(j)]) {
            auto it = rowOf.find(r.sessionId);
            if (it == rowOf.end()) continue;
            const SessionProgress& s = d.sessions[it->second];
            const double deg = degrees(r.rangeRad);
            const int slot = !s.affectedSide ? 2 : (r.trunkRestraint ? 1 : 0);
            acc[r.sessionId][static_cast<std::size_t>(slot)].sum += deg;
            ++acc[r.sessionId][static_cast<std::size_t>(slot)].n;
            if (s.affectedSide) {
                const auto key = std::make_pair(r.sessionId, r.trunkRestraint);
                if (auto prev = lastOfKind.find(key); prev != lastOfKind.end()) {
                    sumSq += (deg - prev->second) * (deg - prev->second);
                    ++pairs;
                }
                lastOfKind[key] = deg;
            }
        }
        for (const SessionProgress& s : d.sessions) {
            auto it = acc.find(s.id);
            if (it == acc.end()) continue;
            std::vector<RomSessionPoint>* out[3] = {&jp.free, &jp.restrained, &jp.unaffected};
            for (std::size_t k = 0; k < 3; ++k) {
                const Acc& a = it->second[k];
                if (a.n > 0) out[k]->push_back({s.id, s.startedAt, a.sum / a.n, a.n});
            }
        }
        if (params.romMdcDeg) {
            jp.mdcDeg = *params.romMdcDeg;
        } else if (pairs >= params.minRepeatPairs) {
            jp.mdcDeg = 1.96 * std::sqrt(sumSq / pairs);
            jp.mdcPairs = pairs;
            jp.mdcMeasured = true;
        } else {
            jp.mdcDeg = params.defaultRomMdcDeg;
        }
        jp.freeChange = changeOf(jp.free, jp.mdcDeg);
        jp.restrainedChange = changeOf(jp.restrained, jp.mdcDeg);
    }
    for (SessionProgress& s : d.sessions) {
        for (int j = 0; j < kJointCount; ++j) {
            const JointProgress& jp = d.joints[static_cast<std::size_t>(j)];
            const auto* series = s.affectedSide ? &jp.free : &jp.unaffected;
            auto find = [&](const std::vector<RomSessionPoint>& v) -> std::optional<double> {
                for (const auto& p : v)
                    if (p.sessionId == s.id) return p.rangeDeg;
                return std::nullopt;
            };
            auto v = find(*series);
            if (!v && s.affectedSide) v = find(jp.restrained);
            s.romDeg[static_cast<std::size_t>(j)] = v;
        }
    }

    for (const db::FuglMeyerScore& f : fuglMeyer) {
        if (inPeriod(f.assessedOn, from, to)) d.fuglMeyer.push_back(f);
    }
    std::sort(d.fuglMeyer.begin(), d.fuglMeyer.end(),
              [](const auto& a, const auto& b) { return a.assessedOn < b.assessedOn; });
    if (d.fuglMeyer.size() >= 2) d.fuglMeyerChange = d.fuglMeyer.back().motorScore - d.fuglMeyer.front().motorScore;
    return d;
}

ProgressData loadProgressData(db::Repository& repository, qint64 patientId, const QDate& from, const QDate& to,
                              const ProgressParams& params) {
    if (from.isValid() && to.isValid() && from > to) {
        throw std::invalid_argument(("progress period: expected the first day on or before the last, got " +
                                     from.toString(Qt::ISODate) + " to " + to.toString(Qt::ISODate))
                                        .toStdString());
    }
    const db::Patient patient = repository.patient(patientId);
    std::array<std::vector<db::RomPoint>, kJointCount> rom;
    for (int j = 0; j < kJointCount; ++j) rom[static_cast<std::size_t>(j)] = repository.romHistory(patientId, db::kAllJoints[j]);
    return buildProgressData(patient, from, to, repository.sessionHistory(patientId), rom,
                             db::trialOverview(repository, patientId), db::compensationHistory(repository, patientId),
                             repository.fuglMeyerHistory(patientId), params);
}

}  // namespace armrehab::ui
