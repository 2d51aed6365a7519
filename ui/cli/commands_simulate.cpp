// SPDX-License-Identifier: GPL-3.0-or-later
// `simulate SCENARIO.json --out SESSION_DIR [--truth TRUTH.csv] [--seed N]`:
// runs the virtual patient (core/simulation, docs/simulation.md) and writes a
// session in the contract format (../shared/spec/session-format.md) plus the
// ground truth, one row per robot sample.

#include "core/io/csv_reader.h"
#include "core/session/session_io.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"
#include "ui/cli/command.h"

#include <QCommandLineOption>
#include <QCommandLineParser>

#include <stdexcept>
#include <string>

namespace armrehab::cli {
namespace {

struct SimulateOptions {
    QCommandLineOption outOpt{QStringLiteral("out"), QStringLiteral("Session folder to write (created)."),
                              QStringLiteral("SESSION_DIR")};
    QCommandLineOption truthOpt{QStringLiteral("truth"), QStringLiteral("Ground-truth CSV to write."),
                                QStringLiteral("TRUTH.csv")};
    QCommandLineOption seedOpt{QStringLiteral("seed"), QStringLiteral("Override the scenario's seed."),
                               QStringLiteral("N")};
    OptionTable table() const {
        return {{outOpt, truthOpt, seedOpt},
                {{QStringLiteral("SCENARIO.json"), QStringLiteral("Scenario file (docs/simulation.md).")}}};
    }
};

int runSimulate(const QStringList& args, CliIo& io) {
    QCommandLineParser parser;
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    const SimulateOptions options;
    const QCommandLineOption& outOpt = options.outOpt;
    const QCommandLineOption& truthOpt = options.truthOpt;
    const QCommandLineOption& seedOpt = options.seedOpt;
    options.table().addTo(parser);
    parseOrThrow(parser, QStringLiteral("simulate"), args, 1, 1);
    if (!parser.isSet(outOpt) || parser.value(outOpt).isEmpty()) {
        throw UsageError("simulate: expected --out SESSION_DIR");
    }
    if (parser.isSet(truthOpt) && parser.value(truthOpt).isEmpty()) {
        throw UsageError("simulate: expected --truth TRUTH.csv, got an empty name");
    }
    const std::string scenarioPath = parser.positionalArguments().at(0).toStdString();
    const std::string outDir = parser.value(outOpt).toStdString();

    core::sim::Scenario scenario;
    try {
        scenario = core::sim::readScenarioFile(scenarioPath);
    } catch (const core::io::FileFormatError& e) {
        throw RunError(e.what());
    }
    if (parser.isSet(seedOpt)) {
        bool ok = false;
        const qulonglong seed = parser.value(seedOpt).toULongLong(&ok);
        if (!ok) throw UsageError("simulate: expected --seed a non-negative integer, got '" +
                                  parser.value(seedOpt).toStdString() + "'");
        scenario.seed = seed;
    }

    core::sim::SimulationOutput out;
    try {
        out = core::sim::simulate(scenario);
    } catch (const std::invalid_argument& e) {
        throw RunError(scenarioPath + ": " + e.what());
    }
    try {
        core::writeSession(outDir, out.session, {scenario.csvSignificantDigits});
        if (parser.isSet(truthOpt)) {
            core::sim::writeTruthCsv(parser.value(truthOpt).toStdString(), out.truth, scenario.csvSignificantDigits);
        }
    } catch (const std::invalid_argument& e) {
        throw RunError(scenarioPath + ": " + e.what());
    } catch (const std::runtime_error& e) {
        throw RunError(e.what());
    }
    io.out << "simulate: wrote " << QString::fromStdString(outDir) << " (" << out.session.robot.size()
           << " robot, " << out.session.armAcc.size() << " arm_acc, " << out.session.shoulderMarg.size()
           << " shoulder_marg samples over " << QString::number(out.facts.sessionEndS, 'f', 1) << " s, "
           << out.movements.size() << " movements)";
    if (parser.isSet(truthOpt)) io.out << " and " << parser.value(truthOpt);
    io.out << '\n';
    return 0;
}

}  // namespace

std::vector<Command> simulateCommands() {
    return {
        {QStringLiteral("simulate"), QStringLiteral("SCENARIO.json --out SESSION_DIR --truth TRUTH.csv [--seed N]"),
         QStringLiteral("Virtual patient: write a session and its ground truth from a scenario."), runSimulate,
         false, [] { return SimulateOptions().table(); }},
    };
}

}  // namespace armrehab::cli
