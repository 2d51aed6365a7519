// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/cli/cli_app.h"

#include "core/version.h"
#include "ui/app_environment.h"
#include "ui/cli/command.h"

#include <QCoreApplication>
#include <QGuiApplication>

#include <cstdio>
#include <exception>
#include <memory>

namespace armrehab::cli {
namespace {

std::vector<Command> allCommands() {
    std::vector<Command> commands;
    for (auto group : {infoCommands, orientCommands, simulateCommands, reconstructCommands,
                       deviceCommands, exportCommands, reportCommands, dbCommands}) {
        auto some = group();
        commands.insert(commands.end(), some.begin(), some.end());
    }
    return commands;
}

void printHelp(QTextStream& out, const std::vector<Command>& commands) {
    out << "Usage: armrehab-cli COMMAND [ARGS...]\n"
           "       armrehab-cli --help | --version\n\n"
           "Batch tools of ArmRehab: reconstruct and analyse recorded sessions, simulate\n"
           "patients, manage the clinic database.\n\nCommands:\n";
    qsizetype width = 0;
    for (const Command& c : commands) width = std::max(width, c.name.size() + 1 + c.synopsis.size());
    for (const Command& c : commands) {
        const QString head = c.synopsis.isEmpty() ? c.name : c.name + QLatin1Char(' ') + c.synopsis;
        out << "  " << head.leftJustified(width + 2) << c.summary << '\n';
    }
    out << "\nRun 'armrehab-cli COMMAND --help' for the options of one command.\n"
           "Exit codes: 0 success, 1 bad input or failure, 2 bad usage.\n";
}

/// Finds the longest command name matching the first words of `args`.
const Command* findCommand(const std::vector<Command>& commands, const QStringList& args, qsizetype& words) {
    const Command* best = nullptr;
    words = 0;
    for (const Command& c : commands) {
        const QStringList parts = c.name.split(QLatin1Char(' '));
        if (parts.size() > args.size() || parts.size() <= words) continue;
        if (args.mid(0, parts.size()) == parts) {
            best = &c;
            words = parts.size();
        }
    }
    return best;
}

}  // namespace

void parseOrThrow(QCommandLineParser& parser, const QString& commandName, const QStringList& args,
                  qsizetype minPositional, qsizetype maxPositional) {
    // QCommandLineParser expects the program name first.
    QStringList full{QStringLiteral("armrehab-cli ") + commandName};
    full.append(args);
    if (!parser.parse(full)) {
        throw UsageError(QStringLiteral("%1: %2").arg(commandName, parser.errorText()).toStdString());
    }
    const qsizetype n = parser.positionalArguments().size();
    if (n < minPositional) {
        throw UsageError(QStringLiteral("%1: expected %2 argument(s), got %3")
                             .arg(commandName)
                             .arg(minPositional)
                             .arg(n)
                             .toStdString());
    }
    if (n > maxPositional) {
        throw UsageError(QStringLiteral("%1: unexpected argument '%2'")
                             .arg(commandName, parser.positionalArguments().at(maxPositional))
                             .toStdString());
    }
}

int runCli(int argc, char** argv) {
    ui::setApplicationIdentity("armrehab");
    const std::vector<Command> commands = allCommands();
    // The application object depends on the command: look it up in argv first.
    bool gui = false;
    {
        QStringList raw;
        for (int i = 1; i < argc; ++i) raw << QString::fromLocal8Bit(argv[i]);
        qsizetype words = 0;
        if (const Command* c = findCommand(commands, raw, words)) gui = c->needsGui;
    }
    std::unique_ptr<QCoreApplication> app;
    if (gui) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
        app = std::make_unique<QGuiApplication>(argc, argv);
    } else {
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    QTextStream out(stdout);
    QTextStream err(stderr);
    CliIo io{out, err};

    const QStringList args = QCoreApplication::arguments().mid(1);
    if (args.isEmpty()) {
        printHelp(err, commands);
        return 2;
    }
    if (args.first() == QLatin1String("--help") || args.first() == QLatin1String("-h") ||
        args.first() == QLatin1String("help")) {
        printHelp(out, commands);
        return 0;
    }
    if (args.first() == QLatin1String("--version") || args.first() == QLatin1String("-v")) {
        out << "armrehab-cli " << core::versionString() << '\n';
        return 0;
    }
    qsizetype words = 0;
    const Command* command = findCommand(commands, args, words);
    if (command == nullptr) {
        err << "armrehab-cli: unknown command '" << args.first()
            << "'\nRun 'armrehab-cli --help' for the list of commands.\n";
        return 2;
    }
    const QStringList rest = args.mid(words);
    if (rest.contains(QLatin1String("--help")) || rest.contains(QLatin1String("-h"))) {
        out << "Usage: armrehab-cli " << command->name << ' ' << command->synopsis << "\n\n"
            << command->summary << '\n';
        return 0;
    }
    try {
        return command->run(rest, io);
    } catch (const UsageError& e) {
        err << "armrehab-cli " << e.what() << "\nRun 'armrehab-cli " << command->name
            << " --help' for usage.\n";
        return 2;
    } catch (const std::exception& e) {
        err << "armrehab-cli " << command->name << ": " << e.what() << '\n';
        return 1;
    }
}

}  // namespace armrehab::cli
