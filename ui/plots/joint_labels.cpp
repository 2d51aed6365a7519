// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/joint_labels.h"

#include <QCoreApplication>

namespace armrehab::ui {

QString jointDisplayName(int jointIndex) {
    switch (jointIndex) {
        case 0: return QCoreApplication::translate("armrehab::ui::JointNames", "Shoulder abduction");
        case 1: return QCoreApplication::translate("armrehab::ui::JointNames", "Shoulder flexion");
        case 2: return QCoreApplication::translate("armrehab::ui::JointNames", "Shoulder rotation");
        case 3: return QCoreApplication::translate("armrehab::ui::JointNames", "Elbow flexion");
        case 4: return QCoreApplication::translate("armrehab::ui::JointNames", "Forearm pronation");
        default: return QStringLiteral("q%1").arg(jointIndex + 1);
    }
}

}  // namespace armrehab::ui
