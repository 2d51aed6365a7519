// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/reconstruction/session_mirror.h"

#include "core/kinematics/arm_side.h"

namespace armrehab::core {

SessionData mirroredSession(const SessionData& in) {
    SessionData out = in;
    SessionMeta& m = out.meta;
    m.side = in.meta.side == ArmSide::Left ? ArmSide::Right : ArmSide::Left;
    m.T_ee_w = mirrorTransform(in.meta.T_ee_w);
    m.R_e_acc = mirrorRotation(in.meta.R_e_acc);
    m.R_r_m_dock = mirrorRotation(in.meta.R_r_m_dock);
    m.R_r_s0_ref = mirrorRotation(in.meta.R_r_s0_ref);
    if (m.exercise) m.exercise->center_r = mirrorVector(in.meta.exercise->center_r);
    if (m.margCalibration) {
        // m' = M m in the sensor frame: h' = M h, S' = M S M, ω' axial.
        MargCalibrationInfo& c = *m.margCalibration;
        if (c.magHardIronUT) c.magHardIronUT = mirrorVector(*c.magHardIronUT);
        if (c.magSoftIron) c.magSoftIron = mirrorRotation(*c.magSoftIron);
        if (c.gyroBiasRadPerS) c.gyroBiasRadPerS = mirrorAxialVector(*c.gyroBiasRadPerS);
    }
    for (RobotSample& s : out.robot) {
        s.p_r_ee = mirrorVector(s.p_r_ee);
        s.q_r_ee = mirrorQuaternion(s.q_r_ee);
    }
    for (AccSample& s : out.armAcc) s.accMPerS2 = mirrorVector(s.accMPerS2);
    for (MargSample& s : out.shoulderMarg) {
        s.accMPerS2 = mirrorVector(s.accMPerS2);
        s.gyrRadPerS = mirrorAxialVector(s.gyrRadPerS);
        s.magUT = mirrorVector(s.magUT);
    }
    return out;
}

}  // namespace armrehab::core
