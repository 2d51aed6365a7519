// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Writes small session folders in the contract format
// (shared/spec/session-format.md) for the import tests.

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QString>

namespace armrehab::test {

inline const char* kContractMeta = R"({
  "format": "armrehab-session",
  "version": 1,
  "subject": { "upper_arm_length_m": 0.32, "forearm_length_m": 0.25, "side": "left" },
  "T_ee_w": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]],
  "R_e_acc": [[1,0,0],[0,1,0],[0,0,1]],
  "marg_dock": { "t_start": 0.0, "t_end": 5.0, "R_r_m": [[1,0,0],[0,1,0],[0,0,1]] },
  "reference_pose": { "t_start": 12.0, "t_end": 17.0, "R_r_s0": [[1,0,0],[0,1,0],[0,0,1]] },
  "exercise": { "kind": "roulette", "center_r": [0.0, 0.45, 0.10], "radius_m": 0.18,
                "targets": 8, "movements": 24, "start": 17.0 },
  "recorded_at": "2026-02-03T10:15:00Z",
  "an_extra_key": { "ignored": true }
})";

/// The shape `armrehab-cli rom` prints (ui/cli/commands_reconstruct.cpp).
inline const char* kRomJson = R"({
  "format": "armrehab-rom",
  "version": 1,
  "units": { "angles": "rad", "lengths": "m", "times": "s" },
  "joints": {
    "q1": { "min": -0.10, "max": 0.90, "range": 1.00 },
    "q2": { "min": 0.05, "max": 1.25, "range": 1.20 },
    "q3": { "min": -0.30, "max": 0.20, "range": 0.50 },
    "q4": { "min": 0.20, "max": 1.60, "range": 1.40 },
    "q5": { "min": -0.40, "max": 0.40, "range": 0.80 }
  },
  "movements": 24,
  "max_shoulder_displacement": 0.123,
  "compensation_events": [
    { "start": 20.5, "end": 22.0, "peak_displacement": 0.123, "movement": 2, "level": "alert", "fraction_above": 0.4 },
    { "start": 40.0, "end": 40.75, "peak_displacement": 0.105, "movement": 9, "level": "alert", "fraction_above": 0.3 }
  ],
  "per_movement": [
    { "index": 1, "start": 17.0, "end": 19.1, "direction": 0.0, "max_shoulder_displacement": 0.03,
      "joints": { "q1": { "min": 0.0, "max": 0.5, "range": 0.5 }, "q2": { "min": null, "max": null, "range": null } } },
    { "index": 2, "start": 19.1, "end": 22.4, "direction": 0.785, "max_shoulder_displacement": 0.123,
      "joints": { "q4": { "min": 0.3, "max": 1.5, "range": 1.2 } } }
  ],
  "quality": { "samples": 1000, "valid_samples": 990, "acc_mounting_correction": 0.01 }
})";

inline bool writeFile(const QString& path, const QByteArray& text) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return false;
    return f.write(text) == text.size();
}

/// A session folder with the contract's meta.json, tiny streams and
/// (optionally) a rom.json.
inline bool makeSessionFolder(const QString& dir, const QByteArray& meta = kContractMeta,
                              const QByteArray& rom = kRomJson) {
    if (!QDir().mkpath(dir)) return false;
    bool ok = writeFile(dir + "/meta.json", meta);
    ok = ok && writeFile(dir + "/robot.csv", "t,px,py,pz,qw,qx,qy,qz\n0.0,0,0.4,0.1,1,0,0,0\n");
    ok = ok && writeFile(dir + "/arm_acc.csv", "t,ax,ay,az\n0.0,0,0,9.81\n");
    ok = ok && writeFile(dir + "/shoulder_marg.csv", "t,ax,ay,az,gx,gy,gz,mx,my,mz\n0.0,0,0,9.81,0,0,0,20,0,-40\n");
    if (!rom.isEmpty()) ok = ok && writeFile(dir + "/rom.json", rom);
    return ok;
}

}  // namespace armrehab::test
