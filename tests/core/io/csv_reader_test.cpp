// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/io/csv_reader.h"
#include "core/io/csv_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

namespace armrehab::core::io {
namespace {

namespace fs = std::filesystem;

CsvReadOptions tOptions(std::vector<CsvColumn> cols, bool increasing = true) {
    CsvReadOptions o;
    o.columns = std::move(cols);
    if (increasing) o.strictlyIncreasing = "t";
    return o;
}

/// Runs parseCsv and returns the FileFormatError it must throw.
FileFormatError parseError(const std::string& text, const CsvReadOptions& options) {
    try {
        (void)parseCsv(text, "x.csv", options);
    } catch (const FileFormatError& e) {
        return e;
    }
    ADD_FAILURE() << "expected FileFormatError for:\n" << text;
    return FileFormatError("none", 0, "none");
}

TEST(CsvReader, reads_requested_columns_in_requested_order_and_ignores_extra_ones) {
    const std::string text = "t,junk,b,a\n0,hello,2,1\n0.5,x,4.5,-3e-2\n";
    const CsvTable t = parseCsv(text, "x.csv", tOptions({{"t"}, {"a"}, {"b"}}));
    ASSERT_EQ(t.rows(), 2u);
    ASSERT_EQ(t.cols(), 3u);
    EXPECT_EQ(t.columns, (std::vector<std::string>{"t", "a", "b"}));
    EXPECT_DOUBLE_EQ(t.at(0, 0), 0.0);
    EXPECT_DOUBLE_EQ(t.at(0, 1), 1.0);
    EXPECT_DOUBLE_EQ(t.at(0, 2), 2.0);
    EXPECT_DOUBLE_EQ(t.at(1, 0), 0.5);
    EXPECT_DOUBLE_EQ(t.at(1, 1), -0.03);
    EXPECT_DOUBLE_EQ(t.at(1, 2), 4.5);
    EXPECT_EQ(t.lineOfRow, (std::vector<std::size_t>{2, 3}));
    EXPECT_EQ(t.columnIndex("b"), 2u);
    EXPECT_EQ(t.column("a"), (std::vector<double>{1.0, -0.03}));
    EXPECT_THROW((void)t.columnIndex("junk"), std::out_of_range);
}

TEST(CsvReader, empty_column_list_reads_every_header_column) {
    const CsvTable t = parseCsv("x,y\n1,2\n3,4\n", "x.csv", {});
    EXPECT_EQ(t.columns, (std::vector<std::string>{"x", "y"}));
    EXPECT_EQ(t.values, (std::vector<double>{1, 2, 3, 4}));
}

TEST(CsvReader, tolerates_crlf_bom_trailing_empty_lines_missing_final_newline_and_plus_sign) {
    const CsvReadOptions o = tOptions({{"t"}, {"v"}});
    for (const std::string& text : {std::string("t,v\r\n0,1\r\n1,+2\r\n"), std::string("\xEF\xBB\xBFt,v\n0,1\n1,2\n\n\n"),
                                   std::string("t,v\n0,1\n1,2"), std::string("t,v\n0 , 1\n1,\t2\n\r\n")}) {
        const CsvTable t = parseCsv(text, "x.csv", o);
        ASSERT_EQ(t.rows(), 2u) << text;
        EXPECT_DOUBLE_EQ(t.at(1, 0), 1.0);
        EXPECT_DOUBLE_EQ(t.at(1, 1), 2.0);
    }
}

TEST(CsvReader, nan_is_accepted_only_where_the_caller_allows_it) {
    const std::string text = "t,q\n0,nan\n1,NaN\n2,0.5\n";
    const CsvTable t = parseCsv(text, "x.csv", tOptions({{"t"}, {"q", true}}));
    EXPECT_TRUE(std::isnan(t.at(0, 1)));
    EXPECT_TRUE(std::isnan(t.at(1, 1)));
    EXPECT_DOUBLE_EQ(t.at(2, 1), 0.5);
    const FileFormatError e = parseError(text, tOptions({{"t"}, {"q"}}));
    EXPECT_EQ(e.line(), 2u);
    EXPECT_EQ(e.problem(), "column 'q': expected a number, got 'nan'");
    // NaN in an unread extra column is not checked.
    EXPECT_EQ(parseCsv(text, "x.csv", tOptions({{"t"}})).rows(), 3u);
}

TEST(CsvReader, missing_file_names_the_file) {
    const fs::path p = fs::temp_directory_path() / "armrehab_no_such_file_42.csv";
    try {
        (void)readCsv(p, {});
        FAIL() << "no error";
    } catch (const FileFormatError& e) {
        EXPECT_EQ(e.file(), p.string());
        EXPECT_EQ(e.line(), 0u);
        EXPECT_NE(std::string(e.what()).find("cannot open file"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos);
    }
    EXPECT_THROW((void)readCsv(fs::temp_directory_path(), {}), FileFormatError);
}

TEST(CsvReader, empty_file_is_an_error_on_line_1) {
    for (const std::string& text : {std::string(""), std::string("\n"), std::string("\r\n\r\n")}) {
        const FileFormatError e = parseError(text, {});
        EXPECT_EQ(e.line(), 1u);
        EXPECT_EQ(e.problem(), "expected a header line, got an empty file");
    }
    EXPECT_EQ(std::string(parseError("", {}).what()), "x.csv:1: expected a header line, got an empty file");
}

TEST(CsvReader, missing_column_is_named) {
    const FileFormatError e = parseError("t,px,py\n0,1,2\n", tOptions({{"t"}, {"px"}, {"pz"}}));
    EXPECT_EQ(e.line(), 1u);
    EXPECT_EQ(e.problem(), "missing column 'pz' (header: t,px,py)");
}

TEST(CsvReader, duplicated_required_column_is_an_error) {
    const FileFormatError e = parseError("t,a,a\n0,1,2\n", tOptions({{"t"}, {"a"}}));
    EXPECT_EQ(e.line(), 1u);
    EXPECT_NE(e.problem().find("more than once"), std::string::npos);
}

TEST(CsvReader, non_numeric_cell_names_line_column_and_cell) {
    const FileFormatError e = parseError("t,a\n0,1\n1,abc\n", tOptions({{"t"}, {"a"}}));
    EXPECT_EQ(e.line(), 3u);
    EXPECT_EQ(e.problem(), "column 'a': expected a number, got 'abc'");
    EXPECT_EQ(std::string(e.what()), "x.csv:3: column 'a': expected a number, got 'abc'");
    for (const char* bad : {"", "1.0x", "inf", "-infinity", "0x10", "1,5", "+", "+-1", "--1", "1e400"}) {
        const std::string text = std::string("t,a,b\n0,1,2\n1,") + bad + ",3\n";
        const FileFormatError e2 = parseError(text, tOptions({{"t"}, {"a"}, {"b"}}));
        EXPECT_EQ(e2.line(), 3u) << bad;
    }
}

TEST(CsvReader, wrong_field_count_reports_expected_and_actual) {
    FileFormatError e = parseError("t,a,b\n0,1,2\n1,2\n2,3,4\n", tOptions({{"t"}, {"a"}}));
    EXPECT_EQ(e.line(), 3u);
    EXPECT_EQ(e.problem(), "expected 3 fields, got 2");
    e = parseError("t,a,b\n0,1,2,3\n", tOptions({{"t"}, {"a"}}));
    EXPECT_EQ(e.line(), 2u);
    EXPECT_EQ(e.problem(), "expected 3 fields, got 4");
}

TEST(CsvReader, empty_line_inside_the_data_is_an_error) {
    const FileFormatError e = parseError("t,a\n0,1\n\n1,2\n", tOptions({{"t"}, {"a"}}));
    EXPECT_EQ(e.line(), 3u);
    EXPECT_EQ(e.problem(), "expected 2 fields, got an empty line");
}

TEST(CsvReader, truncated_last_line_is_reported_as_truncated) {
    FileFormatError e = parseError("t,a,b\n0,1,2\n1,2", tOptions({{"t"}, {"a"}, {"b"}}));
    EXPECT_EQ(e.line(), 3u);
    EXPECT_EQ(e.problem(), "truncated last line: expected 3 fields, got 2");
    // Truncated inside a requested column that is missing altogether.
    e = parseError("t,a,b\n0,1,2\n1,", tOptions({{"t"}, {"a"}, {"b"}}));
    EXPECT_EQ(e.line(), 3u);
    EXPECT_EQ(e.problem(), "truncated last line: expected 3 fields, got 2");
}

TEST(CsvReader, non_increasing_time_is_an_error_when_asked_for) {
    const std::string text = "t,a\n0,1\n0.5,1\n0.5,2\n";
    const FileFormatError e = parseError(text, tOptions({{"t"}, {"a"}}));
    EXPECT_EQ(e.line(), 4u);
    EXPECT_EQ(e.problem(), "column 't': expected a value greater than 0.5 (line 3), got 0.5");
    EXPECT_EQ(parseCsv(text, "x.csv", tOptions({{"t"}, {"a"}}, false)).rows(), 3u);
    const FileFormatError d = parseError("t,a\n1,1\n0.9,1\n", tOptions({{"t"}, {"a"}}));
    EXPECT_EQ(d.line(), 3u);
    // NaN in the time column is never allowed, even if the column allows NaN.
    CsvReadOptions o = tOptions({{"t", true}, {"a"}});
    EXPECT_EQ(parseError("t,a\n0,1\nnan,1\n", o).line(), 3u);
    // The increasing column must be one of the requested ones: a caller bug.
    CsvReadOptions bad;
    bad.columns = {{"a"}};
    bad.strictlyIncreasing = "t";
    EXPECT_THROW((void)parseCsv(text, "x.csv", bad), std::invalid_argument);
}

TEST(CsvReader, min_rows_is_enforced) {
    CsvReadOptions o = tOptions({{"t"}});
    o.minRows = 1;
    const FileFormatError e = parseError("t\n", o);
    EXPECT_EQ(e.problem(), "expected at least 1 data row(s), got 0");
    o.minRows = 0;
    EXPECT_EQ(parseCsv("t\n", "x.csv", o).rows(), 0u);
}

TEST(CsvWriter, writes_what_the_reader_reads_back_exactly) {
    const fs::path p = fs::temp_directory_path() / ("armrehab_csv_writer_" + std::to_string(::getpid()) + ".csv");
    std::mt19937_64 rng(7);
    std::normal_distribution<double> n(0.0, 3.0);
    std::vector<std::vector<double>> rows;
    {
        CsvWriter w(p, {"t", "a", "b"});
        for (int i = 0; i < 500; ++i) {
            rows.push_back({i * 0.01, n(rng), n(rng) * 1e-7});
            w.writeRow(rows.back());
        }
        w.writeRow({5.0, std::nan(""), -0.0});
        w.close();
        EXPECT_EQ(w.rowsWritten(), 501u);
    }
    CsvReadOptions o = tOptions({{"t"}, {"a", true}, {"b"}});
    const CsvTable t = readCsv(p, o);
    ASSERT_EQ(t.rows(), 501u);
    for (std::size_t r = 0; r < 500; ++r) {
        for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(t.at(r, c), rows[r][c]);
    }
    EXPECT_TRUE(std::isnan(t.at(500, 1)));
    fs::remove(p);
}

TEST(CsvWriter, fixed_and_significant_precision) {
    std::string s;
    appendNumber(s, 3.14159265, {4, true});
    s += ' ';
    appendNumber(s, 0.000123456, {3, false});
    s += ' ';
    appendNumber(s, -0.00001, {3, true});
    s += ' ';
    appendNumber(s, std::nan(""), {});
    EXPECT_EQ(s, "3.1416 0.000123 0.000 nan");
    EXPECT_THROW(appendNumber(s, INFINITY, {}), std::invalid_argument);
    EXPECT_THROW(CsvWriter("/nonexistent_dir_armrehab/x.csv", {"t"}), std::runtime_error);
}

// Robustness: random byte-level mutations of a valid file must give either a
// table or FileFormatError — never a crash, hang or another exception type.
TEST(CsvReaderFuzz, random_mutations_give_a_table_or_a_file_format_error) {
    std::string valid = "t,ax,ay,az,extra\n";
    for (int i = 0; i < 40; ++i) {
        valid += std::to_string(i * 0.01) + ",0.1," + std::to_string(-i * 0.5) + ",9.81,nan\n";
    }
    const CsvReadOptions o = tOptions({{"t"}, {"ax", true}, {"ay"}, {"az"}});
    std::mt19937 rng(12345);
    const std::string alphabet = "0123456789,.-+eE\r\n naNinf\xEF\xBB\xBF\t;x";
    int ok = 0;
    int errors = 0;
    for (int iter = 0; iter < 3000; ++iter) {
        std::string text = valid;
        const int mutations = 1 + static_cast<int>(rng() % 6);
        for (int m = 0; m < mutations; ++m) {
            if (text.empty()) break;
            const std::size_t at = rng() % text.size();
            switch (rng() % 5) {
                case 0: text[at] = alphabet[rng() % alphabet.size()]; break;
                case 1: text.erase(at, 1 + rng() % 8); break;
                case 2: text.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
                case 3: text.resize(at); break;
                default: text[at] = static_cast<char>(rng() % 256); break;
            }
        }
        try {
            const CsvTable t = parseCsv(text, "fuzz.csv", o);
            ++ok;
            EXPECT_EQ(t.values.size(), t.rows() * 4);
            for (std::size_t r = 1; r < t.rows(); ++r) EXPECT_GT(t.at(r, 0), t.at(r - 1, 0));
        } catch (const FileFormatError& e) {
            ++errors;
            EXPECT_EQ(std::string(e.what()).rfind("fuzz.csv", 0), 0u);
        }
    }
    // Both outcomes must occur, or the mutations are not exercising the parser.
    EXPECT_GT(ok, 50);
    EXPECT_GT(errors, 500);
}

}  // namespace
}  // namespace armrehab::core::io
