// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-cli answers like git: help for every group and command (the list
// comes from docs/cli.md and from the top-level help), 80 columns, a final
// newline, the exit codes docs/cli.md states, bash completion run by a real
// bash, and the man page rendered by groff/man without warnings.
#include "cli_runner.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTextStream>

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using armrehab::test::CliResult;
using armrehab::test::runCli;

namespace {

std::string show(const CliResult& r) {
    return (QStringLiteral("exit %1\n").arg(r.exitCode) + r.out + QStringLiteral("\n--- stderr:\n") + r.err)
        .toStdString();
}

QString docsCli() {
    QFile f(QStringLiteral(ARMREHAB_SOURCE_DIR "/docs/cli.md"));
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QString::fromUtf8(f.readAll());
}

/// The commands of docs/cli.md's table: "`db init\|migrate`" gives "db init"
/// and "db migrate"; the first word otherwise (or two for a group).
QStringList documentedCommands() {
    QStringList names;
    const QRegularExpression row(QStringLiteral("^\\| `([^`]+)` \\|"), QRegularExpression::MultilineOption);
    auto it = row.globalMatch(docsCli());
    while (it.hasNext()) {
        const QString cell = it.next().captured(1);
        const QStringList words = cell.split(QLatin1Char(' '));
        if (words.size() >= 2 && words[1].contains(QLatin1String("\\|"))) {
            for (const QString& sub : words[1].split(QStringLiteral("\\|"))) names << words[0] + QLatin1Char(' ') + sub;
        } else if (words.size() >= 2 && QRegularExpression(QStringLiteral("^[a-z][a-z-]*$")).match(words[1]).hasMatch() &&
                   words[0] == QLatin1String("db")) {
            names << words[0] + QLatin1Char(' ') + words[1];
        } else {
            names << words[0];
        }
    }
    return names;
}

/// The commands the top-level help lists: entry lines are indented by two and
/// start with the name; a word that starts several entries is a group and
/// its entries' names are two words ("db init").
QStringList listedCommands(const QString& help) {
    const QRegularExpression entry(QStringLiteral("^  ([a-z][a-z-]*)(?: ([a-z][a-z-]*))?(?: |$)"));
    QList<QPair<QString, QString>> entries;
    bool inCommands = false;
    for (const QString& line : help.split(QLatin1Char('\n'))) {
        if (line == QLatin1String("Commands:")) inCommands = true;
        if (!inCommands) continue;
        const auto m = entry.match(line);
        if (m.hasMatch()) entries.append({m.captured(1), m.captured(2)});
    }
    QStringList names;
    for (const auto& [first, second] : entries) {
        const auto sameFirst = std::count_if(entries.begin(), entries.end(), [&](const auto& e) { return e.first == first; });
        names << (sameFirst >= 2 && !second.isEmpty() ? first + QLatin1Char(' ') + second : first);
    }
    return names;
}

void expectTerminalFriendly(const QString& text, const std::string& what) {
    ASSERT_FALSE(text.isEmpty()) << what;
    EXPECT_TRUE(text.endsWith(QLatin1Char('\n'))) << what << ": expected a final newline";
    const QStringList lines = text.split(QLatin1Char('\n'));
    for (qsizetype i = 0; i < lines.size(); ++i) {
        EXPECT_LE(lines[i].size(), 80) << what << ", line " << i + 1 << " has " << lines[i].size()
                                       << " columns: '" << lines[i].toStdString() << "'";
    }
}

/// Runs bash completion for the words of a command line (the last one may be
/// partial) and returns the candidates, one per element.
QStringList complete(const QString& script, const QStringList& words, const QString& cwd = QString()) {
    QString assign;
    for (const QString& w : words) assign += QLatin1Char('\'') + w + QStringLiteral("' ");
    QProcess bash;
    if (!cwd.isEmpty()) bash.setWorkingDirectory(cwd);
    bash.start(QStringLiteral("bash"),
               {QStringLiteral("-c"), QStringLiteral("source '%1'; COMP_WORDS=(%2); COMP_CWORD=%3; _armrehab_cli; "
                                                     "printf '%s\\n' \"${COMPREPLY[@]}\"")
                                          .arg(script, assign)
                                          .arg(words.size() - 1)});
    bash.waitForFinished(30000);
    return QString::fromUtf8(bash.readAllStandardOutput()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

}  // namespace

TEST(CliHelp, every_documented_and_every_listed_command_answers_help_within_80_columns) {
    const QStringList documented = documentedCommands();
    ASSERT_GE(documented.size(), 12) << "docs/cli.md's command table was not found";
    const CliResult top = runCli({"--help"});
    ASSERT_EQ(top.exitCode, 0) << show(top);
    expectTerminalFriendly(top.out, "armrehab-cli --help");
    const QStringList listed = listedCommands(top.out);
    for (const QString& d : documented) {
        EXPECT_TRUE(listed.contains(d)) << "docs/cli.md documents '" << d.toStdString()
                                        << "' but --help does not list it";
    }
    QStringList all = listed;
    for (const QString& d : documented) {
        if (!all.contains(d)) all << d;
    }
    for (const QString& name : all) {
        QStringList args = name.split(QLatin1Char(' '));
        args << QStringLiteral("--help");
        const CliResult r = runCli(args);
        const std::string what = "armrehab-cli " + name.toStdString() + " --help";
        ASSERT_EQ(r.exitCode, 0) << what << "\n" << show(r);
        EXPECT_TRUE(r.err.isEmpty()) << what << "\n" << show(r);
        EXPECT_TRUE(r.out.startsWith(QStringLiteral("Usage: armrehab-cli ") + name)) << what << "\n" << show(r);
        expectTerminalFriendly(r.out, what);
        // -h is the same as --help; `help CMD` too.
        QStringList shortArgs = name.split(QLatin1Char(' '));
        shortArgs << QStringLiteral("-h");
        EXPECT_EQ(runCli(shortArgs).out, r.out) << what;
    }
}

TEST(CliHelp, the_converted_commands_print_their_options_from_the_table) {
    const CliResult orient = runCli({"orient", "--help"});
    ASSERT_EQ(orient.exitCode, 0) << show(orient);
    EXPECT_TRUE(orient.out.contains("\n  --filter NAME\n      Orientation filter. One of: madgwick, default.\n"))
        << show(orient);
    EXPECT_TRUE(orient.out.contains("\nArguments:\n  IMU.csv\n")) << show(orient);
    const CliResult erase = runCli({"help", "db", "erase-patient"});
    ASSERT_EQ(erase.exitCode, 0) << show(erase);
    for (const char* option : {"--user NAME", "--keep-recordings", "--yes", "--database FILE", "--pg CONNINFO"}) {
        EXPECT_TRUE(erase.out.contains(QStringLiteral("\n  ") + option)) << option << "\n" << show(erase);
    }
    EXPECT_EQ(erase.out, runCli({"db", "erase-patient", "--help"}).out);
}

TEST(CliHelp, a_group_lists_its_commands_on_help_and_when_bare_with_exit_2) {
    const QStringList documented = documentedCommands();
    const CliResult help = runCli({"db", "--help"});
    ASSERT_EQ(help.exitCode, 0) << show(help);
    EXPECT_TRUE(help.out.startsWith("Usage: armrehab-cli db COMMAND")) << show(help);
    expectTerminalFriendly(help.out, "armrehab-cli db --help");
    for (const QString& d : documented) {
        if (!d.startsWith(QLatin1String("db "))) continue;
        EXPECT_TRUE(help.out.contains(QStringLiteral("\n  ") + d)) << d.toStdString() << "\n" << show(help);
    }
    EXPECT_EQ(runCli({"help", "db"}).out, help.out);

    const CliResult bare = runCli({"db"});
    EXPECT_EQ(bare.exitCode, 2) << show(bare);
    EXPECT_TRUE(bare.out.isEmpty()) << show(bare);
    EXPECT_EQ(bare.err, help.out) << "a bare group prints its commands on stderr";

    const CliResult unknown = runCli({"db", "frobnicate"});
    EXPECT_EQ(unknown.exitCode, 2) << show(unknown);
    EXPECT_TRUE(unknown.err.startsWith("armrehab-cli: unknown command 'db frobnicate'\n")) << show(unknown);
    EXPECT_TRUE(unknown.err.contains("\n  db init")) << show(unknown);
    expectTerminalFriendly(unknown.err, "armrehab-cli db frobnicate");
}

TEST(CliHelp, every_exit_code_of_the_docs_has_a_witness_and_every_message_ends_with_a_newline) {
    // docs/cli.md: "**0** success; **1** bad input ...; **2** bad usage (unknown
    // command or option, missing or extra argument)".
    std::set<int> documentedCodes;
    const QRegularExpression code(QStringLiteral("\\*\\*(\\d)\\*\\*"));
    auto it = code.globalMatch(docsCli().section(QStringLiteral("Exit codes:"), 1, 1).section(QStringLiteral("\n\n"), 0, 0));
    while (it.hasNext()) documentedCodes.insert(it.next().captured(1).toInt());
    ASSERT_EQ(documentedCodes, (std::set<int>{0, 1, 2}));

    QTemporaryDir dir;
    struct Case {
        QStringList args;
        int code;
        const char* stderrHas;
    };
    const std::vector<Case> cases = {
        {{"--version"}, 0, nullptr},
        {{"info"}, 0, nullptr},
        {{"completion", "bash"}, 0, nullptr},
        {{"orient", dir.filePath("missing.csv"), "--filter", "default", "--out", dir.filePath("o.csv")}, 1, "missing.csv"},
        {{"db", "check", "--database", dir.filePath("none.sqlite")}, 1, "no such database"},
        {{}, 2, "Usage: armrehab-cli COMMAND"},
        {{"frobnicate"}, 2, "unknown command 'frobnicate'"},
        {{"info", "--frobnicate"}, 2, "Unknown option 'frobnicate'"},
        {{"info", "extra"}, 2, "unexpected argument 'extra'"},
        {{"orient", "--filter", "default"}, 2, "expected 1 argument(s), got 0"},
        {{"completion", "zsh"}, 2, "expected the shell 'bash', got 'zsh'"},
        {{"help", "frobnicate"}, 2, "unknown command 'frobnicate'"},
        {{"db"}, 2, "Commands of 'db'"},
    };
    for (const Case& c : cases) {
        const CliResult r = runCli(c.args);
        const std::string what = "armrehab-cli " + c.args.join(' ').toStdString();
        EXPECT_EQ(r.exitCode, c.code) << what << "\n" << show(r);
        if (c.stderrHas != nullptr) {
            EXPECT_TRUE(r.err.contains(QString::fromUtf8(c.stderrHas))) << what << "\n" << show(r);
            EXPECT_TRUE(r.err.endsWith(QLatin1Char('\n'))) << what << "\n" << show(r);
        }
        if (!r.out.isEmpty()) {
            EXPECT_TRUE(r.out.endsWith(QLatin1Char('\n'))) << what << "\n" << show(r);
        }
        if (c.code == 2) {
            EXPECT_TRUE(r.out.isEmpty()) << what << ": usage errors go to stderr\n" << show(r);
        }
    }
    // Every listed command refuses an unknown option with exit 2.
    for (const QString& name : listedCommands(runCli({"--help"}).out)) {
        QStringList args = name.split(QLatin1Char(' '));
        if (name == QLatin1String("completion")) args << QStringLiteral("bash");
        args << QStringLiteral("--no-such-option");
        const CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 2) << name.toStdString() << "\n" << show(r);
        EXPECT_TRUE(r.err.endsWith(QLatin1Char('\n'))) << name.toStdString() << "\n" << show(r);
    }
}

TEST(CliHelp, bash_completion_offers_commands_subcommands_options_and_values) {
    if (QStandardPaths::findExecutable(QStringLiteral("bash")).isEmpty()) GTEST_SKIP() << "no bash";
    const CliResult r = runCli({"completion", "bash"});
    ASSERT_EQ(r.exitCode, 0) << show(r);
    QTemporaryDir dir;
    const QString script = dir.filePath(QStringLiteral("armrehab-cli.bash"));
    {
        QFile f(script);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(r.out.toUtf8());
    }
    QProcess syntax;
    syntax.start(QStringLiteral("bash"), {QStringLiteral("-n"), script});
    syntax.waitForFinished(30000);
    ASSERT_EQ(syntax.exitCode(), 0) << syntax.readAllStandardError().toStdString();

    QStringList first = complete(script, {"armrehab-cli", "d"});
    first.sort();
    EXPECT_EQ(first, (QStringList{"db", "devices"}));
    const QStringList db = complete(script, {"armrehab-cli", "db", ""});
    for (const char* sub : {"init", "migrate", "backup", "check", "restore", "add-patient", "import-session",
                            "export-patient", "erase-patient", "--help"}) {
        EXPECT_TRUE(db.contains(QString::fromLatin1(sub))) << sub << " missing from " << db.join(' ').toStdString();
    }
    EXPECT_EQ(complete(script, {"armrehab-cli", "db", "erase-patient", "--k"}), QStringList{"--keep-recordings"});
    EXPECT_EQ(complete(script, {"armrehab-cli", "orient", "--fi"}), QStringList{"--filter"});
    EXPECT_EQ(complete(script, {"armrehab-cli", "orient", "--filter", ""}), (QStringList{"madgwick", "default"}));
    EXPECT_EQ(complete(script, {"armrehab-cli", "db", "add-patient", "--sex", "f"}), QStringList{"female"});
    EXPECT_EQ(complete(script, {"armrehab-cli", "completion", ""}), QStringList{"bash"});
    // File values complete file names from the working directory.
    QFile touch(dir.filePath(QStringLiteral("clinic.sqlite")));
    ASSERT_TRUE(touch.open(QIODevice::WriteOnly));
    touch.close();
    EXPECT_EQ(complete(script, {"armrehab-cli", "db", "check", "--database", "cli"}, dir.path()),
              QStringList{"clinic.sqlite"});
}

TEST(CliHelp, the_man_page_renders_without_warnings_and_covers_every_command) {
    const CliResult r = runCli({"man"});
    ASSERT_EQ(r.exitCode, 0) << show(r);
    EXPECT_TRUE(r.out.contains(QStringLiteral("\n.TH ARMREHAB\\-CLI 1 "))) << show(r);
    EXPECT_TRUE(r.out.endsWith(QLatin1Char('\n')));
    if (QStandardPaths::findExecutable(QStringLiteral("groff")).isEmpty()) GTEST_SKIP() << "groff not installed";
    QTemporaryDir dir;
    const QString page = dir.filePath(QStringLiteral("armrehab-cli.1"));
    {
        QFile f(page);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(r.out.toUtf8());
    }
    QProcess groff;
    groff.start(QStringLiteral("groff"), {QStringLiteral("-man"), QStringLiteral("-Tutf8"), QStringLiteral("-ww"),
                                          QStringLiteral("-rLL=80n"), page});
    groff.waitForFinished(60000);
    const QString warnings = QString::fromUtf8(groff.readAllStandardError());
    EXPECT_EQ(groff.exitCode(), 0);
    EXPECT_TRUE(warnings.isEmpty()) << warnings.toStdString();
    // Rendered text, with the overstrike bold/underline removed.
    QString text = QString::fromUtf8(groff.readAllStandardOutput());
    text.remove(QRegularExpression(QStringLiteral(".\\x08")));
    text.remove(QRegularExpression(QStringLiteral("\\x1b\\[[0-9;]*m")));
    text = text.simplified();  // justified lines hold extra spaces
    for (const QString& name : listedCommands(runCli({"--help"}).out)) {
        EXPECT_TRUE(text.contains(QStringLiteral("armrehab-cli ") + name)) << name.toStdString() << " missing";
    }
    for (const char* s : {"--keep-recordings", "EXIT STATUS", "ARMREHAB_PASSWORD", "One of: madgwick, default."}) {
        EXPECT_TRUE(text.contains(QString::fromUtf8(s))) << s << " missing from the rendered page";
    }
    if (QStandardPaths::findExecutable(QStringLiteral("man")).isEmpty()) return;
    QProcess man;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("MANWIDTH"), QStringLiteral("80"));
    env.insert(QStringLiteral("MAN_KEEP_FORMATTING"), QStringLiteral("0"));
    man.setProcessEnvironment(env);
    man.start(QStringLiteral("man"), {QStringLiteral("--warnings"), QStringLiteral("-l"), page});
    man.waitForFinished(60000);
    EXPECT_EQ(man.exitCode(), 0);
    EXPECT_TRUE(man.readAllStandardError().isEmpty());
    QString manText = QString::fromUtf8(man.readAllStandardOutput());
    manText.remove(QRegularExpression(QStringLiteral(".\\x08")));
    EXPECT_TRUE(manText.contains(QStringLiteral("erase-patient"))) << manText.left(2000).toStdString();
}
