// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/streaming_analysis.h"

#include "core/analysis/range_arithmetic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace armrehab::core {
namespace {

// The whole-track analysis's own arithmetic, so that the results are its to the bit.
using analysis_detail::emptyRanges;
using analysis_detail::finalize;
using analysis_detail::include;
using analysis_detail::median;
using analysis_detail::percentile;

/// A sample as the temporary file holds it: t, q1..q5, shoulder, hand, valid.
constexpr std::size_t kSpillDoubles = 13;

std::array<double, kSpillDoubles> toRecord(const ArmTrackPoint& p) {
    return {p.tS,         p.qRad[0],     p.qRad[1],     p.qRad[2],     p.qRad[3],     p.qRad[4],         p.p_s_r.x(),
            p.p_s_r.y(),  p.p_s_r.z(),   p.p_hand_r.x(), p.p_hand_r.y(), p.p_hand_r.z(), p.valid ? 1.0 : 0.0};
}

ArmTrackPoint fromRecord(const double* r) {
    ArmTrackPoint p;
    p.tS = r[0];
    for (int i = 0; i < kArmDof; ++i) p.qRad[i] = r[1 + i];
    p.p_s_r = Eigen::Vector3d(r[6], r[7], r[8]);
    p.p_hand_r = Eigen::Vector3d(r[9], r[10], r[11]);
    p.valid = r[12] != 0.0;
    return p;
}

}  // namespace

void StreamingExerciseAnalyser::FileCloser::operator()(std::FILE* f) const { std::fclose(f); }

template <class F>
void StreamingExerciseAnalyser::forEachSpilled(F&& f) const {
    std::FILE* file = m_spill.get();
    std::rewind(file);
    constexpr std::size_t kChunk = 512;
    std::vector<double> buf(kChunk * kSpillDoubles);
    std::size_t left = m_spilled;
    while (left > 0) {
        const std::size_t n = std::min(left, kChunk);
        if (std::fread(buf.data(), sizeof(double) * kSpillDoubles, n, file) != n) {
            throw std::runtime_error("StreamingExerciseAnalyser: expected to read back " + std::to_string(m_spilled) +
                                     " samples from its temporary file, got a read error");
        }
        for (std::size_t i = 0; i < n; ++i) f(fromRecord(buf.data() + i * kSpillDoubles));
        left -= n;
    }
}

std::vector<ArmTrackPoint> StreamingExerciseAnalyser::readSpill() const {
    std::vector<ArmTrackPoint> out;
    if (!m_spill) return out;
    forEachSpilled([&](const ArmTrackPoint& p) { out.push_back(p); });
    return out;
}

StreamingExerciseAnalyser::StreamingExerciseAnalyser(const Eigen::Vector3d& p_s_ref_r, const RouletteLayout& layout,
                                                     const SegmentationParams& segmentation,
                                                     const CompensationParams& compensation)
    : m_p_s_ref_r(p_s_ref_r), m_layout(layout), m_segmentation(segmentation), m_compensation(compensation) {
    m_result.joints = emptyRanges();
    m_keepWhole = !layout.center_r || !layout.radiusM;
    if (m_keepWhole) {
        m_spill.reset(std::tmpfile());  // nullptr (no temporary folder): kept in memory
    } else {
        m_center = *layout.center_r;
        const double radius = *layout.radiusM;
        m_segment = radius > 1e-3;
        m_leaveM = segmentation.leaveFraction * radius;
        m_backM = segmentation.returnFraction * radius;
    }
}

StreamingExerciseAnalyser::StreamingExerciseAnalyser(const Eigen::Vector3d& p_s_ref_r, const RouletteLayout& layout,
                                                     std::span<const SessionEvent> events,
                                                     const SegmentationParams& segmentation,
                                                     const CompensationParams& compensation,
                                                     const EventSegmentationParams& eventParams)
    : StreamingExerciseAnalyser(p_s_ref_r, layout, segmentation, compensation) {
    m_eventMovements = movementsFromEvents(events, eventParams, &m_eventDiagnostics);
    if (layout.center_r) m_eventCenter = *layout.center_r;  // otherwise the median, at finish() (kept whole)
}

void StreamingExerciseAnalyser::add(const ArmTrackPoint& point) {
    if (m_finished) throw std::logic_error("StreamingExerciseAnalyser::add: expected before finish(), got after");
    // analyseExercise's exercise part: from the first sample at or after the
    // start on. The samples before it still count for the events' movements.
    bool beforeStart = false;
    if (!m_started) {
        if (m_layout.startS && point.tS < *m_layout.startS) {
            beforeStart = true;
            ++m_beforeStart;
            if (m_eventMovements.empty()) return;
        } else {
            m_started = true;
        }
    }
    if (!beforeStart) ++m_result.totalSamples;
    if (m_keepWhole) {
        if (beforeStart) ++m_keptBeforeStart;
        m_handX.push_back(point.p_hand_r.x());
        m_handY.push_back(point.p_hand_r.y());
        if (m_spill) {
            const std::array<double, kSpillDoubles> rec = toRecord(point);
            if (std::fwrite(rec.data(), sizeof(double), rec.size(), m_spill.get()) == rec.size()) {
                ++m_spilled;
                return;
            }
            // A full disk: what the file holds back into memory, the rest there too.
            m_kept = readSpill();
            m_spill.reset();
            m_spilled = 0;
        }
        m_kept.push_back(point);
        noteRetained();
        return;
    }
    feed(point, beforeStart);
}

void StreamingExerciseAnalyser::feed(const ArmTrackPoint& p, bool beforeStart) {
    if (!beforeStart) {
        addToPipeline(p);
        return;
    }
    // Before the exercise: no ROM, no sums, only the events' spans and peaks
    // (they come before every exercise sample, so the order is the track's).
    Settled s;
    s.tS = p.tS;
    s.valid = p.valid;
    s.hand_xy = p.p_hand_r.head<2>();
    processEvents(s, false);
}

void StreamingExerciseAnalyser::addToPipeline(const ArmTrackPoint& p) {
    Settled s;
    s.tS = p.tS;
    s.valid = p.valid;
    s.robust = JointVector::Constant(std::numeric_limits<double>::quiet_NaN());
    s.displacementM = (p.p_s_r - m_p_s_ref_r).norm();
    s.hand_xy = p.p_hand_r.head<2>();
    m_pending.push_back({s, !p.valid});
    if (p.valid) {
        m_unsettledValid.push_back(m_released + m_pending.size() - 1);
        if (m_validSeen < kRomMedianSamples) {
            m_lastValid[m_validSeen] = p.qRad;
        } else {
            std::rotate(m_lastValid.begin(), m_lastValid.begin() + 1, m_lastValid.end());
            m_lastValid.back() = p.qRad;
        }
        ++m_validSeen;
        // The centred window of valid sample j is [j - 2, j + 2], shifted
        // inwards at the ends: the 5th valid sample settles the first three,
        // each later one the one two before it (romJointValues).
        constexpr std::size_t half = kRomMedianSamples / 2;
        if (m_validSeen == kRomMedianSamples) {
            settleValid(half + 1);
        } else if (m_validSeen > kRomMedianSamples) {
            settleValid(1);
        }
    }
    release();
    noteRetained();
}

void StreamingExerciseAnalyser::settleValid(std::size_t count) {
    const std::size_t size = std::min(kRomMedianSamples, m_validSeen);
    JointVector med;
    std::array<double, kRomMedianSamples> w{};
    for (int d = 0; d < kArmDof; ++d) {
        std::size_t n = 0;
        for (std::size_t k = 0; k < size; ++k) w[n++] = m_lastValid[k][d];
        std::nth_element(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(n / 2), w.begin() + static_cast<std::ptrdiff_t>(n));
        med[d] = w[n / 2];
    }
    for (std::size_t c = 0; c < count && !m_unsettledValid.empty(); ++c) {
        Pending& p = m_pending[m_unsettledValid.front() - m_released];
        p.s.robust = med;
        p.ready = true;
        m_unsettledValid.pop_front();
    }
}

void StreamingExerciseAnalyser::release() {
    while (!m_pending.empty() && m_pending.front().ready) {
        process(m_pending.front().s);
        m_pending.pop_front();
        ++m_released;
    }
}

void StreamingExerciseAnalyser::process(const Settled& s) {
    const std::size_t i = m_index++;
    if (s.valid) {
        ++m_result.validSamples;
        include(m_result.joints, s.robust);
        m_result.maxShoulderDisplacementM = std::max(m_result.maxShoulderDisplacementM, s.displacementM);
    }
    processEvents(s, true);
    if (!m_segment) return;
    // segmentMovements' hysteresis; the candidate sums from the last sample
    // near the centre on (the start of a movement if the hand leaves next).
    const Eigen::Vector2d d = s.hand_xy - m_center;
    const double dist = d.norm();
    if (!m_out) {
        if (dist < m_backM || i == 0) {
            m_candidate = MovementSums();
            m_candidate.joints = emptyRanges();
            m_candidate.movement.firstIndex = i;
            m_candidate.movement.startS = s.tS;
        }
        sumInto(m_candidate, s);
        if (dist > m_leaveM) {
            m_out = true;
            m_candidate.movement.peakDistanceM = dist;
            m_candidate.movement.peakS = s.tS;
        }
    } else {
        sumInto(m_candidate, s);
        if (dist > m_candidate.movement.peakDistanceM) {
            m_candidate.movement.peakDistanceM = dist;
            m_candidate.movement.peakS = s.tS;
            m_candidate.movement.directionRad = std::atan2(d.y(), d.x());
        }
        if (dist < m_backM) {
            m_out = false;
            m_candidate.movement.lastIndex = i;
            m_candidate.movement.endS = s.tS;
            closeMovement(m_candidate);
            // This sample is the next candidate's first (segmentMovements' lastNear).
            m_candidate = MovementSums();
            m_candidate.joints = emptyRanges();
            m_candidate.movement.firstIndex = i;
            m_candidate.movement.startS = s.tS;
            sumInto(m_candidate, s);
        }
    }
}

void StreamingExerciseAnalyser::sumInto(MovementSums& m, const Settled& s) const {
    if (m.newest) applySample(m, *m.newest, s.tS - m.newest->tS);
    m.newest = s;
}

void StreamingExerciseAnalyser::applySample(MovementSums& m, const Settled& s, double dt) const {
    if (!s.valid) return;
    include(m.joints, s.robust);
    const double disp = s.displacementM;
    m.maxDisplacementM = std::max(m.maxDisplacementM, disp);
    m.total += dt;
    if (disp > m_compensation.alertDisplacementM) {
        m.aboveAlert += dt;
        if (!m.anyAlert) m.alertStart = s.tS;
        m.alertEnd = s.tS;
        m.anyAlert = true;
    }
    if (disp > m_compensation.cautionDisplacementM) {
        m.aboveCaution += dt;
        if (!m.anyCaution) m.cautionStart = s.tS;
        m.cautionEnd = s.tS;
        m.anyCaution = true;
    }
}

void StreamingExerciseAnalyser::closeMovement(MovementSums& m) {
    if (!(m.movement.endS - m.movement.startS >= m_segmentation.minDurationS)) return;
    emitMovement(m, m_result);
}

void StreamingExerciseAnalyser::emitMovement(MovementSums& m, ExerciseResult& into) const {
    if (m.newest) applySample(m, *m.newest, 0.0);  // a movement's last sample has no duration
    m.newest.reset();
    finalize(m.joints);
    const std::size_t index = into.movements.size();
    const double total = m.total;
    if (total > 0.0) {
        if (m.anyAlert && m.aboveAlert / total > m_compensation.alertFraction) {
            into.compensationEvents.push_back({index, m.alertStart, m.alertEnd, m.maxDisplacementM,
                                               m.aboveAlert / total, CompensationLevel::Alert});
        } else if (m.anyCaution && m.aboveCaution / total > m_compensation.cautionFraction) {
            into.compensationEvents.push_back({index, m.cautionStart, m.cautionEnd, m.maxDisplacementM,
                                               m.aboveCaution / total, CompensationLevel::Caution});
        }
    }
    MovementResult mr;
    mr.movement = m.movement;
    mr.joints = m.joints;
    mr.maxShoulderDisplacementM = m.maxDisplacementM;
    into.movements.push_back(mr);
}

void StreamingExerciseAnalyser::processEvents(const Settled& s, bool exercise) {
    if (m_eventMovements.empty()) return;
    const std::size_t i = m_trackIndex++;
    // segmentMovementsFromEvents: a movement holds the samples with
    // target_shown <= t <= target_delivered (lower_bound / upper_bound).
    while (!m_eventOpen.empty() && m_eventOpen.front().sums.movement.endS < s.tS) {
        closeEventMovement(m_eventOpen.front());
        m_eventOpen.erase(m_eventOpen.begin());
    }
    while (m_eventNext < m_eventMovements.size() && m_eventMovements[m_eventNext].shownS <= s.tS) {
        const EventMovement& em = m_eventMovements[m_eventNext++];
        if (em.deliveredS < s.tS) {  // no sample in its span
            ++m_eventDiagnostics.tooFewSamples;
            continue;
        }
        EventSums e;
        e.sums.joints = emptyRanges();
        e.sums.movement.startS = em.shownS;
        e.sums.movement.endS = em.deliveredS;
        e.sums.movement.firstIndex = i;
        e.sums.movement.peakDistanceM = -1.0;
        m_eventOpen.push_back(e);
    }
    const Eigen::Vector2d d = s.hand_xy - m_eventCenter;
    const double dist = d.norm();
    for (EventSums& e : m_eventOpen) {
        ++e.samples;
        e.sums.movement.lastIndex = i;
        if (dist > e.sums.movement.peakDistanceM) {
            e.sums.movement.peakDistanceM = dist;
            e.sums.movement.peakS = s.tS;
            e.sums.movement.directionRad = std::atan2(d.y(), d.x());
        }
        if (exercise) {
            // analyseMovements: the part before layout.startS is left out.
            if (!e.anyExercise) e.sums.movement.firstIndex = std::max(e.sums.movement.firstIndex, i);
            e.anyExercise = true;
            sumInto(e.sums, s);
        }
    }
}

void StreamingExerciseAnalyser::closeEventMovement(EventSums& e) {
    if (e.samples < 2) {  // it cannot have a range (segmentMovementsFromEvents)
        ++m_eventDiagnostics.tooFewSamples;
        return;
    }
    ++m_eventUsable;
    if (!e.anyExercise) return;  // wholly before the exercise (analyseMovements)
    emitMovement(e.sums, m_eventResult);
}

void StreamingExerciseAnalyser::noteRetained() { m_maxRetained = std::max(m_maxRetained, retainedSamples()); }

ExerciseResult StreamingExerciseAnalyser::finish() {
    if (m_finished) throw std::logic_error("StreamingExerciseAnalyser::finish: expected once, got twice");
    m_finished = true;
    if (m_keepWhole) {
        // segmentMovements' geometry without a layout: the median hand position
        // and the 90th percentile of the distance from it, over the whole
        // exercise (m_handX's first m_keptBeforeStart values precede it: they
        // are kept for the events' centre only, which is over the whole track).
        std::vector<ArmTrackPoint> kept;
        kept.swap(m_kept);
        const auto from = static_cast<std::ptrdiff_t>(m_keptBeforeStart);
        const std::size_t count = m_handX.size() - m_keptBeforeStart;
        if (count >= 3) {
            if (m_layout.center_r) {
                m_center = *m_layout.center_r;
            } else {
                m_center = {median(std::vector<double>(m_handX.begin() + from, m_handX.end())),
                            median(std::vector<double>(m_handY.begin() + from, m_handY.end()))};
            }
            double radius = 0.0;
            if (m_layout.radiusM) {
                radius = *m_layout.radiusM;
            } else {
                std::vector<double> dist(count);
                for (std::size_t i = 0; i < count; ++i) {
                    const std::size_t k = i + m_keptBeforeStart;
                    dist[i] = (Eigen::Vector3d(m_handX[k], m_handY[k], 0.0).head<2>() - m_center).norm();
                }
                radius = percentile(std::move(dist), 0.9);
            }
            m_segment = radius > 1e-3;
            m_leaveM = m_segmentation.leaveFraction * radius;
            m_backM = m_segmentation.returnFraction * radius;
        }
        // segmentMovementsFromEvents' centre without a layout: the median hand
        // position over the whole track it is given.
        if (!m_eventMovements.empty() && !m_layout.center_r && !m_handX.empty()) {
            m_eventCenter = {median(m_handX), median(m_handY)};
        }
        m_handX = {};
        m_handY = {};
        std::size_t k = 0;
        const auto replay = [&](const ArmTrackPoint& p) { feed(p, k++ < m_keptBeforeStart); };
        if (m_spill) forEachSpilled(replay);
        for (const ArmTrackPoint& p : kept) replay(p);
        m_spill.reset();
    }
    // The last valid samples' window is shifted inwards (the last
    // kRomMedianSamples valid samples, or all of them when fewer).
    settleValid(m_unsettledValid.size());
    release();
    if (m_result.totalSamples < 3) {  // segmentMovements finds none in so short a track
        m_result.movements.clear();
        m_result.compensationEvents.clear();
    }
    // The events' movements still open at the end of the track, and those
    // whose span came after its last sample (none of its samples).
    for (EventSums& e : m_eventOpen) closeEventMovement(e);
    m_eventOpen.clear();
    m_eventDiagnostics.tooFewSamples += m_eventMovements.size() - m_eventNext;
    m_eventNext = m_eventMovements.size();
    // analyseExerciseWithEvents: the events' movements when one of them has
    // samples enough, the hand path's otherwise.
    m_byEvents = m_eventUsable > 0;
    if (m_byEvents) {
        m_result.movements = std::move(m_eventResult.movements);
        m_result.compensationEvents = std::move(m_eventResult.compensationEvents);
    }
    m_eventResult = ExerciseResult();
    finalize(m_result.joints);
    ExerciseResult out = std::move(m_result);
    m_result = ExerciseResult();
    return out;
}

}  // namespace armrehab::core
