// SPDX-License-Identifier: GPL-3.0-or-later
// ui/app_environment: the log file and its folder are owner-only under umask
// 022, and registered patient identifiers never reach the log.
#include "ui/app_environment.h"

#include <QCoreApplication>
#include <QDir>
#include <QStandardPaths>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <sys/stat.h>

namespace {

int modeOf(const QString& path) {
    struct stat st {};
    if (::lstat(QFile::encodeName(path).constData(), &st) != 0) return -1;
    return static_cast<int>(st.st_mode & 0777);
}

QString readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

}  // namespace

TEST(AppEnvironmentPrivacy, the_log_is_owner_only_and_never_holds_a_registered_patient) {
    ::umask(022);
    QTemporaryDir home;
    // The data folder the identity selects (the test main may put QStandardPaths
    // in test mode): an application name of this process only.
    const QByteArray appName = "armrehab-privacy-test-" + QByteArray::number(QCoreApplication::applicationPid());
    QCoreApplication::setOrganizationName(QStringLiteral("ArmRehab"));
    QCoreApplication::setApplicationName(QString::fromLatin1(appName));
    const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    ASSERT_FALSE(data.isEmpty());
    struct Cleanup {
        QString dir;
        ~Cleanup() { QDir(dir).removeRecursively(); }
    } cleanup{data};
    // An older installation's log, world-readable.
    ASSERT_TRUE(QDir().mkpath(data + "/logs"));
    {
        QFile old(data + "/logs/t.log");
        ASSERT_TRUE(old.open(QIODevice::WriteOnly));
        old.write("older line\n");
    }
    ASSERT_EQ(::chmod(QFile::encodeName(data).constData(), 0755), 0);
    ASSERT_EQ(::chmod(QFile::encodeName(data + "/logs").constData(), 0755), 0);
    ASSERT_EQ(::chmod(QFile::encodeName(data + "/logs/t.log").constData(), 0644), 0);

    armrehab::ui::setApplicationIdentity(appName.constData());
    EXPECT_EQ(modeOf(data), 0700);
    const QString log = armrehab::ui::installLogFile(QStringLiteral("t"));
    ASSERT_EQ(log, data + "/logs/t.log");
    EXPECT_EQ(modeOf(data + "/logs"), 0700);
    EXPECT_EQ(modeOf(log), 0600);

    armrehab::ui::addLogRedaction({QStringLiteral("MRN-4711"), QStringLiteral("Zapatero"), QStringLiteral("Ana"),
                                   QStringLiteral("x"), QString()});
    qWarning("opening patient %s (%s, %s)", "mrn-4711", "ZAPATERO", "Ana");
    qInfo("a message about x and y");
    armrehab::ui::clearLogRedactions();
    qInfo("after log-out: Zapatero");
    const QString text = readAll(log);
    EXPECT_TRUE(text.startsWith("older line\n")) << "the log is appended to, not replaced";
    EXPECT_TRUE(text.contains("opening patient [redacted] ([redacted], [redacted])")) << text.toStdString();
    EXPECT_FALSE(text.contains("4711")) << text.toStdString();
    EXPECT_TRUE(text.contains("a message about x and y")) << "1-character texts are not redacted";
    EXPECT_TRUE(text.contains("after log-out: Zapatero")) << "clearLogRedactions() forgets the texts";

    // Whatever the umask the process started with, new folders and files are private.
    const QString folder = home.filePath(QStringLiteral("exports/new"));
    ASSERT_TRUE(QDir().mkpath(folder));
    QFile file(folder + "/x.csv");
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.close();
    EXPECT_EQ(modeOf(folder), 0700);
    EXPECT_EQ(modeOf(folder + "/x.csv"), 0600);
}
