// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small, strict JSON (RFC 8259) reader and writer, STL only. Used for
// meta.json (../shared/spec/session-format.md), simulator scenarios and the
// `rom` output.
//
// Strict means: one value per document (whitespace around it only), no
// comments, no trailing commas, no duplicate object keys, no control
// characters in strings, valid UTF-8, numbers in JSON grammar that fit a
// double, lone UTF-16 surrogates rejected, nesting limited (default 64).
// Errors are FileFormatError with "FILE:LINE:COLUMN: problem".
//
// Values remember where they came from (file, line, column, path such as
// `subject.upper_arm_length_m` or `T_ee_w[1][2]`), so the typed accessors can
// say "meta.json:4:30: expected number at 'subject.upper_arm_length_m', got
// string".

#include "core/io/csv_reader.h"  // FileFormatError

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace armrehab::core::io {

class JsonValue;
using JsonArray = std::vector<JsonValue>;
/// Members in document order (keys are unique in parsed documents).
using JsonObject = std::vector<std::pair<std::string, JsonValue>>;

enum class JsonType { Null, Bool, Number, String, Array, Object };

/// "null", "bool", "number", "string", "array", "object".
const char* jsonTypeName(JsonType type) noexcept;

/// A JSON value. Default-constructed: null.
class JsonValue {
public:
    JsonValue() = default;
    JsonValue(std::nullptr_t) {}                            // NOLINT: implicit by design
    JsonValue(bool b) : m_data(b) {}                        // NOLINT
    JsonValue(double d) : m_data(d) {}                      // NOLINT
    JsonValue(int i) : m_data(static_cast<double>(i)) {}    // NOLINT
    JsonValue(std::string s) : m_data(std::move(s)) {}      // NOLINT
    JsonValue(const char* s) : m_data(std::string(s)) {}    // NOLINT
    JsonValue(JsonArray a) : m_data(std::move(a)) {}        // NOLINT
    JsonValue(JsonObject o) : m_data(std::move(o)) {}       // NOLINT

    static JsonValue array() { return JsonValue(JsonArray{}); }
    static JsonValue object() { return JsonValue(JsonObject{}); }

    [[nodiscard]] JsonType type() const noexcept { return static_cast<JsonType>(m_data.index()); }
    [[nodiscard]] bool isNull() const noexcept { return type() == JsonType::Null; }
    [[nodiscard]] bool isBool() const noexcept { return type() == JsonType::Bool; }
    [[nodiscard]] bool isNumber() const noexcept { return type() == JsonType::Number; }
    [[nodiscard]] bool isString() const noexcept { return type() == JsonType::String; }
    [[nodiscard]] bool isArray() const noexcept { return type() == JsonType::Array; }
    [[nodiscard]] bool isObject() const noexcept { return type() == JsonType::Object; }

    // Typed accessors. @throws FileFormatError "expected T at 'path', got U".
    [[nodiscard]] bool asBool() const;
    [[nodiscard]] double asNumber() const;
    /// A number that is an integer in [lo, hi]. @throws FileFormatError otherwise.
    [[nodiscard]] long long asInteger(long long lo, long long hi) const;
    [[nodiscard]] const std::string& asString() const;
    [[nodiscard]] const JsonArray& asArray() const;
    [[nodiscard]] const JsonObject& asObject() const;

    /// Member `key` of an object. @throws FileFormatError if this is not an
    /// object ("expected object at ...") or the key is missing
    /// ("missing key 'k' at 'path'").
    [[nodiscard]] const JsonValue& at(std::string_view key) const;
    /// Element `index` of an array. @throws FileFormatError if not an array or out of range.
    [[nodiscard]] const JsonValue& at(std::size_t index) const;
    /// Member `key`, or nullptr if absent. @throws FileFormatError if this is not an object.
    [[nodiscard]] const JsonValue* find(std::string_view key) const;
    [[nodiscard]] bool contains(std::string_view key) const { return find(key) != nullptr; }
    /// Elements of an array / members of an object; 0 for scalars.
    [[nodiscard]] std::size_t size() const noexcept;

    // Building (for writers). set() replaces an existing key.
    JsonValue& set(std::string key, JsonValue value);
    JsonValue& push(JsonValue value);

    // Origin, for messages.
    /// Path from the document root: "" for the root, "a.b[2]".
    [[nodiscard]] const std::string& path() const noexcept { return m_path; }
    /// Path for messages: "'a.b[2]'" or "the document root".
    [[nodiscard]] std::string where() const;
    [[nodiscard]] std::size_t line() const noexcept { return m_line; }
    [[nodiscard]] std::size_t column() const noexcept { return m_column; }
    [[nodiscard]] const std::string& fileName() const noexcept;

    /// Throws FileFormatError at this value's position: "PROBLEM".
    [[noreturn]] void fail(const std::string& problem) const;
    /// Throws FileFormatError "expected WHAT at 'path', got TYPE".
    [[noreturn]] void failExpected(const std::string& what) const;

    friend bool operator==(const JsonValue& a, const JsonValue& b) { return a.m_data == b.m_data; }

private:
    friend class JsonParser;
    std::variant<std::nullptr_t, bool, double, std::string, JsonArray, JsonObject> m_data;
    std::string m_path;
    std::shared_ptr<const std::string> m_file;
    std::size_t m_line = 0;
    std::size_t m_column = 0;
};

struct JsonParseOptions {
    std::size_t maxDepth = 64;  ///< maximum nesting of arrays/objects (the root counts 1)
};

/// Parses a whole document. `fileName` appears in messages.
/// @throws FileFormatError with line and column (1-based, column in bytes).
JsonValue parseJson(std::string_view text, const std::string& fileName, const JsonParseOptions& options = {});

/// Reads and parses a file. @throws FileFormatError (also if unreadable).
JsonValue readJsonFile(const std::filesystem::path& file, const JsonParseOptions& options = {});

struct JsonWriteOptions {
    int indent = 2;  ///< spaces per level; negative: everything on one line
    /// Significant digits for numbers; negative: shortest exact round trip.
    int precision = -1;
};

/// Serialises `value`. Arrays holding only scalars are written on one line
/// (matrices stay readable). @throws std::invalid_argument for NaN/infinity.
std::string writeJson(const JsonValue& value, const JsonWriteOptions& options = {});

/// Writes `value` to `file` (with a final newline).
/// @throws std::runtime_error naming the file if it cannot be written.
void writeJsonFile(const std::filesystem::path& file, const JsonValue& value, const JsonWriteOptions& options = {});

}  // namespace armrehab::core::io
