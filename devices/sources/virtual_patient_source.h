// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The virtual patient in real time: the default source when no device is
// paired, so a new user can try every screen without hardware.

#include "core/simulation/scenario.h"
#include "devices/sources/session_replay_source.h"

#include <QTimer>

#include <future>

namespace armrehab::devices {

/// Simulates a core::sim::Scenario in a worker (std::async) and then replays
/// the simulated session through SessionReplaySource (same pacing, speed,
/// pause and seek). The simulation runs once, on the first start(); later
/// starts replay the same session again. meta() is std::nullopt until the
/// simulation has finished. A simulation failure is reported with error().
class VirtualPatientSource : public SampleSource {
    Q_OBJECT
public:
    static constexpr int kPollMs = 20;  ///< how often the worker is checked, ms

    explicit VirtualPatientSource(QObject* parent = nullptr);
    explicit VirtualPatientSource(core::sim::Scenario scenario, QObject* parent = nullptr);
    /// Waits for a running simulation (std::future semantics).
    ~VirtualPatientSource() override;

    [[nodiscard]] const core::sim::Scenario& scenario() const noexcept { return m_scenario; }
    [[nodiscard]] std::optional<core::SessionMeta> meta() const override;
    void start() override;
    void stop() override;

    /// True while the worker simulates.
    [[nodiscard]] bool isSimulating() const noexcept { return m_future.valid(); }
    /// Pacing controls (speed, pause, resume, seek, position) of the replay.
    [[nodiscard]] SessionReplaySource& replay() noexcept { return m_replay; }

private:
    void onPoll();

    core::sim::Scenario m_scenario;
    SessionReplaySource m_replay;
    std::future<core::SessionData> m_future;
    bool m_startWanted = false;
    QTimer m_poll;
};

}  // namespace armrehab::devices
