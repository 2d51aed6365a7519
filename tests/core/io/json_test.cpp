// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/io/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace armrehab::core::io {
namespace {

FileFormatError jsonError(const std::string& text, const JsonParseOptions& o = {}) {
    try {
        (void)parseJson(text, "doc.json", o);
    } catch (const FileFormatError& e) {
        return e;
    }
    ADD_FAILURE() << "expected FileFormatError for: " << text;
    return FileFormatError("none", 0, "none");
}

TEST(Json, parses_every_value_kind) {
    const JsonValue v = parseJson(R"( {"a": 1, "b": [true, false, null], "c": "x\ty", "d": -2.5e-3, "e": {}, "f": []} )",
                                  "doc.json");
    ASSERT_TRUE(v.isObject());
    EXPECT_EQ(v.size(), 6u);
    EXPECT_EQ(v.at("a").asNumber(), 1.0);
    EXPECT_TRUE(v.at("b").at(0).asBool());
    EXPECT_FALSE(v.at("b").at(1).asBool());
    EXPECT_TRUE(v.at("b").at(2).isNull());
    EXPECT_EQ(v.at("c").asString(), "x\ty");
    EXPECT_DOUBLE_EQ(v.at("d").asNumber(), -0.0025);
    EXPECT_TRUE(v.at("e").isObject());
    EXPECT_EQ(v.at("f").size(), 0u);
    EXPECT_EQ(v.at("b").at(2).path(), "b[2]");
    EXPECT_EQ(v.asObject()[0].first, "a");  // document order kept
}

TEST(Json, numbers_follow_the_json_grammar_exactly) {
    EXPECT_EQ(parseJson("0", "d").asNumber(), 0.0);
    EXPECT_EQ(parseJson("-0.5", "d").asNumber(), -0.5);
    EXPECT_EQ(parseJson("1E+2", "d").asNumber(), 100.0);
    EXPECT_EQ(parseJson("0.1", "d").asNumber(), 0.1);
    EXPECT_EQ(parseJson("1e-400", "d").asNumber(), 0.0);  // underflow is zero
    for (const char* bad : {"01", "+1", ".5", "1.", "1e", "1e+", "-", "--1", "0x10", "NaN", "Infinity", "1e400", "1.5.2"}) {
        const FileFormatError e = jsonError(bad);
        EXPECT_EQ(e.line(), 1u) << bad;
    }
}

TEST(Json, strings_decode_escapes_unicode_and_surrogate_pairs) {
    const JsonValue v = parseJson(R"(["\"\\\/\b\f\n\r\t", "\u00e9\u20AC", "\ud83d\ude00", "caf\u00E9 ok", "é€"])", "d");
    EXPECT_EQ(v.at(0).asString(), "\"\\/\b\f\n\r\t");
    EXPECT_EQ(v.at(1).asString(), "\xC3\xA9\xE2\x82\xAC");
    EXPECT_EQ(v.at(2).asString(), "\xF0\x9F\x98\x80");
    EXPECT_EQ(v.at(3).asString(), "caf\xC3\xA9 ok");
    EXPECT_EQ(v.at(4).asString(), "\xC3\xA9\xE2\x82\xAC");
}

TEST(Json, malformed_strings_are_rejected) {
    for (const std::string& bad : {std::string(R"("\ud83d")"), std::string(R"("\ude00")"), std::string(R"("\ud83d\u0041")"),
                                  std::string(R"("\u12")"), std::string(R"("\x")"), std::string("\"a\tb\""),
                                  std::string("\"abc"), std::string("\"\xC3\""), std::string("\"\xC0\xAF\""),
                                  std::string("\"\xED\xA0\x80\""), std::string("\"\xFF\"")}) {
        (void)jsonError(bad);
    }
}

TEST(Json, structural_errors_give_line_and_column) {
    FileFormatError e = jsonError("{\n  \"a\": 1,\n  \"b\" 2\n}");
    EXPECT_EQ(e.line(), 3u);
    EXPECT_EQ(e.column(), 7u);
    EXPECT_EQ(e.problem(), "expected ':' after key 'b', got '2'");
    EXPECT_EQ(std::string(e.what()), "doc.json:3:7: expected ':' after key 'b', got '2'");

    e = jsonError("[1, 2,]");
    EXPECT_EQ(e.column(), 7u);
    EXPECT_EQ(e.problem(), "expected a value, got ']'");
    EXPECT_EQ(jsonError("{\"a\":1,}").problem(), "expected a string key, got '}'");
    EXPECT_EQ(jsonError("").problem(), "expected a JSON value, got an empty document");
    EXPECT_EQ(jsonError("  \n ").problem(), "expected a JSON value, got an empty document");
    EXPECT_EQ(jsonError("{} x").problem(), "expected end of document, got 'x'");
    EXPECT_EQ(jsonError("[1 2]").problem(), "expected ',' or ']', got '2'");
    EXPECT_EQ(jsonError("{\"a\":1").problem(), "expected ',' or '}', got end of document");
    EXPECT_EQ(jsonError("tru").problem(), "expected 'true', got 't'");
    EXPECT_EQ(jsonError("truex").problem(), "expected a delimiter after 'true', got 'x'");
    EXPECT_EQ(jsonError("// c\n{}").problem(), "expected a value, got '/'");
    e = jsonError("{\"a\":1,\n\"a\":2}");
    EXPECT_EQ(e.line(), 2u);
    EXPECT_EQ(e.problem(), "expected unique keys, got 'a' twice in the document root");
}

TEST(Json, nesting_depth_is_limited) {
    const std::string ok = std::string(64, '[') + std::string(64, ']');
    EXPECT_NO_THROW((void)parseJson(ok, "d"));
    const std::string deep = std::string(65, '[') + std::string(65, ']');
    EXPECT_EQ(jsonError(deep).problem(), "expected nesting depth at most 64, got deeper");
    // Far deeper than any stack would allow without the limit.
    const std::string huge = std::string(1000000, '[');
    EXPECT_EQ(jsonError(huge).column(), 65u);
    JsonParseOptions o;
    o.maxDepth = 2;
    EXPECT_NO_THROW((void)parseJson("[[1]]", "d", o));
    (void)jsonError("[[[1]]]", o);
}

TEST(Json, typed_accessors_name_the_path_position_and_types) {
    const JsonValue v = parseJson("{\n \"subject\": {\"upper_arm_length_m\": \"0.3\"},\n \"m\": [[1,2],[3]]\n}", "meta.json");
    try {
        (void)v.at("subject").at("upper_arm_length_m").asNumber();
        FAIL();
    } catch (const FileFormatError& e) {
        EXPECT_EQ(std::string(e.what()), "meta.json:2:36: expected number at 'subject.upper_arm_length_m', got string");
    }
    try {
        (void)v.at("subject").at("forearm_length_m");
        FAIL();
    } catch (const FileFormatError& e) {
        EXPECT_EQ(e.problem(), "missing key 'forearm_length_m' at 'subject'");
        EXPECT_EQ(e.line(), 2u);
    }
    try {
        (void)v.at("m").at(1).at(1);
        FAIL();
    } catch (const FileFormatError& e) {
        EXPECT_EQ(e.problem(), "expected at least 2 elements at 'm[1]', got 1");
    }
    EXPECT_THROW((void)v.asArray(), FileFormatError);
    EXPECT_THROW((void)v.at("m").at(0).at(0).asString(), FileFormatError);
    EXPECT_THROW((void)v.at("m").at(0).at("x"), FileFormatError);
    EXPECT_EQ(v.at("m").at(0).at(1).asInteger(0, 10), 2);
    EXPECT_THROW((void)v.at("m").at(0).at(1).asInteger(3, 10), FileFormatError);
    EXPECT_THROW((void)parseJson("2.5", "d").asInteger(0, 10), FileFormatError);
    EXPECT_EQ(v.find("nope"), nullptr);
    EXPECT_TRUE(v.contains("m"));
}

TEST(Json, writer_round_trips_exactly) {
    JsonValue v = JsonValue::object();
    v.set("format", "armrehab-session");
    v.set("version", 1);
    v.set("pi", 3.141592653589793);
    v.set("tiny", 1.2345678901234567e-300);
    v.set("neg", -0.0);
    v.set("s", "quote\" back\\ nl\n ctl\x01 \xC3\xA9");
    JsonValue m = JsonValue::array();
    for (int r = 0; r < 3; ++r) {
        JsonValue row = JsonValue::array();
        for (int c = 0; c < 3; ++c) row.push(r == c ? 1.0 : 0.1 * (r - c));
        m.push(row);
    }
    v.set("R", m);
    v.set("flags", JsonArray{true, false, nullptr});
    v.set("nested", JsonObject{{"a", JsonObject{{"b", JsonArray{}}}}});
    for (int indent : {-1, 0, 2, 4}) {
        const std::string text = writeJson(v, {indent, -1});
        const JsonValue back = parseJson(text, "w");
        EXPECT_EQ(back, v) << text;
    }
    const std::string pretty = writeJson(v);
    EXPECT_NE(pretty.find("\"R\": [[1, -0.1, -0.2], [0.1, 1, -0.1], [0.2, 0.1, 1]]"), std::string::npos) << pretty;
    EXPECT_NE(pretty.find("\"neg\": 0,"), std::string::npos);
    EXPECT_NE(pretty.find("\\u0001"), std::string::npos);
    JsonValue bad = JsonValue::array();
    bad.push(std::nan(""));
    EXPECT_THROW((void)writeJson(bad), std::invalid_argument);
    JsonValue set = v;
    set.set("version", 2);
    EXPECT_EQ(set.at("version").asNumber(), 2.0);
    EXPECT_EQ(set.size(), v.size());
}

// Random byte mutations of a valid document: a value or a FileFormatError,
// nothing else; the error position lies inside the document.
TEST(JsonFuzz, random_mutations_give_a_value_or_a_file_format_error) {
    const std::string valid = R"({
  "format": "armrehab-session", "version": 1,
  "subject": {"upper_arm_length_m": 0.32, "forearm_length_m": 0.25, "side": "right"},
  "T_ee_w": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]],
  "name": "Jos\u00e9 \ud83d\ude00", "x": [true, false, null, -1.5e-3]
})";
    std::mt19937 rng(99);
    const std::string alphabet = "{}[]\",:\\u0123456789eE+-.truefalsn \n\t\xC3\xA9\xED\xF0";
    int ok = 0;
    int errors = 0;
    for (int iter = 0; iter < 4000; ++iter) {
        std::string text = valid;
        const int mutations = 1 + static_cast<int>(rng() % 4);
        for (int m = 0; m < mutations; ++m) {
            if (text.empty()) break;
            const std::size_t at = rng() % text.size();
            switch (rng() % 5) {
                case 0: text[at] = alphabet[rng() % alphabet.size()]; break;
                case 1: text.erase(at, 1 + rng() % 6); break;
                case 2: text.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
                case 3: text.resize(at); break;
                default: text[at] = static_cast<char>(rng() % 256); break;
            }
        }
        try {
            const JsonValue v = parseJson(text, "fuzz.json");
            ++ok;
            // Whatever parsed must survive a write/parse round trip.
            EXPECT_EQ(parseJson(writeJson(v), "again"), v);
        } catch (const FileFormatError& e) {
            ++errors;
            EXPECT_GE(e.line(), 1u);
            EXPECT_GE(e.column(), 1u);
        }
    }
    EXPECT_GT(ok, 100);
    EXPECT_GT(errors, 1000);
}

}  // namespace
}  // namespace armrehab::core::io
