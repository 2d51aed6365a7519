// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Subcommands of `armrehab-cli`. Each command group lives in its own
// commands_*.cpp and registers itself in cli_app.cpp's table.
//
// Exit codes (docs/cli.md): 0 success, 1 bad input or runtime failure (the
// message names the file, line and problem), 2 bad usage (unknown command or
// option, missing argument).

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QList>
#include <QPair>
#include <QStringList>
#include <QTextStream>

#include <functional>
#include <span>
#include <stdexcept>

namespace armrehab::cli {

/// Wrong usage: unknown option, missing or extra argument. Exit code 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Bad input data or a failure while running. Exit code 1.
class RunError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Output streams of one invocation (stdout, stderr).
struct CliIo {
    QTextStream& out;
    QTextStream& err;
};

/// One positional argument of a command (its place in the option table).
struct PositionalArgument {
    QString name;         ///< e.g. "SESSION_DIR"; "DIR..." for one or more
    QString description;  ///< one sentence for --help and the man page
    /// Fixed values offered by shell completion (e.g. {"bash"}); empty: files.
    QStringList choices = {};
};

/// The options and positional arguments of one command: the single table that
/// the command's run() parses with and that --help, `completion bash` and the
/// man page are generated from (docs/cli.md, /work/notes/h11b-api.md).
struct OptionTable {
    QList<QCommandLineOption> options;
    QList<PositionalArgument> positionals = {};
    /// Fixed values of an option, by the option's first name (e.g. "filter" ->
    /// {"default", "madgwick"}): completed by the shell and listed in --help.
    QList<QPair<QString, QStringList>> choices = {};

    /// Adds every option and positional argument to `parser` (call once per parser).
    void addTo(QCommandLineParser& parser) const;
    /// The fixed values of option `name` (empty when free).
    QStringList choicesOf(const QString& name) const;
};

struct Command {
    QString name;      ///< e.g. "reconstruct", or "db init" for a two-word command
    QString synopsis;  ///< arguments, e.g. "SESSION_DIR --out FILE.csv"
    QString summary;   ///< one line for `--help`
    /// Runs the command on its own arguments (without the command words).
    /// Throws UsageError or RunError; returns the exit code otherwise.
    std::function<int(const QStringList& args, CliIo& io)> run;
    /// The command paints (fonts, QPdfWriter): it runs under a QGuiApplication on
    /// the offscreen platform unless QT_QPA_PLATFORM says otherwise. Other
    /// commands run under a QCoreApplication and never open a display.
    bool needsGui = false;
    /// The command's option table (see OptionTable). Empty function: a command
    /// not yet converted; its --help shows the synopsis and summary only.
    std::function<OptionTable()> options = {};
    /// Optional longer text for --help and the man page, after the summary
    /// (plain sentences; "\n\n" separates paragraphs; wrapped to 80 columns).
    QString description = {};
};

/// Parses `args` with `parser` (which must already hold the command's options
/// and positional arguments) and checks the number of positional arguments.
/// @throws UsageError with Qt's message for unknown options or a wrong count.
void parseOrThrow(QCommandLineParser& parser, const QString& commandName, const QStringList& args,
                  qsizetype minPositional, qsizetype maxPositional);

// Command groups, one file each (commands_<group>.cpp):
std::vector<Command> infoCommands();         ///< info, devices
std::vector<Command> orientCommands();       ///< orient
std::vector<Command> simulateCommands();     ///< simulate
std::vector<Command> reconstructCommands();  ///< reconstruct, rom
std::vector<Command> deviceCommands();       ///< shimmer-decode, ...
std::vector<Command> exportCommands();       ///< export (research formats)
std::vector<Command> reportCommands();       ///< report (printed progress report, PDF)
std::vector<Command> dbCommands();           ///< db init|migrate|backup|check|import-session|export-patient

}  // namespace armrehab::cli
