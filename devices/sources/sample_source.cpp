// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/sources/sample_source.h"

namespace armrehab::devices {

SampleSource::SampleSource(QObject* parent) : QObject(parent) {
    // Registration makes the types usable in queued (cross-thread) connections.
    qRegisterMetaType<armrehab::core::RobotSample>();
    qRegisterMetaType<armrehab::core::AccSample>();
    qRegisterMetaType<armrehab::core::MargSample>();
}

SampleSource::~SampleSource() = default;

}  // namespace armrehab::devices
