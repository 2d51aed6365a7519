// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/io/json.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace armrehab::core::io {

const char* jsonTypeName(JsonType type) noexcept {
    switch (type) {
        case JsonType::Null: return "null";
        case JsonType::Bool: return "bool";
        case JsonType::Number: return "number";
        case JsonType::String: return "string";
        case JsonType::Array: return "array";
        case JsonType::Object: return "object";
    }
    return "?";
}

namespace {

const std::string& emptyName() {
    static const std::string kEmpty = "<json>";
    return kEmpty;
}

std::string childPath(const std::string& parent, std::string_view key) {
    if (parent.empty()) return std::string(key);
    std::string p = parent;
    p += '.';
    p += key;
    return p;
}

std::string indexPath(const std::string& parent, std::size_t index) {
    return parent + "[" + std::to_string(index) + "]";
}

}  // namespace

// ---------------------------------------------------------------- accessors

const std::string& JsonValue::fileName() const noexcept { return m_file ? *m_file : emptyName(); }

std::string JsonValue::where() const { return m_path.empty() ? std::string("the document root") : "'" + m_path + "'"; }

void JsonValue::fail(const std::string& problem) const {
    // Built values (not parsed) have no position: report the whole file.
    throw FileFormatError(fileName(), m_line, problem, m_column);
}

void JsonValue::failExpected(const std::string& what) const {
    fail("expected " + what + " at " + where() + ", got " + jsonTypeName(type()));
}

bool JsonValue::asBool() const {
    if (!isBool()) failExpected("bool");
    return std::get<bool>(m_data);
}

double JsonValue::asNumber() const {
    if (!isNumber()) failExpected("number");
    return std::get<double>(m_data);
}

long long JsonValue::asInteger(long long lo, long long hi) const {
    const double d = asNumber();
    if (!(d == std::floor(d)) || d < static_cast<double>(lo) || d > static_cast<double>(hi)) {
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, d);
        fail("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] at " + where() +
             ", got " + std::string(buf, r.ptr));
    }
    return static_cast<long long>(d);
}

const std::string& JsonValue::asString() const {
    if (!isString()) failExpected("string");
    return std::get<std::string>(m_data);
}

const JsonArray& JsonValue::asArray() const {
    if (!isArray()) failExpected("array");
    return std::get<JsonArray>(m_data);
}

const JsonObject& JsonValue::asObject() const {
    if (!isObject()) failExpected("object");
    return std::get<JsonObject>(m_data);
}

const JsonValue* JsonValue::find(std::string_view key) const {
    for (const auto& [k, v] : asObject()) {
        if (k == key) return &v;
    }
    return nullptr;
}

const JsonValue& JsonValue::at(std::string_view key) const {
    const JsonValue* v = find(key);
    if (v == nullptr) fail("missing key '" + std::string(key) + "' at " + where());
    return *v;
}

const JsonValue& JsonValue::at(std::size_t index) const {
    const JsonArray& a = asArray();
    if (index >= a.size()) {
        fail("expected at least " + std::to_string(index + 1) + " elements at " + where() + ", got " +
             std::to_string(a.size()));
    }
    return a[index];
}

std::size_t JsonValue::size() const noexcept {
    if (const auto* a = std::get_if<JsonArray>(&m_data)) return a->size();
    if (const auto* o = std::get_if<JsonObject>(&m_data)) return o->size();
    return 0;
}

JsonValue& JsonValue::set(std::string key, JsonValue value) {
    if (isNull()) m_data = JsonObject{};
    if (!isObject()) throw std::invalid_argument("JsonValue::set: expected object, got " + std::string(jsonTypeName(type())));
    auto& o = std::get<JsonObject>(m_data);
    for (auto& [k, v] : o) {
        if (k == key) {
            v = std::move(value);
            return v;
        }
    }
    o.emplace_back(std::move(key), std::move(value));
    return o.back().second;
}

JsonValue& JsonValue::push(JsonValue value) {
    if (isNull()) m_data = JsonArray{};
    if (!isArray()) throw std::invalid_argument("JsonValue::push: expected array, got " + std::string(jsonTypeName(type())));
    auto& a = std::get<JsonArray>(m_data);
    a.push_back(std::move(value));
    return a.back();
}

// ---------------------------------------------------------------- parser

class JsonParser {
public:
    JsonParser(std::string_view text, const std::string& fileName, const JsonParseOptions& options)
        : m_text(text), m_file(std::make_shared<const std::string>(fileName)), m_options(options) {}

    JsonValue parseDocument() {
        if (m_text.size() >= 3 && m_text.substr(0, 3) == "\xEF\xBB\xBF") m_pos = 3;
        skipWhitespace();
        if (atEnd()) fail("expected a JSON value, got an empty document");
        JsonValue root = parseValue("", 1);
        skipWhitespace();
        if (!atEnd()) fail("expected end of document, got " + describeHere());
        return root;
    }

private:
    [[noreturn]] void fail(const std::string& problem) const { failAt(m_pos, problem); }

    [[noreturn]] void failAt(std::size_t pos, const std::string& problem) const {
        // Line and column from the offset: only computed on error.
        std::size_t line = 1;
        std::size_t lineStart = 0;
        for (std::size_t i = 0; i < pos && i < m_text.size(); ++i) {
            if (m_text[i] == '\n') {
                ++line;
                lineStart = i + 1;
            }
        }
        throw FileFormatError(*m_file, line, problem, pos - lineStart + 1);
    }

    void position(std::size_t pos, std::size_t& line, std::size_t& column) {
        // Incremental: values are visited in increasing offset order.
        for (; m_linePos < pos; ++m_linePos) {
            if (m_text[m_linePos] == '\n') {
                ++m_line;
                m_lineStart = m_linePos + 1;
            }
        }
        line = m_line;
        column = pos - m_lineStart + 1;
    }

    [[nodiscard]] bool atEnd() const noexcept { return m_pos >= m_text.size(); }

    std::string describeHere() const {
        if (atEnd()) return "end of document";
        const unsigned char c = static_cast<unsigned char>(m_text[m_pos]);
        if (c >= 0x20 && c < 0x7f) return std::string("'") + static_cast<char>(c) + "'";
        char buf[8];
        static const char* kHex = "0123456789abcdef";
        buf[0] = '0';
        buf[1] = 'x';
        buf[2] = kHex[c >> 4];
        buf[3] = kHex[c & 15];
        return "byte " + std::string(buf, 4);
    }

    void skipWhitespace() noexcept {
        while (m_pos < m_text.size()) {
            const char c = m_text[m_pos];
            if (c != ' ' && c != '\t' && c != '\n' && c != '\r') break;
            ++m_pos;
        }
    }

    JsonValue parseValue(const std::string& path, std::size_t depth) {
        if (atEnd()) fail("expected a value, got end of document");
        JsonValue v;
        position(m_pos, v.m_line, v.m_column);
        v.m_path = path;
        v.m_file = m_file;
        const char c = m_text[m_pos];
        switch (c) {
            case '{': parseObject(v, depth); break;
            case '[': parseArray(v, depth); break;
            case '"': v.m_data = parseString(); break;
            case 't': expectWord("true"); v.m_data = true; break;
            case 'f': expectWord("false"); v.m_data = false; break;
            case 'n': expectWord("null"); v.m_data = nullptr; break;
            default:
                if (c == '-' || (c >= '0' && c <= '9')) {
                    v.m_data = parseNumber();
                } else {
                    fail("expected a value, got " + describeHere());
                }
        }
        return v;
    }

    void expectWord(std::string_view word) {
        if (m_text.substr(m_pos, word.size()) != word) {
            fail("expected '" + std::string(word) + "', got " + describeHere());
        }
        m_pos += word.size();
        // "truex" must not pass as true followed by junk in a way that hides the problem.
        if (!atEnd()) {
            const char n = m_text[m_pos];
            if ((n >= 'a' && n <= 'z') || (n >= 'A' && n <= 'Z') || (n >= '0' && n <= '9')) {
                fail("expected a delimiter after '" + std::string(word) + "', got " + describeHere());
            }
        }
    }

    void checkDepth(std::size_t depth) {
        if (depth > m_options.maxDepth) {
            fail("expected nesting depth at most " + std::to_string(m_options.maxDepth) + ", got deeper");
        }
    }

    void parseObject(JsonValue& v, std::size_t depth) {
        checkDepth(depth);
        ++m_pos;  // '{'
        JsonObject members;
        skipWhitespace();
        if (!atEnd() && m_text[m_pos] == '}') {
            ++m_pos;
            v.m_data = std::move(members);
            return;
        }
        while (true) {
            skipWhitespace();
            if (atEnd() || m_text[m_pos] != '"') fail("expected a string key, got " + describeHere());
            const std::size_t keyPos = m_pos;
            std::string key = parseString();
            for (const auto& m : members) {
                if (m.first == key) failAt(keyPos, "expected unique keys, got '" + key + "' twice in " + v.where());
            }
            skipWhitespace();
            if (atEnd() || m_text[m_pos] != ':') fail("expected ':' after key '" + key + "', got " + describeHere());
            ++m_pos;
            skipWhitespace();
            JsonValue child = parseValue(childPath(v.m_path, key), depth + 1);
            members.emplace_back(std::move(key), std::move(child));
            skipWhitespace();
            if (atEnd()) fail("expected ',' or '}', got end of document");
            if (m_text[m_pos] == ',') {
                ++m_pos;
                continue;
            }
            if (m_text[m_pos] == '}') {
                ++m_pos;
                break;
            }
            fail("expected ',' or '}', got " + describeHere());
        }
        v.m_data = std::move(members);
    }

    void parseArray(JsonValue& v, std::size_t depth) {
        checkDepth(depth);
        ++m_pos;  // '['
        JsonArray elements;
        skipWhitespace();
        if (!atEnd() && m_text[m_pos] == ']') {
            ++m_pos;
            v.m_data = std::move(elements);
            return;
        }
        while (true) {
            skipWhitespace();
            elements.push_back(parseValue(indexPath(v.m_path, elements.size()), depth + 1));
            skipWhitespace();
            if (atEnd()) fail("expected ',' or ']', got end of document");
            if (m_text[m_pos] == ',') {
                ++m_pos;
                continue;
            }
            if (m_text[m_pos] == ']') {
                ++m_pos;
                break;
            }
            fail("expected ',' or ']', got " + describeHere());
        }
        v.m_data = std::move(elements);
    }

    double parseNumber() {
        // JSON grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
        const std::size_t start = m_pos;
        auto digit = [&](std::size_t p) { return p < m_text.size() && m_text[p] >= '0' && m_text[p] <= '9'; };
        std::size_t p = m_pos;
        if (m_text[p] == '-') ++p;
        if (!digit(p)) failAt(p, "expected a digit in number");
        if (m_text[p] == '0') {
            ++p;
            if (digit(p)) failAt(p, "expected no leading zeros in number");
        } else {
            while (digit(p)) ++p;
        }
        if (p < m_text.size() && m_text[p] == '.') {
            ++p;
            if (!digit(p)) failAt(p, "expected a digit after the decimal point");
            while (digit(p)) ++p;
        }
        if (p < m_text.size() && (m_text[p] == 'e' || m_text[p] == 'E')) {
            ++p;
            if (p < m_text.size() && (m_text[p] == '+' || m_text[p] == '-')) ++p;
            if (!digit(p)) failAt(p, "expected a digit in the exponent");
            while (digit(p)) ++p;
        }
        double value = 0.0;
        const auto [ptr, ec] = std::from_chars(m_text.data() + start, m_text.data() + p, value);
        if (ec == std::errc::result_out_of_range) {
            // Underflow to zero is harmless; overflow is not representable.
            const std::string_view digits = m_text.substr(start, p - start);
            if (!underflowsToZero(digits)) failAt(start, "expected a number that fits a double, got " + std::string(digits));
            value = 0.0;
        } else if (ec != std::errc() || ptr != m_text.data() + p) {
            failAt(start, "expected a number");
        }
        m_pos = p;
        return value;
    }

    /// For a number (JSON grammar) that std::from_chars reports out of range:
    /// true if it is below the smallest subnormal, false if above the largest
    /// double. from_chars does not say which and the exponent's sign alone
    /// cannot (1000…0e-1 overflows, 0.000…01 underflows); the decimal
    /// magnitude can: the value is 0.d… × 10^(magnitude + exponent) with a
    /// non-zero d, so it is below 1 exactly when that power is <= 0.
    static bool underflowsToZero(std::string_view number) noexcept {
        if (!number.empty() && number.front() == '-') number.remove_prefix(1);
        const std::size_t e = number.find_first_of("eE");
        const std::string_view mantissa = number.substr(0, e);
        long long exponent = 0;
        if (e != std::string_view::npos) {
            std::string_view digits = number.substr(e + 1);
            const bool negative = !digits.empty() && digits.front() == '-';
            if (!digits.empty() && (digits.front() == '-' || digits.front() == '+')) digits.remove_prefix(1);
            // Saturated: far beyond any double, and no overflow of the accumulator.
            for (const char c : digits) exponent = std::min(exponent * 10 + (c - '0'), 1'000'000'000LL);
            if (negative) exponent = -exponent;
        }
        const std::size_t point = mantissa.find('.');
        const std::size_t intLength = point == std::string_view::npos ? mantissa.size() : point;
        const std::size_t first = mantissa.find_first_not_of("0.");
        if (first == std::string_view::npos) return true;  // zero: never out of range
        const long long magnitude = first < intLength ? static_cast<long long>(intLength - first)
                                                      : -static_cast<long long>(first - intLength - 1);
        return magnitude + exponent <= 0;
    }

    static void appendUtf8(std::string& out, std::uint32_t cp) {
        if (cp < 0x80) {
            out += static_cast<char>(cp);
        } else if (cp < 0x800) {
            out += static_cast<char>(0xC0 | (cp >> 6));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            out += static_cast<char>(0xE0 | (cp >> 12));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (cp >> 18));
            out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        }
    }

    std::uint32_t parseHex4(std::size_t p) {
        if (p + 4 > m_text.size()) failAt(p, "expected 4 hex digits after \\u, got end of document");
        std::uint32_t cp = 0;
        for (std::size_t i = 0; i < 4; ++i) {
            const char c = m_text[p + i];
            std::uint32_t d;
            if (c >= '0' && c <= '9') {
                d = static_cast<std::uint32_t>(c - '0');
            } else if (c >= 'a' && c <= 'f') {
                d = static_cast<std::uint32_t>(c - 'a' + 10);
            } else if (c >= 'A' && c <= 'F') {
                d = static_cast<std::uint32_t>(c - 'A' + 10);
            } else {
                failAt(p + i, "expected 4 hex digits after \\u");
            }
            cp = cp * 16 + d;
        }
        return cp;
    }

    /// Length of the valid UTF-8 sequence at p, or 0.
    std::size_t utf8Length(std::size_t p) const noexcept {
        const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(m_text[i]); };
        const unsigned char c = byte(p);
        std::size_t n;
        std::uint32_t cp;
        if (c >= 0xC2 && c <= 0xDF) {
            n = 2;
            cp = c & 0x1Fu;
        } else if (c >= 0xE0 && c <= 0xEF) {
            n = 3;
            cp = c & 0x0Fu;
        } else if (c >= 0xF0 && c <= 0xF4) {
            n = 4;
            cp = c & 0x07u;
        } else {
            return 0;
        }
        if (p + n > m_text.size()) return 0;
        for (std::size_t i = 1; i < n; ++i) {
            if ((byte(p + i) & 0xC0u) != 0x80u) return 0;
            cp = (cp << 6) | (byte(p + i) & 0x3Fu);
        }
        // Overlong forms, surrogates and values past U+10FFFF are invalid.
        if ((n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000) || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
            return 0;
        }
        return n;
    }

    std::string parseString() {
        ++m_pos;  // opening quote
        std::string out;
        while (true) {
            if (atEnd()) fail("expected '\"' to close the string, got end of document");
            const unsigned char c = static_cast<unsigned char>(m_text[m_pos]);
            if (c == '"') {
                ++m_pos;
                return out;
            }
            if (c < 0x20) fail("expected no control characters in a string, got " + describeHere());
            if (c == '\\') {
                if (m_pos + 1 >= m_text.size()) fail("expected an escape after '\\', got end of document");
                const char e = m_text[m_pos + 1];
                switch (e) {
                    case '"': out += '"'; break;
                    case '\\': out += '\\'; break;
                    case '/': out += '/'; break;
                    case 'b': out += '\b'; break;
                    case 'f': out += '\f'; break;
                    case 'n': out += '\n'; break;
                    case 'r': out += '\r'; break;
                    case 't': out += '\t'; break;
                    case 'u': {
                        std::uint32_t cp = parseHex4(m_pos + 2);
                        std::size_t consumed = 6;
                        if (cp >= 0xDC00 && cp <= 0xDFFF) failAt(m_pos, "expected a high surrogate first, got a lone low surrogate");
                        if (cp >= 0xD800 && cp <= 0xDBFF) {
                            const std::size_t q = m_pos + 6;
                            if (q + 1 >= m_text.size() || m_text[q] != '\\' || m_text[q + 1] != 'u') {
                                failAt(m_pos, "expected a low surrogate \\uDC00-\\uDFFF after a high surrogate");
                            }
                            const std::uint32_t low = parseHex4(q + 2);
                            if (low < 0xDC00 || low > 0xDFFF) {
                                failAt(q, "expected a low surrogate \\uDC00-\\uDFFF after a high surrogate");
                            }
                            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
                            consumed = 12;
                        }
                        appendUtf8(out, cp);
                        m_pos += consumed;
                        continue;
                    }
                    default: ++m_pos; fail("expected a valid escape (\\\" \\\\ \\/ \\b \\f \\n \\r \\t \\u), got " + describeHere());
                }
                m_pos += 2;
                continue;
            }
            if (c < 0x80) {
                out += static_cast<char>(c);
                ++m_pos;
                continue;
            }
            const std::size_t n = utf8Length(m_pos);
            if (n == 0) fail("expected valid UTF-8 in a string, got " + describeHere());
            out.append(m_text.substr(m_pos, n));
            m_pos += n;
        }
    }

    std::string_view m_text;
    std::shared_ptr<const std::string> m_file;
    JsonParseOptions m_options;
    std::size_t m_pos = 0;
    // Incremental line tracking for value positions.
    std::size_t m_linePos = 0;
    std::size_t m_line = 1;
    std::size_t m_lineStart = 0;
};

JsonValue parseJson(std::string_view text, const std::string& fileName, const JsonParseOptions& options) {
    JsonParser parser(text, fileName, options);
    return parser.parseDocument();
}

JsonValue readJsonFile(const std::filesystem::path& file, const JsonParseOptions& options) {
    const std::string text = readTextFile(file);
    return parseJson(text, file.string(), options);
}

// ---------------------------------------------------------------- writer

namespace {

void writeString(std::string& out, const std::string& s) {
    out += '"';
    for (const char ch : s) {
        const unsigned char c = static_cast<unsigned char>(ch);
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\b': out += "\\b"; break;
            case '\f': out += "\\f"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (c < 0x20) {
                    static const char* kHex = "0123456789abcdef";
                    out += "\\u00";
                    out += kHex[c >> 4];
                    out += kHex[c & 15];
                } else {
                    out += ch;
                }
        }
    }
    out += '"';
}

void writeNumber(std::string& out, double d, int precision) {
    if (!std::isfinite(d)) throw std::invalid_argument("writeJson: expected a finite number, got nan or infinity");
    if (d == 0.0) d = 0.0;  // no "-0"
    char buf[64];
    std::to_chars_result r = precision < 0 ? std::to_chars(buf, buf + sizeof buf, d)
                                           : std::to_chars(buf, buf + sizeof buf, d, std::chars_format::general, precision);
    out.append(buf, r.ptr);
}

bool allScalars(const JsonArray& a) {
    for (const auto& e : a) {
        if (e.isArray() || e.isObject()) return false;
    }
    return true;
}

bool allScalarArrays(const JsonArray& a) {
    for (const auto& e : a) {
        if (!e.isArray() || !allScalars(e.asArray())) return false;
    }
    return true;
}

void writeValue(std::string& out, const JsonValue& v, const JsonWriteOptions& o, int level, bool compact) {
    const bool pretty = o.indent >= 0 && !compact;
    auto newline = [&](int lvl) {
        if (!pretty) return;
        out += '\n';
        out.append(static_cast<std::size_t>(lvl * o.indent), ' ');
    };
    switch (v.type()) {
        case JsonType::Null: out += "null"; break;
        case JsonType::Bool: out += v.asBool() ? "true" : "false"; break;
        case JsonType::Number: writeNumber(out, v.asNumber(), o.precision); break;
        case JsonType::String: writeString(out, v.asString()); break;
        case JsonType::Array: {
            const JsonArray& a = v.asArray();
            // Vectors and small matrices (rotation, transform) stay on one line.
            const bool inlineArray = compact || allScalars(a) || (allScalarArrays(a) && a.size() <= 4);
            out += '[';
            for (std::size_t i = 0; i < a.size(); ++i) {
                if (i) out += inlineArray && o.indent >= 0 ? ", " : ",";
                if (!inlineArray) newline(level + 1);
                writeValue(out, a[i], o, level + 1, inlineArray);
            }
            if (!inlineArray && !a.empty()) newline(level);
            out += ']';
            break;
        }
        case JsonType::Object: {
            const JsonObject& obj = v.asObject();
            out += '{';
            for (std::size_t i = 0; i < obj.size(); ++i) {
                if (i) out += compact && o.indent >= 0 ? ", " : ",";
                newline(level + 1);
                writeString(out, obj[i].first);
                out += pretty || (compact && o.indent >= 0) ? ": " : ":";
                writeValue(out, obj[i].second, o, level + 1, compact);
            }
            if (!obj.empty()) newline(level);
            out += '}';
            break;
        }
    }
}

}  // namespace

std::string writeJson(const JsonValue& value, const JsonWriteOptions& options) {
    std::string out;
    writeValue(out, value, options, 0, false);
    return out;
}

void writeJsonFile(const std::filesystem::path& file, const JsonValue& value, const JsonWriteOptions& options) {
    const std::string text = writeJson(value, options) + "\n";
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(file.string() + ": cannot create file");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) throw std::runtime_error(file.string() + ": write failed");
}

}  // namespace armrehab::core::io
