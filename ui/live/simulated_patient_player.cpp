// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/live/simulated_patient_player.h"

#include "core/simulation/scenario.h"
#include "devices/sources/virtual_patient_source.h"

#include <QLoggingCategory>

namespace armrehab::ui {
namespace {

Q_LOGGING_CATEGORY(lcSim, "armrehab.simulation")

/// A patient who compensates moderately with the trunk, with realistic sensors.
core::sim::Scenario demoScenario() {
    core::sim::Scenario s;
    s.name = "demo";
    s.seed = 2026;
    s.trunk.translationPeakM = 0.06;
    return s;
}

}  // namespace

SimulatedPatientPlayer::SimulatedPatientPlayer(QObject* parent) : QObject(parent) {
    m_source = new devices::VirtualPatientSource(demoScenario(), this);
    // The replay's position is the session clock of its samples (it restarts at each loop).
    m_feed = new LiveFeed(*m_source, [this] { return m_source->replay().positionS(); }, this);
    connect(m_feed, &LiveFeed::frameReady, this, &SimulatedPatientPlayer::frameReady);
    connect(m_source, &devices::SampleSource::started, this, &SimulatedPatientPlayer::onStarted);
    // Loop: the replay always starts again from the first sample.
    connect(m_source, &devices::SampleSource::finished, m_source, &devices::SampleSource::start,
            Qt::QueuedConnection);
    connect(m_source, &devices::SampleSource::error, this, [this](const QString& message) {
        qCCritical(lcSim) << "virtual patient:" << message;
        emit statusChanged(tr("Simulated patient unavailable: %1").arg(message));
        m_pace.stop();
        m_feed->end();
    });
    m_pace.setInterval(20);
    connect(&m_pace, &QTimer::timeout, this, &SimulatedPatientPlayer::pace);
}

SimulatedPatientPlayer::~SimulatedPatientPlayer() = default;

const core::sim::Scenario& SimulatedPatientPlayer::scenario() const { return m_source->scenario(); }

void SimulatedPatientPlayer::setSpeed(double factor) {
    m_speed = factor > 0.0 ? factor : 1.0;
    if (m_haveMeta && m_source->replay().positionS() >= m_calibrationEndS) m_source->replay().setSpeed(m_speed);
}

void SimulatedPatientPlayer::start() {
    if (m_pace.isActive()) return;
    emit statusChanged(tr("Simulated patient: preparing…"));
    m_source->start();
    m_pace.start();
}

void SimulatedPatientPlayer::stop() {
    m_pace.stop();
    m_source->stop();
    m_feed->end();
}

void SimulatedPatientPlayer::onStarted() {
    const std::optional<core::SessionMeta> meta = m_source->meta();
    if (!meta) return;
    m_haveMeta = true;
    m_feed->begin(*meta);  // a new reconstruction at every loop of the replay
    m_calibrationEndS = meta->referencePose.tEndS + 0.5;
    m_source->replay().setSpeed(kCalibrationSpeed);
}

void SimulatedPatientPlayer::pace() {
    if (m_haveMeta && m_source->replay().positionS() >= m_calibrationEndS) m_source->replay().setSpeed(m_speed);
}

}  // namespace armrehab::ui
