// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/tools/tool_session.h"

#include "core/session/session_io.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include <filesystem>
#include <chrono>
#include <stdexcept>

namespace armrehab::devices::tools {

void SessionOptions::addTo(QCommandLineParser& parser) const {
    parser.addOption(session);
    parser.addOption(scenario);
    parser.addOption(epochMs);
}

std::optional<core::SessionData> loadSession(const QCommandLineParser& parser, const SessionOptions& options) {
    const bool haveSession = parser.isSet(options.session);
    const bool haveScenario = parser.isSet(options.scenario);
    if (haveSession && haveScenario) throw std::runtime_error("expected one of --session and --scenario, got both");
    if (haveSession) return core::readSession(std::filesystem::path(parser.value(options.session).toStdString()));
    if (haveScenario) {
        const auto scenario = core::sim::readScenarioFile(std::filesystem::path(parser.value(options.scenario).toStdString()));
        return core::sim::simulate(scenario).session;
    }
    return std::nullopt;
}

double epochOffsetS(const QCommandLineParser& parser, const SessionOptions& options, const std::function<double()>& deviceTimeS,
                    double speed) {
    if (!parser.isSet(options.epochMs)) return 0.0;
    bool ok = false;
    const qint64 epoch = parser.value(options.epochMs).toLongLong(&ok);
    if (!ok) {
        throw std::runtime_error("--epoch-ms: expected an integer (ms since 1970), got '" +
                                 parser.value(options.epochMs).toStdString() + "'");
    }
    const auto nowNs =
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
    const double deviceS = deviceTimeS();
    return static_cast<double>(nowNs - epoch * 1000000) * 1e-9 * speed - deviceS;
}

}  // namespace armrehab::devices::tools
