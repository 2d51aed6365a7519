// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/export/opensim_export.h"

#include "core/export/text_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace armrehab::core {
namespace {

constexpr double kRadToDeg = 180.0 / EIGEN_PI;

const ExportSeries& requireSeries(const std::filesystem::path& file, const ExportSession& session) {
    if (!session.series) {
        throw std::invalid_argument(file.string() + ": expected a reconstructed time series, got none (session " +
                                    session.id + " has no recording)");
    }
    return *session.series;
}

void appendFixed(std::string& out, double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    out += buf;
}


std::string sideSuffix(ArmSide side) { return side == ArmSide::Left ? "_l" : "_r"; }

void appendQuaternion(std::string& out, const Eigen::Quaterniond& qIn) {
    Eigen::Quaterniond q = qIn.normalized();
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // one of the two equal signs: w ≥ 0
    appendFixed(out, q.w(), 9);
    out += ',';
    appendFixed(out, q.x(), 9);
    out += ',';
    appendFixed(out, q.y(), 9);
    out += ',';
    appendFixed(out, q.z(), 9);
}

void appendStoHeader(std::string& out, double rateHz) {
    out += "DataRate=";
    appendFixed(out, rateHz, 6);
    out += "\nDataType=Quaternion\nversion=3\nOpenSimVersion=4.5\nendheader\n";
}

}  // namespace

const std::array<OpenSimCoordinateMap, kArmDof>& openSimCoordinateMap() {
    // Derived from Table 1's geometry (tests/core/export check it by forward
    // kinematics): q1 > 0 abducts, q2 > 0 flexes, q3 > 0 rotates externally,
    // q4 = 0 is 90° elbow flexion and q4 > 0 flexes, q5 > 0 supinates.
    // Rajagopal 2015: arm_add > 0 adducts, arm_rot > 0 rotates internally,
    // elbow_flex = 0 at full extension.
    static const std::array<OpenSimCoordinateMap, kArmDof> map{{
        {"arm_flex", kShoulderFlexion, 1.0, 0.0},
        {"arm_add", kShoulderAbduction, -1.0, 0.0},
        {"arm_rot", kShoulderRotation, -1.0, 0.0},
        {"elbow_flex", kElbowFlexion, 1.0, 90.0},
        {"pro_sup", kForearmPronation, 1.0, 0.0},
    }};
    return map;
}

std::string openSimCoordinateName(const OpenSimCoordinateMap& c, ArmSide side) {
    return std::string(c.stem) + sideSuffix(side);
}

std::array<double, kArmDof> openSimCoordinatesDeg(const JointVector& qRad) {
    std::array<double, kArmDof> out{};
    const auto& map = openSimCoordinateMap();
    for (std::size_t i = 0; i < map.size(); ++i) {
        out[i] = map[i].sign * qRad[map[i].joint] * kRadToDeg + map[i].offsetDeg;
    }
    return out;
}

Eigen::Matrix3d openSimGroundFromRobot(const ExportSeries& series) {
    // Y up = z of r; X forward = the forearm's direction in the reference
    // pose (−z of s0) made horizontal; Z = X × Y (to the right).
    const Eigen::Vector3d up(0.0, 0.0, 1.0);
    Eigen::Vector3d forward = -series.R_r_s0_ref.col(2);
    forward -= forward.dot(up) * up;
    if (forward.norm() < 1e-6) forward = Eigen::Vector3d(0.0, 1.0, 0.0);
    forward.normalize();
    Eigen::Matrix3d R_G_r;
    R_G_r.row(0) = forward.transpose();
    R_G_r.row(1) = up.transpose();
    R_G_r.row(2) = forward.cross(up).transpose();
    return R_G_r;
}

std::array<std::string, 2> openSenseSensorNames(ArmSide side) {
    return {"torso_imu", "humerus" + sideSuffix(side) + "_imu"};
}

std::array<std::string, 3> trcMarkerNames(ArmSide side) {
    const std::string p = side == ArmSide::Left ? "l_" : "r_";
    return {p + "shoulder_jc", p + "elbow_jc", p + "wrist_jc"};
}

std::size_t writeOpenSimMot(const std::filesystem::path& file, const ExportSession& session) {
    const ExportSeries& s = requireSeries(file, session);
    BufferedTextFile f(file);
    std::string& out = f.buffer();
    const auto& map = openSimCoordinateMap();
    out += file.stem().string() + "\nversion=1\nnRows=" + std::to_string(s.rows.size()) +
           "\nnColumns=" + std::to_string(map.size() + 1) + "\ninDegrees=yes\n";
    out += "Joint angles of the ArmRehab reconstruction (Bertomeu-Motos 2015, Table 1) under Rajagopal2015 "
           "coordinate names; mapping in docs/exports.md. NaN marks a sample with a sensor missing.\n";
    out += "endheader\ntime";
    for (const auto& c : map) out += '\t' + openSimCoordinateName(c, session.side);
    out += '\n';
    for (const auto& r : s.rows) {
        appendFixed(out, r.tS, 6);
        const auto deg = openSimCoordinatesDeg(r.qRad);
        for (double v : deg) {
            out += '\t';
            if (r.valid) {
                appendFixed(out, v, 6);
            } else {
                out += "NaN";
            }
        }
        out += '\n';
        f.flushIfLarge();
    }
    f.close();
    return s.rows.size();
}

std::size_t writeOpenSimSto(const std::filesystem::path& file, const ExportSession& session,
                            const std::filesystem::path& calibrationFile) {
    const ExportSeries& s = requireSeries(file, session);
    const Eigen::Matrix3d R_G_r = openSimGroundFromRobot(s);
    const Eigen::Quaterniond q_G_r(R_G_r);
    const auto names = openSenseSensorNames(session.side);
    auto header = [&](std::string& out, double rate) {
        appendStoHeader(out, rate);
        out += "time\t" + names[0] + '\t' + names[1] + '\n';
    };
    {
        BufferedTextFile f(file);
        std::string& out = f.buffer();
        header(out, s.dataRateHz);
        for (const auto& r : s.rows) {
            appendFixed(out, r.tS, 6);
            for (const Eigen::Quaterniond* q : {&r.q_r_marg, &r.q_r_armAcc}) {
                out += '\t';
                if (r.valid) {
                    appendQuaternion(out, q_G_r * *q);
                } else {
                    out += "NaN,NaN,NaN,NaN";
                }
            }
            out += '\n';
            f.flushIfLarge();
        }
        f.close();
    }
    if (!calibrationFile.empty()) {
        BufferedTextFile f(calibrationFile);
        std::string& out = f.buffer();
        header(out, s.dataRateHz);
        appendFixed(out, s.referenceTimeS, 6);
        out += '\t';
        appendQuaternion(out, q_G_r * s.q_r_marg_ref);
        out += '\t';
        appendQuaternion(out, q_G_r * s.q_r_armAcc_ref);
        out += '\n';
        f.close();
    }
    return s.rows.size();
}

std::size_t writeOpenSimTrc(const std::filesystem::path& file, const ExportSession& session) {
    const ExportSeries& s = requireSeries(file, session);
    const Eigen::Matrix3d R_G_r = openSimGroundFromRobot(s);
    const auto names = trcMarkerNames(session.side);
    BufferedTextFile f(file);
    std::string& out = f.buffer();
    std::string rate;
    appendFixed(rate, s.dataRateHz, 6);
    const std::string n = std::to_string(s.rows.size());
    out += "PathFileType\t4\t(X/Y/Z)\t" + file.filename().string() + '\n';
    out += "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n";
    out += rate + '\t' + rate + '\t' + n + '\t' + std::to_string(names.size()) + "\tmm\t" + rate + "\t1\t" + n + '\n';
    out += "Frame#\tTime";
    for (const auto& m : names) out += '\t' + m + "\t\t";
    out += "\n\t";
    for (std::size_t i = 1; i <= names.size(); ++i) {
        const std::string k = std::to_string(i);
        out += "\tX" + k + "\tY" + k + "\tZ" + k;
    }
    out += "\n\n";
    std::size_t frame = 0;
    for (const auto& r : s.rows) {
        out += std::to_string(++frame);
        out += '\t';
        appendFixed(out, r.tS, 6);
        for (const Eigen::Vector3d* p : {&r.p_shoulder_r, &r.p_elbow_r, &r.p_wrist_r}) {
            if (r.valid) {
                const Eigen::Vector3d g = 1000.0 * (R_G_r * *p);
                for (int k = 0; k < 3; ++k) {
                    out += '\t';
                    appendFixed(out, g[k], 4);
                }
            } else {
                out += "\t\t\t";
            }
        }
        out += '\n';
        f.flushIfLarge();
    }
    f.close();
    return s.rows.size();
}

}  // namespace armrehab::core
