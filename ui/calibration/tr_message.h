// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A message kept as its translation context, source text and arguments, and
// translated only when it is shown: a step's refusal computed before a
// language switch reads in the new language after it (the pages call text()
// on every refresh and on LanguageChange).
//
// Sources are marked with QT_TR_NOOP inside the class's methods (lupdate files
// them under that class's context, which must be `context`). Arguments are
// either literal text (numbers formatted without locale, device paths, error
// texts from below) or messages themselves (e.g. "shoulder sensor"), translated
// with their own context when the outer message is.

#include <QCoreApplication>
#include <QLocale>
#include <QString>

#include <memory>
#include <vector>

namespace armrehab::ui::calibration {

class TrMessage {
public:
    TrMessage() = default;
    TrMessage(const char* context, const char* source) : m_context(context), m_source(source) {}
    static TrMessage literal(QString text) {
        TrMessage m;
        m.m_literal = std::move(text);
        return m;
    }
    TrMessage& arg(const TrMessage& a) {
        m_args.push_back(a);
        return *this;
    }
    TrMessage& arg(const QString& a) { return arg(literal(a)); }
    /// A number shown in the user's locale at display time (a decimal comma in
    /// Spanish), so it follows a language switch like the text.
    TrMessage& arg(double v, int decimals) {
        TrMessage m;
        m.m_number = v;
        m.m_decimals = decimals;
        m.m_isNumber = true;
        return arg(m);
    }
    TrMessage& arg(long long v) { return arg(literal(QString::number(v))); }
    /// Several arguments joined by a translated separator (" and the ").
    TrMessage& argJoined(const std::vector<TrMessage>& parts, const TrMessage& separator) {
        TrMessage m;
        m.m_join = parts;
        m.m_sep = std::make_shared<TrMessage>(separator);
        return arg(m);
    }

    [[nodiscard]] bool isEmpty() const {
        return m_source == nullptr && m_literal.isEmpty() && m_join.empty() && !m_isNumber;
    }
    /// The context and source text (stable, for tests and logs).
    [[nodiscard]] const char* source() const { return m_source; }
    [[nodiscard]] const char* context() const { return m_context; }
    /// Translated now, with the arguments filled in.
    [[nodiscard]] QString text() const {
        if (!m_join.empty()) {
            QStringList parts;
            for (const auto& p : m_join) parts << p.text();
            return parts.join(m_sep ? m_sep->text() : QStringLiteral(", "));
        }
        if (m_isNumber) return QLocale().toString(m_number, 'f', m_decimals);
        if (m_source == nullptr) return m_literal;
        QString s = QCoreApplication::translate(m_context, m_source);
        for (const auto& a : m_args) s = s.arg(a.text());
        return s;
    }
    bool operator==(const TrMessage& o) const { return text() == o.text(); }

private:
    const char* m_context = nullptr;
    const char* m_source = nullptr;
    QString m_literal;
    std::vector<TrMessage> m_args;
    std::vector<TrMessage> m_join;
    std::shared_ptr<TrMessage> m_sep;
    double m_number = 0.0;
    int m_decimals = 0;
    bool m_isNumber = false;
};

}  // namespace armrehab::ui::calibration
