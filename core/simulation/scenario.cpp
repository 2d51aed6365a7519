// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/simulation/scenario.h"

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>

namespace armrehab::core::sim {

namespace {

using io::JsonValue;

constexpr double kDeg = EIGEN_PI / 180.0;

std::string fmt(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
    return std::string(buf, r.ptr);
}

/// Rejects keys outside `allowed` (a scenario typo must not pass silently).
void onlyKeys(const JsonValue& obj, std::initializer_list<const char*> allowed) {
    for (const auto& [key, value] : obj.asObject()) {
        bool ok = false;
        for (const char* a : allowed) ok = ok || key == a;
        if (!ok) {
            std::string list;
            for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
            value.fail("expected one of {" + list + "} in " + obj.where() + ", got unknown key '" + key + "'");
        }
    }
}

/// Reads optional number `key` into `out` (unchanged if absent), checking [lo, hi].
void number(const JsonValue& obj, const char* key, double& out, double lo, double hi, double scale = 1.0) {
    const JsonValue* v = obj.find(key);
    if (v == nullptr) return;
    const double d = v->asNumber();
    if (!(d >= lo && d <= hi)) {
        v->fail("expected a value in [" + fmt(lo) + ", " + fmt(hi) + "] at " + v->where() + ", got " + fmt(d));
    }
    out = d * scale;
}

void positive(const JsonValue& obj, const char* key, double& out, double hi, double scale = 1.0) {
    const JsonValue* v = obj.find(key);
    if (v == nullptr) return;
    const double d = v->asNumber();
    if (!(d > 0.0 && d <= hi)) {
        v->fail("expected a value in (0, " + fmt(hi) + "] at " + v->where() + ", got " + fmt(d));
    }
    out = d * scale;
}

void integer(const JsonValue& obj, const char* key, int& out, long long lo, long long hi) {
    if (const JsonValue* v = obj.find(key)) out = static_cast<int>(v->asInteger(lo, hi));
}

void vector3(const JsonValue& obj, const char* key, Eigen::Vector3d& out, double limit, double scale = 1.0) {
    const JsonValue* v = obj.find(key);
    if (v == nullptr) return;
    if (!v->isArray()) v->failExpected("an array of 3 numbers");
    if (v->size() != 3) v->fail("expected 3 numbers at " + v->where() + ", got " + std::to_string(v->size()));
    for (std::size_t i = 0; i < 3; ++i) {
        const JsonValue& e = v->at(i);
        const double d = e.asNumber();
        if (!(std::abs(d) <= limit)) {
            e.fail("expected |value| <= " + fmt(limit) + " at " + e.where() + ", got " + fmt(d));
        }
        out[static_cast<Eigen::Index>(i)] = d * scale;
    }
}

void rpy(const JsonValue& obj, const char* key, Eigen::Matrix3d& out) {
    if (!obj.contains(key)) return;
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    vector3(obj, key, a, 360.0, kDeg);
    out = rotationFromRollPitchYaw(a.x(), a.y(), a.z());
}

void timing(const JsonValue& obj, StreamTiming& t) {
    positive(obj, "rate_hz", t.rateHz, 2000.0);
    if (t.rateHz <= 1.0) obj.at("rate_hz").fail("expected a rate above 1 Hz at " + obj.at("rate_hz").where());
    number(obj, "jitter_s", t.jitterS, 0.0, 0.1);
    number(obj, "drop_probability", t.dropProbability, 0.0, 0.5);
    integer(obj, "random_gaps", t.randomGaps, 0, 1000);
    positive(obj, "random_gap_duration_s", t.randomGapDurationS, 60.0);
    if (const JsonValue* gaps = obj.find("gaps")) {
        for (const JsonValue& g : gaps->asArray()) {
            onlyKeys(g, {"t_start", "duration_s"});
            TimeInterval iv;
            iv.tStartS = g.at("t_start").asNumber();
            double d = 0.0;
            positive(g, "duration_s", d, 3600.0);
            if (!g.contains("duration_s")) (void)g.at("duration_s");
            iv.tEndS = iv.tStartS + d;
            t.gaps.push_back(iv);
        }
    }
}

constexpr std::initializer_list<const char*> kTimingKeys = {"rate_hz", "jitter_s", "drop_probability", "gaps",
                                                            "random_gaps", "random_gap_duration_s"};

std::vector<const char*> withTiming(std::initializer_list<const char*> extra) {
    std::vector<const char*> keys(kTimingKeys);
    keys.insert(keys.end(), extra.begin(), extra.end());
    return keys;
}

void onlyKeys(const JsonValue& obj, const std::vector<const char*>& allowed) {
    for (const auto& [key, value] : obj.asObject()) {
        bool ok = false;
        for (const char* a : allowed) ok = ok || key == a;
        if (!ok) {
            std::string list;
            for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
            value.fail("expected one of {" + list + "} in " + obj.where() + ", got unknown key '" + key + "'");
        }
    }
}

}  // namespace

Eigen::Matrix3d rotationFromRollPitchYaw(double rollRad, double pitchRad, double yawRad) {
    return (Eigen::AngleAxisd(yawRad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitchRad, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(rollRad, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

Scenario parseScenario(const JsonValue& doc) {
    Scenario s;
    onlyKeys(doc, {"name", "description", "seed", "subject", "setup", "timeline", "exercise", "trunk", "earth_field",
                   "dock_field_distortion", "magnetic_disturbances", "robot", "arm_acc", "shoulder_marg", "csv_significant_digits"});
    if (const JsonValue* n = doc.find("name")) s.name = n->asString();
    if (const JsonValue* d = doc.find("description")) (void)d->asString();
    if (const JsonValue* v = doc.find("seed")) s.seed = static_cast<std::uint64_t>(v->asInteger(0, (1LL << 53)));
    integer(doc, "csv_significant_digits", s.csvSignificantDigits, 6, 17);

    if (const JsonValue* subj = doc.find("subject")) {
        onlyKeys(*subj, {"upper_arm_length_m", "forearm_length_m", "side"});
        number(*subj, "upper_arm_length_m", s.upperArmLengthM, 0.16, 0.59);
        number(*subj, "forearm_length_m", s.forearmLengthM, 0.13, 0.49);
        if (const JsonValue* side = subj->find("side")) {
            const auto parsed = armSideFromString(side->asString());
            if (!parsed) side->fail("expected \"right\" or \"left\" at " + side->where() + ", got \"" + side->asString() + "\"");
            s.side = *parsed;
        }
    }
    if (const JsonValue* setup = doc.find("setup")) {
        onlyKeys(*setup, {"patient_yaw_deg", "reference_abduction_deg", "reference_flexion_deg", "reference_handle_r",
                          "handle_yaw_ref_deg", "p_ee_w_m", "handle_tilt_sigma_deg", "posture_sigma_deg",
                          "reference_q_deg", "reference_release_s"});
        if (const JsonValue* q = setup->find("reference_q_deg")) {
            if (!q->isArray() || q->size() != 5) q->failExpected("an array of 5 joint angles (deg)");
            for (std::size_t i = 0; i < 5; ++i) {
                const double d = q->at(i).asNumber();
                if (!(std::abs(d) <= 80.0)) q->at(i).fail("expected |angle| <= 80 deg at " + q->at(i).where() + ", got " + fmt(d));
                s.referenceQRad[static_cast<Eigen::Index>(i)] = d * kDeg;
            }
        }
        positive(*setup, "reference_release_s", s.referenceReleaseS, 30.0);
        positive(*setup, "handle_tilt_sigma_deg", s.handleTiltSigmaRad, 90.0, kDeg);
        positive(*setup, "posture_sigma_deg", s.postureSigmaRad, 360.0, kDeg);
        number(*setup, "patient_yaw_deg", s.patientYawRad, -180.0, 180.0, kDeg);
        number(*setup, "reference_abduction_deg", s.referenceAbductionRad, -30.0, 30.0, kDeg);
        number(*setup, "reference_flexion_deg", s.referenceFlexionRad, -30.0, 30.0, kDeg);
        vector3(*setup, "reference_handle_r", s.referenceHandle_r, 3.0);
        number(*setup, "handle_yaw_ref_deg", s.handleYawRefRad, -180.0, 180.0, kDeg);
        vector3(*setup, "p_ee_w_m", s.p_ee_w, 0.3);
    }
    if (const JsonValue* tl = doc.find("timeline")) {
        onlyKeys(*tl, {"mag_rotation_s", "dock_s", "carry_s", "settle_s", "reference_s"});
        number(*tl, "mag_rotation_s", s.timeline.magRotationS, 0.0, 600.0);
        if (s.timeline.magRotationS > 0.0 && s.timeline.magRotationS < 8.0) {
            tl->at("mag_rotation_s").fail("expected 0 (none) or at least 8 s at " + tl->at("mag_rotation_s").where() +
                                          ", got " + fmt(s.timeline.magRotationS));
        }
        positive(*tl, "dock_s", s.timeline.dockS, 600.0);
        positive(*tl, "carry_s", s.timeline.carryS, 600.0);
        positive(*tl, "settle_s", s.timeline.settleS, 600.0);
        positive(*tl, "reference_s", s.timeline.referenceS, 600.0);
    }
    if (const JsonValue* ex = doc.find("exercise")) {
        ExerciseParams& e = s.exercise;
        onlyKeys(*ex, {"center_r", "radius_m", "targets", "movements", "first_target_deg", "order", "target_order", "out_s", "back_s",
                       "hold_target_s", "hold_center_s", "duration_variation", "approach_s", "tail_s"});
        vector3(*ex, "center_r", e.center_r, 3.0);
        positive(*ex, "radius_m", e.radiusM, 0.5);
        integer(*ex, "targets", e.targets, 1, 360);
        integer(*ex, "movements", e.movements, 1, 10000);
        number(*ex, "first_target_deg", e.firstTargetRad, -360.0, 360.0, kDeg);
        if (const JsonValue* o = ex->find("order")) {
            if (o->asString() == "random") {
                e.randomOrder = true;
            } else if (o->asString() == "sequential") {
                e.randomOrder = false;
            } else {
                o->fail("expected \"sequential\" or \"random\" at " + o->where() + ", got \"" + o->asString() + "\"");
            }
        }
        if (const JsonValue* to = ex->find("target_order")) {
            if (!to->isArray()) to->failExpected("an array of target indices");
            if (to->size() == 0) to->fail("expected at least one target index at " + to->where() + ", got an empty array");
            e.targetOrder.clear();
            for (const JsonValue& k : to->asArray()) {
                e.targetOrder.push_back(static_cast<int>(k.asInteger(0, e.targets - 1)));
            }
        }
        positive(*ex, "out_s", e.outS, 60.0);
        positive(*ex, "back_s", e.backS, 60.0);
        number(*ex, "hold_target_s", e.holdTargetS, 0.0, 60.0);
        number(*ex, "hold_center_s", e.holdCenterS, 0.0, 60.0);
        number(*ex, "duration_variation", e.durationVariation, 0.0, 0.5);
        positive(*ex, "approach_s", e.approachS, 60.0);
        number(*ex, "tail_s", e.tailS, 0.0, 600.0);
    }
    if (const JsonValue* tr = doc.find("trunk")) {
        onlyKeys(*tr, {"translation_peak_m", "lean_peak_deg", "twist_peak_deg"});
        number(*tr, "translation_peak_m", s.trunk.translationPeakM, 0.0, 0.3);
        number(*tr, "lean_peak_deg", s.trunk.leanPeakRad, 0.0, 45.0, kDeg);
        number(*tr, "twist_peak_deg", s.trunk.twistPeakRad, 0.0, 45.0, kDeg);
    }
    if (const JsonValue* ef = doc.find("earth_field")) {
        onlyKeys(*ef, {"magnitude_uT", "inclination_deg", "yaw_robot_to_enu_deg"});
        positive(*ef, "magnitude_uT", s.earth.magnitudeUT, 200.0);
        number(*ef, "inclination_deg", s.earth.inclinationRad, -90.0, 90.0, kDeg);
        number(*ef, "yaw_robot_to_enu_deg", s.earth.yawRobotToEnuRad, -360.0, 360.0, kDeg);
    }
    if (const JsonValue* dd = doc.find("dock_field_distortion")) {
        onlyKeys(*dd, {"magnitude_uT", "direction_r", "extent_m"});
        number(*dd, "magnitude_uT", s.dockDistortion.magnitudeUT, 0.0, 500.0);
        vector3(*dd, "direction_r", s.dockDistortion.direction_r, 1e3);
        if (!(s.dockDistortion.direction_r.norm() > 1e-9)) {
            dd->at("direction_r").fail("expected a non-zero direction at " + dd->at("direction_r").where());
        }
        positive(*dd, "extent_m", s.dockDistortion.extentM, 5.0);
    }
    if (const JsonValue* md = doc.find("magnetic_disturbances")) {
        for (const JsonValue& d : md->asArray()) {
            onlyKeys(d, {"t_start", "t_end", "ramp_s", "field_r_uT"});
            MagneticDisturbance m;
            m.window.tStartS = d.at("t_start").asNumber();
            m.window.tEndS = d.at("t_end").asNumber();
            if (!(m.window.tEndS > m.window.tStartS)) {
                d.at("t_end").fail("expected t_end > t_start at " + d.at("t_end").where());
            }
            number(d, "ramp_s", m.rampS, 0.0, 60.0);
            if (2.0 * m.rampS > m.window.durationS()) {
                d.at("ramp_s").fail("expected 2·ramp_s <= t_end - t_start at " + d.at("ramp_s").where());
            }
            (void)d.at("field_r_uT");
            vector3(d, "field_r_uT", m.field_r_UT, 1000.0);
            s.disturbances.push_back(m);
        }
    }
    if (const JsonValue* r = doc.find("robot")) {
        onlyKeys(*r, withTiming({"position_noise_m", "yaw_noise_deg"}));
        timing(*r, s.robot.timing);
        number(*r, "position_noise_m", s.robot.positionNoiseM, 0.0, 0.01);
        number(*r, "yaw_noise_deg", s.robot.yawNoiseRad, 0.0, 5.0, kDeg);
    }
    if (const JsonValue* a = doc.find("arm_acc")) {
        ArmAccParams& p = s.armAcc;
        onlyKeys(*a, withTiming({"noise_mps2", "bias_mps2", "R_e_acc_rpy_deg", "mounting_error_deg",
                                 "mounting_error_axis", "position_e_m", "wobble_angle_deg", "wobble_translation_m",
                                 "wobble_frequency_hz"}));
        timing(*a, p.timing);
        number(*a, "noise_mps2", p.noiseMPerS2, 0.0, 5.0);
        vector3(*a, "bias_mps2", p.biasMPerS2, 5.0);
        rpy(*a, "R_e_acc_rpy_deg", p.R_e_acc);
        number(*a, "mounting_error_deg", p.mountingErrorRad, 0.0, 30.0, kDeg);
        vector3(*a, "mounting_error_axis", p.mountingErrorAxis, 1e3);
        vector3(*a, "position_e_m", p.p_e_acc, 0.6);
        number(*a, "wobble_angle_deg", p.wobbleAngleRad, 0.0, 10.0, kDeg);
        number(*a, "wobble_translation_m", p.wobbleTranslationM, 0.0, 0.02);
        positive(*a, "wobble_frequency_hz", p.wobbleFrequencyHz, 30.0);
    }
    if (const JsonValue* m = doc.find("shoulder_marg")) {
        MargParams& p = s.marg;
        onlyKeys(*m, withTiming({"acc_noise_mps2", "acc_bias_mps2", "gyr_noise_radps", "gyr_bias_radps",
                                 "gyr_bias_walk", "mag_noise_uT", "mag_bias_uT", "mag_soft_iron", "write_calibration", "mounting_rpy_deg", "offset_m",
                                 "dock_position_r", "dock_rpy_deg"}));
        timing(*m, p.timing);
        number(*m, "acc_noise_mps2", p.accNoiseMPerS2, 0.0, 5.0);
        vector3(*m, "acc_bias_mps2", p.accBiasMPerS2, 5.0);
        number(*m, "gyr_noise_radps", p.gyrNoiseRadPerS, 0.0, 1.0);
        vector3(*m, "gyr_bias_radps", p.gyrBiasRadPerS, 1.0);
        number(*m, "gyr_bias_walk", p.gyrBiasWalkRadPerSSqrtS, 0.0, 0.1);
        number(*m, "mag_noise_uT", p.magNoiseUT, 0.0, 50.0);
        vector3(*m, "mag_bias_uT", p.magBiasUT, 500.0);
        if (const JsonValue* w = m->find("mag_soft_iron")) {
            if (!w->isArray() || w->size() != 3) w->failExpected("3 rows of 3 numbers");
            for (std::size_t r = 0; r < 3; ++r) {
                const JsonValue& row = w->at(r);
                if (!row.isArray() || row.size() != 3) row.failExpected("a row of 3 numbers");
                for (std::size_t c = 0; c < 3; ++c) {
                    p.magSoftIronDistortion(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = row.at(c).asNumber();
                }
            }
            const double det = p.magSoftIronDistortion.determinant();
            if (!(det > 0.2 && det < 5.0)) w->fail("expected a soft-iron matrix with det in (0.2, 5) at " + w->where() + ", got " + fmt(det));
        }
        if (const JsonValue* w = m->find("write_calibration")) p.writeCalibration = w->asBool();
        rpy(*m, "mounting_rpy_deg", p.R_P_m);
        vector3(*m, "offset_m", p.offsetP, 0.2);
        vector3(*m, "dock_position_r", p.dockPosition_r, 3.0);
        rpy(*m, "dock_rpy_deg", p.R_r_m_dock);
    }
    return s;
}

Scenario readScenarioFile(const std::filesystem::path& file) { return parseScenario(io::readJsonFile(file)); }

}  // namespace armrehab::core::sim
