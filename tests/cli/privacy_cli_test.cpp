// SPDX-License-Identifier: GPL-3.0-or-later
// Health data private on disk whatever the umask: armrehab-cli started under
// umask 022 writes sessions, exports, the database and its folders owner-only,
// and repairs the folders of an older installation.
#include "cli_runner.h"

#include "../db/session_fixture.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <sys/stat.h>

using armrehab::test::CliResult;

namespace {

/// Runs the CLI as a shell with umask 022 would (the usual default).
CliResult runUnderUmask022(const QStringList& args, const QProcessEnvironment& env) {
    QProcess p;
    p.setProcessEnvironment(env);
    p.setChildProcessModifier([] { ::umask(022); });
    p.start(armrehab::test::cliPath(), args);
    p.closeWriteChannel();
    CliResult r;
    if (p.waitForFinished(120000) && p.exitStatus() == QProcess::NormalExit) r.exitCode = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

/// HOME and the XDG folders in `home`, so the test never touches the user's data.
QProcessEnvironment privateHome(const QString& home) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("HOME"), home);
    env.insert(QStringLiteral("XDG_DATA_HOME"), home + QStringLiteral("/data"));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), home + QStringLiteral("/config"));
    return env;
}

std::string show(const CliResult& r) { return (r.out + QStringLiteral("\n--- stderr:\n") + r.err).toStdString(); }

/// st_mode & 0777 of `path` (lstat: the file itself).
int modeOf(const QString& path) {
    struct stat st {};
    if (::lstat(QFile::encodeName(path).constData(), &st) != 0) return -1;
    return static_cast<int>(st.st_mode & 0777);
}

/// Every folder under (and including) `root` is 0700 and every file 0600.
void expectPrivateTree(const QString& root) {
    ASSERT_TRUE(QFileInfo(root).isDir()) << root.toStdString();
    EXPECT_EQ(modeOf(root), 0700) << root.toStdString();
    int files = 0;
    QDirIterator it(root, QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        const bool dir = QFileInfo(path).isDir();
        files += dir ? 0 : 1;
        EXPECT_EQ(modeOf(path), dir ? 0700 : 0600)
            << path.toStdString() << ": expected " << (dir ? "0700" : "0600") << ", got 0" << std::oct << modeOf(path);
    }
    EXPECT_GT(files, 0) << root.toStdString() << " holds no file: nothing was checked";
}

}  // namespace

TEST(CliPrivacy, a_simulated_session_and_its_truth_are_owner_only_under_umask_022) {
    QTemporaryDir home;
    const QProcessEnvironment env = privateHome(home.path());
    QTemporaryDir out;
    const QString session = out.filePath(QStringLiteral("sessions/s1"));
    ASSERT_TRUE(QDir().mkpath(out.filePath(QStringLiteral("truth"))));
    ASSERT_EQ(::chmod(QFile::encodeName(out.filePath(QStringLiteral("truth"))).constData(), 0700), 0);
    const QString truth = out.filePath(QStringLiteral("truth/t.csv"));
    const CliResult r = runUnderUmask022(
        {"simulate", armrehab::test::cliTestDataDir() + "/simulate_short.json", "--out", session, "--truth", truth}, env);
    ASSERT_EQ(r.exitCode, 0) << show(r);
    expectPrivateTree(out.filePath(QStringLiteral("sessions")));
    EXPECT_EQ(modeOf(truth), 0600);
}

TEST(CliPrivacy, the_data_folder_database_and_a_patient_export_are_owner_only_under_umask_022) {
    QTemporaryDir home;
    QProcessEnvironment env = privateHome(home.path());
    env.insert(QStringLiteral("ARMREHAB_PASSWORD"), QStringLiteral("a long admin password"));
    ASSERT_EQ(runUnderUmask022({"db", "init", "--admin", "boss"}, env).exitCode, 0);
    const QString data = home.filePath(QStringLiteral("data/ArmRehab/armrehab"));
    ASSERT_TRUE(QFileInfo::exists(data + "/armrehab.sqlite")) << "the default database lives in the data folder";
    EXPECT_EQ(modeOf(data), 0700);
    EXPECT_EQ(modeOf(data + "/armrehab.sqlite"), 0600);

    QTemporaryDir work;
    const QString recording = work.filePath(QStringLiteral("rec"));
    ASSERT_TRUE(armrehab::test::makeSessionFolder(recording));
    ASSERT_EQ(runUnderUmask022({"db", "add-patient", "P-1", "--family-name", "Private"}, env).exitCode, 0);
    ASSERT_EQ(runUnderUmask022({"db", "import-session", recording, "--patient", "P-1"}, env).exitCode, 0);
    const QString exportDir = work.filePath(QStringLiteral("export"));
    const CliResult ex = runUnderUmask022({"db", "export-patient", "P-1", "--out", exportDir, "--user", "boss"}, env);
    ASSERT_EQ(ex.exitCode, 0) << show(ex);
    expectPrivateTree(exportDir);
    const QString backups = work.filePath(QStringLiteral("backups"));
    ASSERT_EQ(runUnderUmask022({"db", "backup", "--backup-dir", backups}, env).exitCode, 0);
    expectPrivateTree(backups);
}

TEST(CliPrivacy, folders_of_an_older_installation_are_made_private_at_the_next_start) {
    QTemporaryDir home;
    const QProcessEnvironment env = privateHome(home.path());
    const QString data = home.filePath(QStringLiteral("data/ArmRehab/armrehab"));
    ASSERT_TRUE(QDir().mkpath(data + "/sessions/2026-01-01T10-00-00"));
    ASSERT_TRUE(QDir().mkpath(data + "/logs"));
    ASSERT_TRUE(armrehab::test::writeFile(data + "/sessions/2026-01-01T10-00-00/meta.json", "{}"));
    ASSERT_TRUE(armrehab::test::writeFile(data + "/logs/armrehab.log", "old log\n"));
    for (const QString& d : {data, data + "/sessions", data + "/sessions/2026-01-01T10-00-00", data + "/logs"}) {
        ASSERT_EQ(::chmod(QFile::encodeName(d).constData(), 0755), 0);
    }
    for (const QString& f : {data + "/sessions/2026-01-01T10-00-00/meta.json", data + "/logs/armrehab.log"}) {
        ASSERT_EQ(::chmod(QFile::encodeName(f).constData(), 0644), 0);
    }
    const CliResult r = runUnderUmask022({"info"}, env);
    ASSERT_EQ(r.exitCode, 0) << show(r);
    EXPECT_EQ(modeOf(data), 0700);
    expectPrivateTree(data + "/sessions");
    expectPrivateTree(data + "/logs");
}
