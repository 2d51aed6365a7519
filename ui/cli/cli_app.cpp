// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-cli's dispatcher: the command table, help that fits 80 columns,
// command groups (`db`, ...) that answer like git, and the generated bash
// completion and man page. Help, completion and the man page all read the
// commands' OptionTable (command.h), the same table run() parses with.
#include "ui/cli/cli_app.h"

#include "core/version.h"
#include "ui/app_environment.h"
#include "ui/cli/command.h"

#include <QCoreApplication>
#include <QDate>
#include <QDateTime>
#include <QGuiApplication>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <memory>

namespace armrehab::cli {
namespace {

constexpr qsizetype kColumns = 80;
const QString kProgram = QStringLiteral("armrehab-cli");

// --- text layout -------------------------------------------------------------------

/// Word-wraps `text` to kColumns: the first line starts with `first`, the
/// others with `rest`. A word longer than a line is cut. Every line ends with '\n'.
QString wrap(const QString& text, const QString& first, const QString& rest) {
    QString out;
    QString line = first;
    bool lineHasWord = false;
    const QStringList words = text.simplified().split(QLatin1Char(' '), Qt::SkipEmptyParts);
    for (QString word : words) {
        while (true) {
            const qsizetype needed = line.size() + (lineHasWord ? 1 : 0) + word.size();
            if (needed <= kColumns) {
                if (lineHasWord) line += QLatin1Char(' ');
                line += word;
                lineHasWord = true;
                break;
            }
            if (lineHasWord) {
                out += line + QLatin1Char('\n');
                line = rest;
                lineHasWord = false;
                continue;
            }
            // A single word wider than the line: cut it.
            const qsizetype room = std::max<qsizetype>(1, kColumns - line.size());
            out += line + word.left(room) + QLatin1Char('\n');
            word = word.mid(room);
            line = rest;
            if (word.isEmpty()) break;
        }
    }
    if (lineHasWord || out.isEmpty()) out += line + QLatin1Char('\n');
    return out;
}

/// Paragraphs ("\n\n"-separated) wrapped with the same indentation.
QString wrapParagraphs(const QString& text, const QString& indent) {
    QString out;
    const QStringList paragraphs = text.split(QStringLiteral("\n\n"), Qt::SkipEmptyParts);
    for (qsizetype i = 0; i < paragraphs.size(); ++i) {
        if (i > 0) out += QLatin1Char('\n');
        out += wrap(paragraphs[i], indent, indent);
    }
    return out;
}

QString optionNames(const QCommandLineOption& o) {
    QStringList names;
    for (const QString& n : o.names()) names << (n.size() == 1 ? QStringLiteral("-") : QStringLiteral("--")) + n;
    QString s = names.join(QStringLiteral(", "));
    if (!o.valueName().isEmpty()) s += QLatin1Char(' ') + o.valueName();
    return s;
}

QString optionText(const QCommandLineOption& o, const OptionTable& table) {
    QString text = o.description();
    const QStringList choices = table.choicesOf(o.names().first());
    if (!choices.isEmpty()) text += QStringLiteral(" One of: %1.").arg(choices.join(QStringLiteral(", ")));
    if (!o.defaultValues().isEmpty()) {
        text += QStringLiteral(" Default: %1.").arg(o.defaultValues().join(QStringLiteral(", ")));
    }
    return text;
}

QString headOf(const Command& c) { return c.synopsis.isEmpty() ? c.name : c.name + QLatin1Char(' ') + c.synopsis; }

/// "  NAME SYNOPSIS" wrapped (continuations aligned after the name), then the
/// summary wrapped under it, indented by six.
QString commandEntry(const Command& c) {
    const QString indent(4 + c.name.size() + 1, QLatin1Char(' '));
    return wrap(headOf(c), QStringLiteral("  "), indent.size() < 40 ? indent : QStringLiteral("      ")) +
           wrap(c.summary, QStringLiteral("      "), QStringLiteral("      "));
}

QString firstWord(const QString& name) { return name.section(QLatin1Char(' '), 0, 0); }

/// Command groups: first words shared by commands of two or more words.
QStringList groupsOf(const std::vector<Command>& commands) {
    QStringList groups;
    for (const Command& c : commands) {
        if (c.name.contains(QLatin1Char(' ')) && !groups.contains(firstWord(c.name))) groups << firstWord(c.name);
    }
    return groups;
}

std::vector<const Command*> membersOf(const std::vector<Command>& commands, const QString& group) {
    std::vector<const Command*> members;
    for (const Command& c : commands) {
        if (c.name.contains(QLatin1Char(' ')) && firstWord(c.name) == group) members.push_back(&c);
    }
    return members;
}

QString topHelp(const std::vector<Command>& commands) {
    QString s = QStringLiteral(
        "Usage: armrehab-cli COMMAND [ARGS...]\n"
        "       armrehab-cli GROUP COMMAND [ARGS...]\n"
        "       armrehab-cli --help | --version\n\n");
    s += wrap(QStringLiteral("Batch tools of ArmRehab: reconstruct and analyse recorded sessions, record from "
                             "the sensors, simulate patients, manage the clinic database."),
              {}, {});
    s += QStringLiteral("\nCommands:\n");
    for (const Command& c : commands) s += commandEntry(c);
    s += QLatin1Char('\n');
    s += wrap(QStringLiteral("Run 'armrehab-cli COMMAND --help' for the options of one command and "
                             "'armrehab-cli GROUP --help' for the commands of a group (%1).")
                  .arg(groupsOf(commands).join(QStringLiteral(", "))),
              {}, {});
    s += QStringLiteral("Exit codes: 0 success, 1 bad input or failure, 2 bad usage.\n");
    return s;
}

QString groupHelp(const std::vector<Command>& commands, const QString& group) {
    QString s = QStringLiteral("Usage: armrehab-cli %1 COMMAND [ARGS...]\n\nCommands of '%1':\n").arg(group);
    for (const Command* c : membersOf(commands, group)) s += commandEntry(*c);
    s += QLatin1Char('\n');
    s += wrap(QStringLiteral("Run 'armrehab-cli %1 COMMAND --help' for the options of one command.").arg(group), {},
              {});
    return s;
}

QString commandHelp(const Command& c) {
    const QString usage = QStringLiteral("Usage: armrehab-cli ");
    QString s = wrap(c.name + QLatin1Char(' ') + (c.synopsis.isEmpty() ? QStringLiteral("[OPTIONS]") : c.synopsis),
                     usage, QString(usage.size() + 4, QLatin1Char(' ')));
    s += QLatin1Char('\n') + wrap(c.summary, {}, {});
    if (!c.description.isEmpty()) s += QLatin1Char('\n') + wrapParagraphs(c.description, {});
    const QString indent = QStringLiteral("      ");
    OptionTable table;
    if (c.options) table = c.options();
    if (!table.positionals.isEmpty()) {
        s += QStringLiteral("\nArguments:\n");
        for (const PositionalArgument& p : table.positionals) {
            s += wrap(p.name, QStringLiteral("  "), indent);
            QString text = p.description;
            if (!p.choices.isEmpty()) text += QStringLiteral(" One of: %1.").arg(p.choices.join(QStringLiteral(", ")));
            s += wrap(text, indent, indent);
        }
    }
    s += QStringLiteral("\nOptions:\n");
    for (const QCommandLineOption& o : table.options) {
        if ((o.flags() & QCommandLineOption::HiddenFromHelp) != 0) continue;
        s += wrap(optionNames(o), QStringLiteral("  "), indent);
        s += wrap(optionText(o, table), indent, indent);
    }
    s += QStringLiteral("  -h, --help\n      Show this help.\n");
    return s;
}

// --- bash completion ------------------------------------------------------------------

QString shellWords(QStringList words) {
    words.removeDuplicates();
    return words.join(QLatin1Char(' '));
}

/// How the value of an option completes: "f" files, "d" folders, "" nothing.
QString valueKind(const QCommandLineOption& o) {
    const QString v = o.valueName().toUpper();
    if (v.contains(QLatin1String("DIR"))) return QStringLiteral("d");
    if (v.contains(QLatin1String("FILE")) || v.contains(QLatin1Char('.')) || v == QLatin1String("PATH")) {
        return QStringLiteral("f");
    }
    return {};
}

QString bashCompletion(const std::vector<Command>& commands) {
    QStringList top;
    for (const Command& c : commands) top << firstWord(c.name);
    top << QStringLiteral("--help") << QStringLiteral("--version");
    QString s = QStringLiteral(
        "# bash completion for armrehab-cli, generated by 'armrehab-cli completion bash'.\n"
        "# Install: armrehab-cli completion bash > "
        "/usr/share/bash-completion/completions/armrehab-cli\n"
        "# or: source <(armrehab-cli completion bash)\n"
        "_armrehab_cli() {\n"
        "    local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"\" cmd opts=\"\" words=\"\"\n"
        "    (( COMP_CWORD > 0 )) && prev=\"${COMP_WORDS[COMP_CWORD-1]}\"\n"
        "    COMPREPLY=()\n"
        "    if (( COMP_CWORD == 1 )); then\n"
        "        COMPREPLY=( $(compgen -W \"%1\" -- \"$cur\") )\n"
        "        return 0\n"
        "    fi\n"
        "    cmd=\"${COMP_WORDS[1]}\"\n"
        "    case \"$cmd\" in\n")
                    .arg(shellWords(top));
    for (const QString& g : groupsOf(commands)) {
        QStringList sub;
        for (const Command* c : membersOf(commands, g)) sub << c->name.section(QLatin1Char(' '), 1);
        sub << QStringLiteral("--help");
        s += QStringLiteral(
                 "        %1)\n"
                 "            if (( COMP_CWORD == 2 )); then\n"
                 "                COMPREPLY=( $(compgen -W \"%2\" -- \"$cur\") )\n"
                 "                return 0\n"
                 "            fi\n"
                 "            cmd=\"$cmd ${COMP_WORDS[2]}\" ;;\n")
                 .arg(g, shellWords(sub));
    }
    s += QStringLiteral("    esac\n    case \"$cmd\" in\n");
    for (const Command& c : commands) {
        if (!c.options) continue;
        const OptionTable table = c.options();
        QStringList opts;
        QString valueCases;
        for (const QCommandLineOption& o : table.options) {
            QStringList spelled;
            for (const QString& n : o.names()) {
                spelled << (n.size() == 1 ? QStringLiteral("-") : QStringLiteral("--")) + n;
            }
            opts << spelled;
            if (o.valueName().isEmpty()) continue;
            const QStringList choices = table.choicesOf(o.names().first());
            QString action;
            if (!choices.isEmpty()) {
                action = QStringLiteral("COMPREPLY=( $(compgen -W \"%1\" -- \"$cur\") )").arg(shellWords(choices));
            } else if (valueKind(o) == QLatin1String("d")) {
                action = QStringLiteral("COMPREPLY=( $(compgen -d -- \"$cur\") )");
            } else if (valueKind(o) == QLatin1String("f")) {
                action = QStringLiteral("COMPREPLY=( $(compgen -f -- \"$cur\") )");
            } else {
                action = QStringLiteral(":");  // a free value: nothing to offer
            }
            valueCases += QStringLiteral("                %1) %2; return 0 ;;\n")
                              .arg(spelled.join(QLatin1Char('|')), action);
        }
        QStringList positionalWords;
        for (const PositionalArgument& p : table.positionals) positionalWords << p.choices;
        s += QStringLiteral("        '%1')\n            opts=\"%2\"\n").arg(c.name, shellWords(opts));
        if (!positionalWords.isEmpty()) s += QStringLiteral("            words=\"%1\"\n").arg(shellWords(positionalWords));
        if (!valueCases.isEmpty()) s += QStringLiteral("            case \"$prev\" in\n%1            esac\n").arg(valueCases);
        s += QStringLiteral("            ;;\n");
    }
    s += QStringLiteral(
        "    esac\n"
        "    if [[ \"$cur\" == -* ]]; then\n"
        "        COMPREPLY=( $(compgen -W \"$opts --help\" -- \"$cur\") )\n"
        "    elif [[ -n \"$words\" ]]; then\n"
        "        COMPREPLY=( $(compgen -W \"$words\" -- \"$cur\") )\n"
        "    else\n"
        "        COMPREPLY=( $(compgen -f -- \"$cur\") )\n"
        "    fi\n"
        "    return 0\n"
        "}\n"
        "complete -o filenames -F _armrehab_cli armrehab-cli\n");
    return s;
}

// --- man page ---------------------------------------------------------------------------

/// Text for troff: backslashes and hyphens escaped, non-ASCII as \[uXXXX], and
/// a line never starting with a control character.
QString roff(const QString& text) {
    QString out;
    for (const QChar ch : text) {
        if (ch == QLatin1Char('\\')) {
            out += QStringLiteral("\\e");
        } else if (ch == QLatin1Char('-')) {
            out += QStringLiteral("\\-");
        } else if (ch.unicode() > 0x7e) {
            out += QStringLiteral("\\[u%1]").arg(
                QString::number(ch.unicode(), 16).toUpper().rightJustified(4, QLatin1Char('0')));
        } else if (ch == QLatin1Char('\n')) {
            out += QLatin1Char(' ');
        } else {
            out += ch;
        }
    }
    if (out.startsWith(QLatin1Char('.')) || out.startsWith(QLatin1Char('\''))) out.prepend(QStringLiteral("\\&"));
    return out;
}

QString manPage(const std::vector<Command>& commands) {
    QDate date = QDate::currentDate();
    const QByteArray epoch = qgetenv("SOURCE_DATE_EPOCH");  // reproducible builds
    if (!epoch.isEmpty()) date = QDateTime::fromSecsSinceEpoch(epoch.toLongLong(), Qt::UTC).date();
    QString s;
    s += QStringLiteral(".\\\" Generated by 'armrehab-cli man' from the commands' option tables.\n");
    s += QStringLiteral(".TH ARMREHAB\\-CLI 1 \"%1\" \"ArmRehab %2\" \"ArmRehab Manual\"\n")
             .arg(date.toString(Qt::ISODate), roff(QString::fromLatin1(core::versionString())));
    s += QStringLiteral(".nh\n");  // command and option names are never hyphenated
    s += QStringLiteral(".SH NAME\narmrehab\\-cli \\- batch tools of ArmRehab\n");
    s += QStringLiteral(".SH SYNOPSIS\n.B armrehab\\-cli\n.I COMMAND\n[\\fIARGS\\fR...]\n.br\n"
                        ".B armrehab\\-cli\n.I GROUP COMMAND\n[\\fIARGS\\fR...]\n.br\n"
                        ".B armrehab\\-cli\n\\-\\-help | \\-\\-version\n");
    s += QStringLiteral(
        ".SH DESCRIPTION\n"
        "Batch tools of ArmRehab: reconstruct and analyse recorded sessions, record from the sensors, simulate "
        "patients, manage the clinic database.\n"
        "Every command answers\n.B \\-\\-help\n"
        "with its options; a group without a command lists its commands.\n");
    s += QStringLiteral(".SH COMMANDS\n");
    for (const Command& c : commands) {
        s += QStringLiteral(".SS \"%1\"\n").arg(roff(c.name));
        s += QStringLiteral(".B armrehab\\-cli %1\n").arg(roff(c.name));
        if (!c.synopsis.isEmpty()) s += roff(c.synopsis) + QLatin1Char('\n');
        s += QStringLiteral(".PP\n") + roff(c.summary) + QLatin1Char('\n');
        if (!c.description.isEmpty()) {
            for (const QString& para : c.description.split(QStringLiteral("\n\n"), Qt::SkipEmptyParts)) {
                s += QStringLiteral(".PP\n") + roff(para) + QLatin1Char('\n');
            }
        }
        if (!c.options) continue;
        const OptionTable table = c.options();
        for (const PositionalArgument& p : table.positionals) {
            s += QStringLiteral(".TP\n.I %1\n%2").arg(roff(p.name), roff(p.description));
            if (!p.choices.isEmpty()) s += QStringLiteral(" One of: %1.").arg(roff(p.choices.join(QStringLiteral(", "))));
            s += QLatin1Char('\n');
        }
        for (const QCommandLineOption& o : table.options) {
            if ((o.flags() & QCommandLineOption::HiddenFromHelp) != 0) continue;
            QStringList names;
            for (const QString& n : o.names()) {
                names << QStringLiteral("\\fB%1%2\\fR").arg(n.size() == 1 ? QStringLiteral("\\-") : QStringLiteral("\\-\\-"),
                                                          roff(n));
            }
            QString head = names.join(QStringLiteral(", "));
            if (!o.valueName().isEmpty()) head += QStringLiteral(" \\fI%1\\fR").arg(roff(o.valueName()));
            s += QStringLiteral(".TP\n%1\n%2\n").arg(head, roff(optionText(o, table)));
        }
    }
    s += QStringLiteral(
        ".SH EXIT STATUS\n"
        ".TP\n.B 0\nsuccess\n"
        ".TP\n.B 1\nbad input or a failure while running (the message names the file, the line and the problem)\n"
        ".TP\n.B 2\nbad usage: unknown command or option, missing or extra argument, a group without a command\n"
        ".SH ENVIRONMENT\n"
        ".TP\n.B ARMREHAB_PASSWORD\n"
        "password of the account given with \\-\\-user or \\-\\-admin (otherwise one line of standard input)\n"
        ".TP\n.B ARMREHAB_DB_PG\n"
        "PostgreSQL connection string used by the db commands when neither \\-\\-database nor \\-\\-pg is given\n"
        ".TP\n.B QT_QPA_PLATFORM\n"
        "Qt platform of the commands that paint (offscreen by default)\n"
        ".SH FILES\n"
        "The data folder, the default database and the log folder are printed by\n"
        ".BR \"armrehab\\-cli info\" .\n"
        "They are private to the user (folders 0700, files 0600).\n"
        ".SH SEE ALSO\n"
        "docs/cli.md, docs/database.md and docs/devices.md of the ArmRehab sources.\n");
    return s;
}

// --- lookup and built-in commands ------------------------------------------------------------

std::vector<Command> allCommands() {
    std::vector<Command> commands;
    for (auto group : {infoCommands, orientCommands, simulateCommands, reconstructCommands, deviceCommands,
                       exportCommands, reportCommands, dbCommands}) {
        auto some = group();
        commands.insert(commands.end(), some.begin(), some.end());
    }
    return commands;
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

bool isHelpFlag(const QString& a) { return a == QLatin1String("--help") || a == QLatin1String("-h"); }

/// Help for `words` (a command, a group or nothing). Returns false when unknown.
bool helpFor(const std::vector<Command>& commands, const QStringList& words, QString& text) {
    if (words.isEmpty()) {
        text = topHelp(commands);
        return true;
    }
    qsizetype n = 0;
    if (const Command* c = findCommand(commands, words, n); c != nullptr && n == words.size()) {
        text = commandHelp(*c);
        return true;
    }
    if (words.size() == 1 && groupsOf(commands).contains(words.first())) {
        text = groupHelp(commands, words.first());
        return true;
    }
    return false;
}

/// help, completion and man: they read the table of every other command.
void addBuiltins(std::vector<Command>& commands) {
    const std::vector<Command>* all = &commands;
    QStringList names;
    for (const Command& c : commands) names << firstWord(c.name);
    names << QStringLiteral("completion") << QStringLiteral("man");
    names.removeDuplicates();
    commands.push_back(
        {QStringLiteral("help"), QStringLiteral("[COMMAND | GROUP [COMMAND]]"),
         QStringLiteral("The list of commands, or the help of one command or group."),
         [all, names](const QStringList& args, CliIo& io) {
             QCommandLineParser parser;
             OptionTable{{}, {{QStringLiteral("COMMAND"), QString(), names}}}.addTo(parser);
             parseOrThrow(parser, QStringLiteral("help"), args, 0, 2);
             QString text;
             if (!helpFor(*all, parser.positionalArguments(), text)) {
                 throw UsageError(QStringLiteral("help: unknown command '%1'")
                                      .arg(parser.positionalArguments().join(QLatin1Char(' ')))
                                      .toStdString());
             }
             io.out << text;
             return 0;
         },
         false, [names] {
             return OptionTable{{}, {{QStringLiteral("COMMAND"), QStringLiteral("A command or group."), names}}};
         }});
    commands.push_back(
        {QStringLiteral("completion"), QStringLiteral("bash"),
         QStringLiteral("Print the bash completion script (source it, or install it in "
                        "/usr/share/bash-completion/completions/armrehab-cli)."),
         [all](const QStringList& args, CliIo& io) {
             QCommandLineParser parser;
             OptionTable{{}, {{QStringLiteral("SHELL"), QString(), {}}}}.addTo(parser);
             parseOrThrow(parser, QStringLiteral("completion"), args, 1, 1);
             const QString shell = parser.positionalArguments().first();
             if (shell != QLatin1String("bash")) {
                 throw UsageError(QStringLiteral("completion: expected the shell 'bash', got '%1'").arg(shell).toStdString());
             }
             io.out << bashCompletion(*all);
             return 0;
         },
         false, [] {
             return OptionTable{
                 {}, {{QStringLiteral("SHELL"), QStringLiteral("The shell."), {QStringLiteral("bash")}}}};
         }});
    commands.push_back({QStringLiteral("man"), QString(),
                        QStringLiteral("Print the manual page (troff): armrehab-cli man > armrehab-cli.1; "
                                       "man -l armrehab-cli.1."),
                        [all](const QStringList& args, CliIo& io) {
                            QCommandLineParser parser;
                            parseOrThrow(parser, QStringLiteral("man"), args, 0, 0);
                            io.out << manPage(*all);
                            return 0;
                        },
                        false, [] { return OptionTable{}; }});
}

}  // namespace

void OptionTable::addTo(QCommandLineParser& parser) const {
    for (const QCommandLineOption& o : options) parser.addOption(o);
    for (const PositionalArgument& p : positionals) parser.addPositionalArgument(p.name, p.description);
}

QStringList OptionTable::choicesOf(const QString& name) const {
    for (const auto& [option, values] : choices) {
        if (option == name) return values;
    }
    return {};
}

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
    std::vector<Command> commands = allCommands();
    addBuiltins(commands);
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
        // A QGuiApplication wants a private runtime folder and warns on stderr
        // without one (a cron job, ssh, CI): give it an owner-only one of its own.
        if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
            static std::string runtimeDir;  // removed by the atexit handler below
            char tmpl[] = "/tmp/armrehab-cli-runtime-XXXXXX";
            if (const char* made = ::mkdtemp(tmpl)) {  // mkdtemp creates it 0700
                runtimeDir = made;
                qputenv("XDG_RUNTIME_DIR", QByteArray(made));
                std::atexit([] {
                    std::error_code ignored;
                    std::filesystem::remove_all(runtimeDir, ignored);
                });
            }
        }
        app = std::make_unique<QGuiApplication>(argc, argv);
    } else {
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    QTextStream out(stdout);
    QTextStream err(stderr);
    CliIo io{out, err};

    const QStringList args = QCoreApplication::arguments().mid(1);
    if (args.isEmpty()) {
        err << topHelp(commands);
        return 2;
    }
    if (isHelpFlag(args.first())) {
        out << topHelp(commands);
        return 0;
    }
    if (args.first() == QLatin1String("--version") || args.first() == QLatin1String("-v")) {
        out << "armrehab-cli " << core::versionString() << '\n';
        return 0;
    }
    qsizetype words = 0;
    const Command* command = findCommand(commands, args, words);
    if (command == nullptr) {
        const QString group = args.first();
        if (groupsOf(commands).contains(group)) {
            // A group answers like git: its commands on --help (exit 0), and on
            // a missing or unknown command (exit 2, on stderr).
            if (args.size() >= 2 && isHelpFlag(args.at(1))) {
                out << groupHelp(commands, group);
                return 0;
            }
            if (args.size() >= 2) {
                err << "armrehab-cli: unknown command '" << group << ' ' << args.at(1) << "'\n\n";
            }
            err << groupHelp(commands, group);
            return 2;
        }
        err << "armrehab-cli: unknown command '" << group
            << "'\nRun 'armrehab-cli --help' for the list of commands.\n";
        return 2;
    }
    const QStringList rest = args.mid(words);
    if (std::any_of(rest.begin(), rest.end(), isHelpFlag)) {
        out << commandHelp(*command);
        return 0;
    }
    try {
        return command->run(rest, io);
    } catch (const UsageError& e) {
        err << "armrehab-cli " << e.what() << "\nRun 'armrehab-cli " << command->name
            << " --help' for usage.\n";
        return 2;
    } catch (const std::exception& e) {
        QString message = QString::fromUtf8(e.what());
        if (!message.endsWith(QLatin1Char('\n'))) message += QLatin1Char('\n');
        err << "armrehab-cli " << command->name << ": " << message;
        return 1;
    }
}

}  // namespace armrehab::cli
