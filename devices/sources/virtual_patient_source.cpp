// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/sources/virtual_patient_source.h"

#include "core/simulation/virtual_patient.h"

#include <chrono>
#include <exception>
#include <utility>

namespace armrehab::devices {

VirtualPatientSource::VirtualPatientSource(QObject* parent)
    : VirtualPatientSource(core::sim::Scenario{}, parent) {}

VirtualPatientSource::VirtualPatientSource(core::sim::Scenario scenario, QObject* parent)
    : SampleSource(parent), m_scenario(std::move(scenario)) {
    connect(&m_replay, &SampleSource::robotSample, this, &SampleSource::robotSample);
    connect(&m_replay, &SampleSource::armAccSample, this, &SampleSource::armAccSample);
    connect(&m_replay, &SampleSource::shoulderMargSample, this, &SampleSource::shoulderMargSample);
    connect(&m_replay, &SampleSource::started, this, &SampleSource::started);
    connect(&m_replay, &SampleSource::finished, this, &SampleSource::finished);
    connect(&m_replay, &SampleSource::error, this, &SampleSource::error);
    m_poll.setInterval(kPollMs);
    connect(&m_poll, &QTimer::timeout, this, &VirtualPatientSource::onPoll);
}

VirtualPatientSource::~VirtualPatientSource() {
    m_poll.stop();
    if (m_future.valid()) m_future.wait();
}

std::optional<core::SessionMeta> VirtualPatientSource::meta() const { return m_replay.meta(); }

void VirtualPatientSource::start() {
    m_startWanted = true;
    if (m_replay.hasSession()) {
        m_replay.start();
        return;
    }
    if (!m_future.valid()) {
        // The scenario is copied into the worker so the object stays usable.
        m_future = std::async(std::launch::async,
                              [scenario = m_scenario] { return core::sim::simulate(scenario).session; });
    }
    m_poll.start();
}

void VirtualPatientSource::stop() {
    m_startWanted = false;
    m_poll.stop();
    m_replay.stop();
}

void VirtualPatientSource::onPoll() {
    if (!m_future.valid() ||
        m_future.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
        return;
    }
    m_poll.stop();
    try {
        m_replay.setSession(m_future.get());
    } catch (const std::exception& e) {
        emit error(QStringLiteral("virtual patient simulation failed: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    if (m_startWanted) m_replay.start();
}

}  // namespace armrehab::devices
