// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared support for the widget tests of every ui/<feature>: a QtTest main
// for the offscreen platform (no OpenGL pre-initialisation, so a feature's
// tests need only that feature's library), screenshots for review under
// build/<preset>/screenshots/, and a scoped UI language (English/Spanish).

#include <QObject>
#include <QString>

#include <memory>

class QTranslator;
class QWidget;

namespace armrehab::test {

/// Runs `testObject`'s private slots as QtTest cases with a QApplication,
/// test-mode standard paths (a private HOME-like folder) and the application
/// identity "armrehab-test". Use via ARMREHAB_WIDGET_QTEST_MAIN.
int runWidgetQtTest(int argc, char** argv, QObject* (*makeTest)());

/// The folder screenshots are saved to (created on demand): the build tree's
/// `screenshots/` (ARMREHAB_SCREENSHOT_DIR at compile time).
QString screenshotDirectory();

/// Saves `widget` (shown or not; it is polished and laid out first) as
/// `<screenshotDirectory()>/<name>.png` at the widget's device pixel ratio.
/// Returns the file written; fails the current test (QVERIFY-style message
/// through qWarning and an empty string) when the file cannot be written.
QString saveScreenshot(QWidget* widget, const QString& name);

/// Installs the application's translation for `languageCode` ("es", "en")
/// for the scope's lifetime; widgets receive QEvent::LanguageChange. English
/// installs nothing (the sources are English).
class ScopedLanguage {
public:
    explicit ScopedLanguage(const QString& languageCode);
    ~ScopedLanguage();
    ScopedLanguage(const ScopedLanguage&) = delete;
    ScopedLanguage& operator=(const ScopedLanguage&) = delete;
    /// True when a translation was found and installed (always true for "en").
    bool loaded() const { return m_loaded; }

private:
    std::unique_ptr<QTranslator> m_translator;
    std::unique_ptr<QTranslator> m_qtTranslator;
    bool m_loaded = false;
};

}  // namespace armrehab::test

#define ARMREHAB_WIDGET_QTEST_MAIN(TestClass)                                                    \
    int main(int argc, char** argv) {                                                            \
        return ::armrehab::test::runWidgetQtTest(argc, argv,                                     \
                                                 []() -> QObject* { return new TestClass; });    \
    }
