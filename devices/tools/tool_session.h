// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the device tools (armrehab-shimmer-emu, armrehab-robot-sim) share: the
// session they replay (a recorded folder or a simulated scenario) and the
// common start instant that keeps separate tool processes in step.

#include "core/session/session_data.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QString>

#include <functional>
#include <optional>

namespace armrehab::devices::tools {

/// The options --session DIR, --scenario FILE and --epoch-ms MS.
struct SessionOptions {
    QCommandLineOption session{QStringLiteral("session"),
                               QStringLiteral("Replay the recorded session in DIR (loops)."), QStringLiteral("DIR")};
    QCommandLineOption scenario{QStringLiteral("scenario"),
                                QStringLiteral("Simulate the virtual patient of a scenario JSON file and replay it (loops)."),
                                QStringLiteral("FILE")};
    QCommandLineOption epochMs{QStringLiteral("epoch-ms"),
                               QStringLiteral("Session time 0 is this instant (ms since 1970, UTC); give every tool "
                                              "the same value to keep them in step. Default: when the tool starts."),
                               QStringLiteral("MS")};
    void addTo(QCommandLineParser& parser) const;
};

/// The session named by --session or --scenario, std::nullopt when neither is set.
/// @throws std::runtime_error with the reader's or the simulator's message
///         (file, line and problem), or when both options are given.
std::optional<core::SessionData> loadSession(const QCommandLineParser& parser, const SessionOptions& options);

/// For --epoch-ms: the session seconds (scaled by the tool's clock speed) that
/// had elapsed when the device's clock read 0, i.e. (system time − epoch) ×
/// speed − `deviceTimeS()`, both read now, to the microsecond. Called once the
/// device runs, so that a clock started late (a UDP bind held up on a busy
/// machine, issue 11) is still on the epoch's time axis; 0 when the option is
/// not set. @throws std::runtime_error when the value is not an integer.
double epochOffsetS(const QCommandLineParser& parser, const SessionOptions& options, const std::function<double()>& deviceTimeS,
                    double speed);

}  // namespace armrehab::devices::tools
