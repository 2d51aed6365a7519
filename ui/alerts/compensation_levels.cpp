// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/alerts/compensation_levels.h"

#include <QCoreApplication>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace armrehab::ui {
namespace {

bool usable(const std::optional<double>& v, double hi) { return v && std::isfinite(*v) && *v > 0.0 && *v <= hi; }

QString cm(double metres) { return QLocale().toString(metres * 100.0, 'f', 1); }

}  // namespace

EffectiveCompensationLevels effectiveCompensationLevels(const db::Patient& patient, const CompensationLevels& global) {
    EffectiveCompensationLevels out;
    out.levels = global;
    // The repository refuses impossible values; a value that is still unusable
    // (written by another program) is ignored rather than trusted.
    if (usable(patient.cautionDisplacementM, 1.0)) {
        out.levels.cautionM = *patient.cautionDisplacementM;
        out.cautionFromPatient = true;
    }
    if (usable(patient.alertDisplacementM, 1.0)) {
        out.levels.alertM = *patient.alertDisplacementM;
        out.alertFromPatient = true;
    }
    if (usable(patient.alertFraction, 1.0)) {
        out.levels.alertFraction = *patient.alertFraction;
        out.fractionFromPatient = true;
    }
    if (!(out.levels.alertM > out.levels.cautionM)) {
        out.conflict = QCoreApplication::translate(
                           "armrehab::ui::CompensationLevels",
                           "The patient's compensation levels (caution %1 cm, alert %2 cm) do not fit the "
                           "workstation's; using the workstation's caution %3 cm and alert %4 cm.")
                           .arg(cm(out.levels.cautionM), cm(out.levels.alertM), cm(global.cautionM), cm(global.alertM));
        out.levels.cautionM = global.cautionM;
        out.levels.alertM = global.alertM;
        out.cautionFromPatient = false;
        out.alertFromPatient = false;
    }
    return out;
}

CompensationMonitor::Params monitorParams(const CompensationLevels& levels, CompensationMonitor::Params base) {
    base.cautionM = levels.cautionM;
    base.alertM = levels.alertM;
    base.ruleFraction = levels.alertFraction;
    // The monitor needs hysteresis < caution; a caution of a centimetre or two
    // gets a proportionally smaller band.
    base.hysteresisM = std::min(base.hysteresisM, levels.cautionM * 0.5);
    return base;
}

}  // namespace armrehab::ui
