// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/export/session_export.h"

#include "core/analysis/event_segmentation.h"
#include "core/session/session_io.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace armrehab::core {
namespace {

ExportRom romOf(const std::array<JointRange, kArmDof>& joints, bool observed) {
    ExportRom rom;
    if (!observed) return rom;
    for (std::size_t j = 0; j < static_cast<std::size_t>(kArmDof); ++j) {
        if (std::isfinite(joints[j].minRad) && std::isfinite(joints[j].maxRad)) rom[j] = joints[j];
    }
    return rom;
}

std::string levelName(CompensationLevel level) { return level == CompensationLevel::Alert ? "alert" : "caution"; }

std::optional<int> targetOf(const Movement& m, const SessionMeta& meta) {
    if (!meta.exercise || meta.exercise->targets <= 0) return std::nullopt;
    const int n = meta.exercise->targets;
    const double step = 2.0 * EIGEN_PI / n;
    double a = std::fmod(m.directionRad, 2.0 * EIGEN_PI);
    if (a < 0) a += 2.0 * EIGEN_PI;
    return static_cast<int>(std::lround(a / step)) % n;
}

ExportTrial toExportTrial(const ExerciseResult& ex, const SessionMeta& meta, int trialIndex) {
    ExportTrial t;
    t.trialIndex = trialIndex;
    const bool observed = ex.validSamples > 1;
    t.rom = romOf(ex.joints, observed);
    t.movementsDetected = static_cast<int>(ex.movements.size());
    if (observed) t.maxShoulderDisplacementM = ex.maxShoulderDisplacementM;
    t.validSamples = ex.validSamples;
    t.totalSamples = ex.totalSamples;
    for (std::size_t i = 0; i < ex.movements.size(); ++i) {
        const MovementResult& mr = ex.movements[i];
        ExportMovement m;
        m.index = static_cast<int>(i);
        m.startS = mr.movement.startS;
        m.endS = mr.movement.endS;
        m.target = targetOf(mr.movement, meta);
        if (std::isfinite(mr.maxShoulderDisplacementM)) m.maxShoulderDisplacementM = mr.maxShoulderDisplacementM;
        m.rom = romOf(mr.joints, true);
        t.movements.push_back(m);
    }
    for (const CompensationEvent& e : ex.compensationEvents) {
        ExportCompensationEvent c;
        c.startS = e.startS;
        c.endS = e.endS;
        c.peakDisplacementM = e.peakDisplacementM;
        c.movement = static_cast<int>(e.movement);
        c.level = levelName(e.level);
        t.compensationEvents.push_back(c);
        if (e.movement < t.movements.size()) {
            std::string& level = t.movements[e.movement].compensation;
            if (level != "alert") level = c.level;
        }
    }
    return t;
}

double medianInterval(const std::vector<ExportSeries::Row>& rows) {
    if (rows.size() < 2) return 0.0;
    std::vector<double> d;
    d.reserve(rows.size() - 1);
    for (std::size_t i = 1; i < rows.size(); ++i) d.push_back(rows[i].tS - rows[i - 1].tS);
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
    return d[d.size() / 2];
}

}  // namespace

ExportSeries seriesFromReconstruction(const SessionMeta& meta, const ReconstructionResult& result) {
    ExportSeries s;
    ArmModel model;
    model.upperArmLengthM = meta.upperArmLengthM;
    model.forearmLengthM = meta.forearmLengthM;
    const bool left = meta.side == ArmSide::Left;
    const Eigen::Matrix3d M = mirrorMatrix();
    // Calibration rotations are in the processing (right-arm) frame; the
    // reported shoulder orientation is in the real robot frame.
    auto local = [&](const Eigen::Matrix3d& R) { return left ? Eigen::Matrix3d(M * R * M) : R; };
    const Eigen::Matrix3d R_s0_m = local(result.calibration.R_m_s0.transpose());
    const Eigen::Matrix3d R_e_acc = result.calibration.R_e_acc;
    ArmKinematics fk;
    s.rows.reserve(result.samples.size());
    for (const ReconstructedSample& r : result.samples) {
        ExportSeries::Row row;
        row.tS = r.tS;
        row.valid = r.valid() && r.qRad.allFinite() && r.p_elbow_r.allFinite() && r.p_wrist_r.allFinite();
        if (row.valid) {
            row.qRad = r.qRad;
            row.p_shoulder_r = r.p_s_r;
            row.p_elbow_r = r.p_elbow_r;
            row.p_wrist_r = r.p_wrist_r;
            const Eigen::Matrix3d R_r_s0 = r.q_r_s0.normalized().toRotationMatrix();
            forwardKinematics(model, r.qRad, fk);
            row.q_r_marg = Eigen::Quaterniond(R_r_s0 * R_s0_m).normalized();
            row.q_r_armAcc = Eigen::Quaterniond(R_r_s0 * local(fk.T_s0_e().linear() * R_e_acc)).normalized();
        }
        s.rows.push_back(row);
    }
    s.R_r_s0_ref = meta.R_r_s0_ref;
    const JointVector qRef = meta.referenceQRad ? JointVector(*meta.referenceQRad) : JointVector::Zero();
    forwardKinematics(model, qRef, fk);
    s.q_r_marg_ref = Eigen::Quaterniond(meta.R_r_s0_ref * R_s0_m).normalized();
    s.q_r_armAcc_ref = Eigen::Quaterniond(meta.R_r_s0_ref * local(fk.T_s0_e().linear() * R_e_acc)).normalized();
    s.referenceTimeS = 0.5 * (meta.referencePose.tStartS + meta.referencePose.tEndS);
    const double dt = medianInterval(s.rows);
    s.dataRateHz = dt > 0.0 ? 1.0 / dt : 0.0;
    return s;
}

std::vector<ExportTrial> trialsFromReconstruction(const SessionMeta& meta, const ReconstructionResult& result,
                                                  const std::optional<std::vector<SessionEvent>>& events,
                                                  const CompensationParams& compensation) {
    const std::vector<ArmTrackPoint> track = toTrack(result);
    const RouletteLayout layout = rouletteLayout(meta);
    const Eigen::Vector3d p_ref = result.calibration.p_s_ref_r;
    std::vector<ExportTrial> out;

    struct Span {
        double startS = NAN;
        double endS = NAN;
        bool aborted = false;
        std::vector<SessionEvent> events;
    };
    std::map<int, Span> spans;
    if (events) {
        for (const SessionEvent& e : *events) {
            if (e.kind == SessionEventKind::CalibrationStart || e.kind == SessionEventKind::CalibrationEnd) continue;
            Span& sp = spans[e.trial];
            sp.events.push_back(e);
            if (e.kind == SessionEventKind::TrialStart && std::isnan(sp.startS)) sp.startS = e.tS;
            if (e.kind == SessionEventKind::TrialEnd) sp.endS = e.tS;
            if (e.kind == SessionEventKind::TrialAbort) {
                sp.endS = e.tS;
                sp.aborted = true;
            }
        }
        std::erase_if(spans, [](const auto& kv) { return std::isnan(kv.second.startS); });
    }
    if (spans.empty()) {
        ExportTrial t = toExportTrial(analyseExercise(track, p_ref, layout, {}, compensation), meta, 1);
        const double start = layout.startS.value_or(track.empty() ? 0.0 : track.front().tS);
        t.startS = start;
        if (!track.empty()) t.endS = track.back().tS;
        out.push_back(std::move(t));
        return out;
    }
    for (auto& [index, sp] : spans) {
        const double end = std::isnan(sp.endS) ? (track.empty() ? sp.startS : track.back().tS) : sp.endS;
        std::vector<ArmTrackPoint> part;
        for (const ArmTrackPoint& p : track) {
            if (p.tS >= sp.startS && p.tS <= end) part.push_back(p);
        }
        RouletteLayout l = layout;
        l.startS = sp.startS;
        ExportTrial t = toExportTrial(analyseExerciseWithEvents(part, p_ref, l, sp.events, {}, compensation), meta,
                                      index);
        t.startS = sp.startS;
        t.endS = end;
        t.status = sp.aborted ? "aborted" : "complete";
        out.push_back(std::move(t));
    }
    return out;
}

ExportSession exportSessionFromFolder(const std::filesystem::path& sessionDir, const std::string& id,
                                      const std::string& startedAtUtc, const ReconstructionParams& params,
                                      const CompensationParams& compensation) {
    const SessionData data = readSession(sessionDir);
    ReconstructionResult result;
    try {
        result = reconstructSession(data, params);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(sessionDir.string() + ": " + e.what());
    }
    std::optional<std::vector<SessionEvent>> events;
    if (auto ev = readSessionEvents(sessionDir)) events = std::move(ev->events);
    ExportSession s;
    s.id = id;
    s.startedAtUtc = startedAtUtc;
    s.side = data.meta.side;
    s.trials = trialsFromReconstruction(data.meta, result, events, compensation);
    s.series = seriesFromReconstruction(data.meta, result);
    return s;
}

}  // namespace armrehab::core
