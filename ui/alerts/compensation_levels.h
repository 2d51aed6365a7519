// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The trunk-compensation levels that apply to one patient: the patient's own
// (db::Patient, nullable per level) where set, the workstation's setting
// (ui/settings/app_settings.h) for the rest. clinical-reference.md:
// "Recommended default for the app (all configurable per patient)": alert
// above 10 cm for more than 20 % of a movement [S22], a lower caution tier
// (e.g. 5 cm) set by the therapist and not evidence-based for stroke.
//
// Everything that shows or decides a level for the patient in focus — the
// live monitor, the banner, the live plot's lines, the offline analysis of a
// trial, the compensation map — takes these, so they never disagree.

#include "ui/alerts/compensation_monitor.h"

#include "db/repository.h"

#include <QString>

namespace armrehab::ui {

/// One complete set of levels. Metres, fraction in (0, 1].
struct CompensationLevels {
    double cautionM = 0.05;       ///< caution tier, m
    double alertM = 0.10;         ///< alert level, m (Passon 2020)
    double alertFraction = 0.20;  ///< share of a movement above the alert level that makes it compensatory

    bool operator==(const CompensationLevels&) const = default;
};

/// The levels of a patient and where each came from.
struct EffectiveCompensationLevels {
    CompensationLevels levels;
    bool cautionFromPatient = false;
    bool alertFromPatient = false;
    bool fractionFromPatient = false;
    /// Set when the patient's levels could not be combined with the global
    /// ones (e.g. the patient's caution of 8 cm is not below a global alert
    /// changed to 7 cm since): then the global caution and alert are used
    /// together and this says why (translated, for the status bar).
    QString conflict;

    [[nodiscard]] bool anyFromPatient() const { return cautionFromPatient || alertFromPatient || fractionFromPatient; }
};

/// Combines `patient`'s levels with the workstation's `global` ones (which
/// must be valid: 0 < caution < alert, 0 < fraction ≤ 1). Each set patient
/// level replaces its global one; when the result would not have caution <
/// alert, the caution and alert are both the global ones (a patient's
/// fraction still applies) and `conflict` says so. Never throws.
EffectiveCompensationLevels effectiveCompensationLevels(const db::Patient& patient, const CompensationLevels& global);

/// The live monitor's parameters for `levels`, keeping `base`'s hysteresis
/// and minimum duration. The monitor's per-movement rule uses the alert
/// fraction for both tiers, as the offline analysis does.
CompensationMonitor::Params monitorParams(const CompensationLevels& levels, CompensationMonitor::Params base = {});

}  // namespace armrehab::ui
