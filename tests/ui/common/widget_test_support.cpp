// SPDX-License-Identifier: GPL-3.0-or-later
#include "widget_test_support.h"

#include "../../common/isolated_home.h"
#include "ui/app_environment.h"

#include <QApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QLocale>
#include <QPixmap>
#include <QStandardPaths>
#include <QTest>
#include <QTranslator>
#include <QWidget>

namespace armrehab::test {

int runWidgetQtTest(int argc, char** argv, QObject* (*makeTest)()) {
    armrehab::test::isolateTestHome();
    ui::setApplicationIdentity("armrehab-test");
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    const std::unique_ptr<QObject> test(makeTest());
    return QTest::qExec(test.get(), argc, argv);
}

QString screenshotDirectory() {
    const QString dir = QStringLiteral(ARMREHAB_SCREENSHOT_DIR);
    QDir().mkpath(dir);
    return dir;
}

QString saveScreenshot(QWidget* widget, const QString& name) {
    if (widget == nullptr) {
        qWarning("saveScreenshot(%s): no widget", qPrintable(name));
        return {};
    }
    widget->ensurePolished();
    if (!widget->isVisible()) widget->adjustSize();
    QCoreApplication::processEvents();
    const QPixmap pixmap = widget->grab();
    const QString path = screenshotDirectory() + QLatin1Char('/') + name + QStringLiteral(".png");
    if (!pixmap.save(path, "PNG")) {
        qWarning("saveScreenshot: cannot write %s", qPrintable(path));
        return {};
    }
    return path;
}

ScopedLanguage::ScopedLanguage(const QString& languageCode) {
    const QLocale locale(languageCode);
    if (locale.language() == QLocale::English) {
        m_loaded = true;
        return;
    }
    m_translator = std::make_unique<QTranslator>();
    m_loaded = m_translator->load(locale, QStringLiteral("armrehab"), QStringLiteral("_"),
                                  QStringLiteral(":/i18n"));
    if (m_loaded) QCoreApplication::installTranslator(m_translator.get());
    // Qt's own strings (QWizard's Back/Next, dialog buttons), as the
    // application loads them (ui/app_environment.cpp), so that the Spanish
    // screenshots show what a Spanish user sees. Optional: not every machine
    // has Qt's translations installed.
    m_qtTranslator = std::make_unique<QTranslator>();
    if (m_qtTranslator->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                             QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(m_qtTranslator.get());
    } else {
        m_qtTranslator.reset();
    }
    QLocale::setDefault(locale);
}

ScopedLanguage::~ScopedLanguage() {
    if (m_translator && m_loaded) QCoreApplication::removeTranslator(m_translator.get());
    if (m_qtTranslator) QCoreApplication::removeTranslator(m_qtTranslator.get());
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
}

}  // namespace armrehab::test
