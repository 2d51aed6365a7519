// SPDX-License-Identifier: GPL-3.0-or-later
#include "fuzz_targets.h"

#include "core/io/csv_reader.h"
#include "core/io/csv_writer.h"
#include "core/io/json.h"
#include "core/session/session_io.h"
#include "devices/robot/robot_protocol.h"
#include "devices/shimmer/shimmer_capture.h"
#include "devices/shimmer/shimmer_capture_decoder.h"
#include "devices/shimmer/shimmer_protocol.h"

#include <locale.h>  // newlocale, strtod_l: a C-locale oracle whatever the process locale (Qt sets it)
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace armrehab::devices::fuzz {
namespace {

void checkAt(bool ok, int line) {
    if (ok) return;
    std::fprintf(stderr, "fuzz_targets.cpp:%d: invariant violated\n", line);
    std::abort();
}
#define check(cond) checkAt((cond), __LINE__)

// ---------------------------------------------------------------- session readers

using core::io::FileFormatError;
using core::io::JsonValue;

/// Lines of `text` as the readers count them (every '\n' starts a new one).
std::size_t lineCount(std::string_view text) {
    return 1 + static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

/// The contract of every reader's failure: a std::exception whose message
/// names the file; a FileFormatError starts with "FILE:" and points into the text.
void checkReaderError(const std::exception& e, std::string_view text, const std::string& fileName) {
    const std::string what = e.what();
    check(!what.empty());
    check(what.find(fileName) != std::string::npos);
    if (const auto* f = dynamic_cast<const FileFormatError*>(&e)) {
        check(f->file() == fileName);
        check(what.rfind(fileName + ":", 0) == 0);
        check(!f->problem().empty());
        check(f->line() <= lineCount(text));
    }
}

/// Runs one reader: its value, or std::nullopt after checking the error it threw.
template <typename Read>
auto tryRead(std::string_view text, const std::string& fileName, Read&& read) -> std::optional<decltype(read())> {
    try {
        return read();
    } catch (const std::exception& e) {
        checkReaderError(e, text, fileName);
    } catch (...) {
        std::fprintf(stderr, "fuzz_targets.cpp: %s reader threw something that is not a std::exception\n",
                     fileName.c_str());
        std::abort();
    }
    return std::nullopt;
}

/// An independent number reader: glibc's strtod in the C locale.
double strtodC(const std::string& token) {
    static const locale_t kC = newlocale(LC_ALL_MASK, "C", static_cast<locale_t>(nullptr));
    check(kC != static_cast<locale_t>(nullptr));
    return strtod_l(token.c_str(), nullptr, kC);
}

/// Byte offsets of the line starts, to map (line, column) back into the text.
std::vector<std::size_t> lineStarts(std::string_view text) {
    std::vector<std::size_t> starts{0};
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\n') starts.push_back(i + 1);
    }
    return starts;
}

/// The JSON number token at 1-based (line, column).
std::string numberTokenAt(std::string_view text, const std::vector<std::size_t>& starts, std::size_t line,
                          std::size_t column) {
    check(line >= 1 && line <= starts.size() && column >= 1);
    const std::size_t offset = starts[line - 1] + column - 1;
    check(offset < text.size());
    const std::size_t end = text.find_first_not_of("+-.eE0123456789", offset);
    return std::string(text.substr(offset, end == std::string_view::npos ? std::string_view::npos : end - offset));
}

/// Every number of a parsed document has the value strtod gives its text (an
/// overflow must have been an error, an underflow reads as strtod's 0 or
/// subnormal), and every value knows where it came from.
void checkJsonNumbers(const JsonValue& v, std::string_view text, const std::vector<std::size_t>& starts) {
    check(v.line() >= 1 && v.column() >= 1);
    switch (v.type()) {
        case core::io::JsonType::Number: {
            const double expected = strtodC(numberTokenAt(text, starts, v.line(), v.column()));
            check(std::isfinite(expected));
            check(v.asNumber() == expected);
            break;
        }
        case core::io::JsonType::Array:
            for (const JsonValue& e : v.asArray()) checkJsonNumbers(e, text, starts);
            break;
        case core::io::JsonType::Object:
            for (const auto& member : v.asObject()) checkJsonNumbers(member.second, text, starts);
            break;
        default: break;
    }
}

/// A document that parses is written by writeJson (pretty and on one line) to
/// text that parses to an equal document and is written identically again.
void checkJsonRoundTrip(const JsonValue& doc, const std::string& fileName, const core::io::JsonParseOptions& parse) {
    for (const int indent : {2, -1}) {
        const core::io::JsonWriteOptions write{indent, -1};
        const std::string text = core::io::writeJson(doc, write);
        const JsonValue again = core::io::parseJson(text, fileName, parse);
        check(again == doc);
        check(core::io::writeJson(again, write) == text);
    }
}

void fuzzJson(std::string_view text, const std::string& fileName, const core::io::JsonParseOptions& options) {
    const auto doc = tryRead(text, fileName, [&] { return core::io::parseJson(text, fileName, options); });
    if (!doc) return;
    checkJsonNumbers(*doc, text, lineStarts(text));
    checkJsonRoundTrip(*doc, fileName, options);
}

/// A parse error about a number that does not fit a double points at a
/// number that really overflows.
void checkJsonOverflowError(std::string_view text, const std::string& fileName) {
    try {
        (void)core::io::parseJson(text, fileName);
    } catch (const FileFormatError& e) {
        if (e.problem().rfind("expected a number that fits a double", 0) != 0) return;
        const double value = strtodC(numberTokenAt(text, lineStarts(text), e.line(), e.column()));
        check(std::isinf(value));
    } catch (const std::exception&) {
        // Checked by fuzzJson already.
    }
}

bool isRotation(const Eigen::Matrix3d& R) {
    return R.allFinite() && (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-9 &&
           std::abs(R.determinant() - 1.0) <= 1e-9;
}

bool isInterval(const core::TimeInterval& iv) {
    return std::isfinite(iv.tStartS) && std::isfinite(iv.tEndS) && iv.tStartS < iv.tEndS;
}

/// What parseSessionMeta promises (session_io.h).
void checkMetaContract(const core::SessionMeta& m) {
    check(m.upperArmLengthM > core::kMinUpperArmLengthM && m.upperArmLengthM < core::kMaxUpperArmLengthM);
    check(m.forearmLengthM > core::kMinForearmLengthM && m.forearmLengthM < core::kMaxForearmLengthM);
    check(m.side == core::ArmSide::Right || m.side == core::ArmSide::Left);
    check(isRotation(m.T_ee_w.linear()));
    check(m.T_ee_w.translation().allFinite());
    check(m.T_ee_w.matrix().row(3) == Eigen::RowVector4d(0, 0, 0, 1));
    check(isRotation(m.R_e_acc));
    check(isRotation(m.R_r_m_dock));
    check(isRotation(m.R_r_s0_ref));
    check(isInterval(m.margDock));
    check(isInterval(m.referencePose));
    check(m.margDock.tEndS <= m.referencePose.tStartS);
    if (m.exercise) {
        const core::ExerciseInfo& e = *m.exercise;
        check(std::isfinite(e.startS) && e.startS >= m.referencePose.tEndS);
        check(e.center_r.allFinite());
        // The roulette's geometry is required; other kinds have it or leave the zero default.
        const bool roulette = e.kind == "roulette";
        check(e.radiusM > 0.0 ? e.radiusM < 2.0 : (!roulette && e.radiusM == 0.0));
        check(e.targets >= 1 ? e.targets <= 1000 : (!roulette && e.targets == 0));
        check(e.movements >= 1 ? e.movements <= 100000 : (!roulette && e.movements == 0));
    }
}

bool near(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).cwiseAbs().maxCoeff() <= 1e-12; }

/// A meta that parses is written by sessionMetaToJson + writeJson (what
/// writeSession and the recorder do) to a meta.json that parses back to it.
void checkMetaRoundTrip(const core::SessionMeta& m, const std::string& fileName) {
    const std::string text = core::io::writeJson(core::sessionMetaToJson(m));
    const core::SessionMeta b = core::parseSessionMeta(core::io::parseJson(text, fileName));
    check(b.upperArmLengthM == m.upperArmLengthM && b.forearmLengthM == m.forearmLengthM && b.side == m.side);
    check(near(b.T_ee_w.matrix(), m.T_ee_w.matrix()));
    check(near(b.R_e_acc, m.R_e_acc) && near(b.R_r_m_dock, m.R_r_m_dock) && near(b.R_r_s0_ref, m.R_r_s0_ref));
    check(b.margDock.tStartS == m.margDock.tStartS && b.margDock.tEndS == m.margDock.tEndS);
    check(b.referencePose.tStartS == m.referencePose.tStartS && b.referencePose.tEndS == m.referencePose.tEndS);
    check(b.exercise.has_value() == m.exercise.has_value());
    if (m.exercise) {
        const core::ExerciseInfo& x = *m.exercise;
        const core::ExerciseInfo& y = *b.exercise;
        check(x.kind == y.kind && x.startS == y.startS && x.center_r == y.center_r && x.radiusM == y.radiusM &&
              x.targets == y.targets && x.movements == y.movements);
    }
}

void fuzzMeta(std::string_view text, const std::string& fileName) {
    const auto doc = tryRead(text, fileName, [&] { return core::io::parseJson(text, fileName); });
    if (!doc) return;
    checkJsonNumbers(*doc, text, lineStarts(text));
    checkJsonRoundTrip(*doc, fileName, {});
    const auto meta = tryRead(text, fileName, [&] { return core::parseSessionMeta(*doc); });
    if (!meta) return;
    checkMetaContract(*meta);
    checkMetaRoundTrip(*meta, fileName);
}

/// CSV text as core's writer formats it (exact round trip), header first.
template <typename Samples, typename Row>
std::string streamText(const char* header, const Samples& samples, Row&& row) {
    std::string out = header;
    out += '\n';
    for (const auto& s : samples) {
        bool first = true;
        for (const double v : row(s)) {
            if (!first) out += ',';
            first = false;
            core::io::appendNumber(out, v, {});
        }
        out += '\n';
    }
    return out;
}

/// What every stream reader promises: >= 1 sample, finite strictly increasing t.
template <typename Samples>
void checkTimes(const Samples& samples) {
    check(!samples.empty());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        check(std::isfinite(samples[i].t));
        check(i == 0 || samples[i].t > samples[i - 1].t);
    }
}

void fuzzRobot(std::string_view text, const std::string& fileName) {
    const auto samples = tryRead(text, fileName, [&] { return core::parseRobotCsv(text, fileName); });
    if (!samples) return;
    checkTimes(*samples);
    for (const core::RobotSample& s : *samples) {
        check(s.p_r_ee.allFinite());
        check(s.q_r_ee.coeffs().allFinite() && std::abs(s.q_r_ee.norm() - 1.0) <= 1e-12);
        check(isRotation(s.T_r_ee().linear()));
    }
    const std::string again = streamText("t,px,py,pz,qw,qx,qy,qz", *samples, [](const core::RobotSample& s) {
        return std::vector<double>{s.t, s.p_r_ee.x(), s.p_r_ee.y(), s.p_r_ee.z(),
                                   s.q_r_ee.w(), s.q_r_ee.x(), s.q_r_ee.y(), s.q_r_ee.z()};
    });
    const auto back = core::parseRobotCsv(again, fileName);
    check(back.size() == samples->size());
    for (std::size_t i = 0; i < back.size(); ++i) {
        const core::RobotSample& a = (*samples)[i];
        check(back[i].t == a.t && back[i].p_r_ee == a.p_r_ee);
        check((back[i].q_r_ee.coeffs() - a.q_r_ee.coeffs()).cwiseAbs().maxCoeff() <= 1e-15);
    }
}

void fuzzArmAcc(std::string_view text, const std::string& fileName) {
    const auto samples = tryRead(text, fileName, [&] { return core::parseArmAccCsv(text, fileName); });
    if (!samples) return;
    checkTimes(*samples);
    for (const core::AccSample& s : *samples) check(s.accMPerS2.allFinite());
    const std::string again = streamText("t,ax,ay,az", *samples, [](const core::AccSample& s) {
        return std::vector<double>{s.t, s.accMPerS2.x(), s.accMPerS2.y(), s.accMPerS2.z()};
    });
    const auto back = core::parseArmAccCsv(again, fileName);
    check(back.size() == samples->size());
    for (std::size_t i = 0; i < back.size(); ++i) {
        check(back[i].t == (*samples)[i].t && back[i].accMPerS2 == (*samples)[i].accMPerS2);
    }
}

void fuzzShoulderMarg(std::string_view text, const std::string& fileName) {
    const auto samples = tryRead(text, fileName, [&] { return core::parseShoulderMargCsv(text, fileName); });
    if (!samples) return;
    checkTimes(*samples);
    for (const core::MargSample& s : *samples) {
        check(s.accMPerS2.allFinite() && s.gyrRadPerS.allFinite() && s.magUT.allFinite());
    }
    const std::string again =
        streamText("t,ax,ay,az,gx,gy,gz,mx,my,mz", *samples, [](const core::MargSample& s) {
            return std::vector<double>{s.t, s.accMPerS2.x(), s.accMPerS2.y(), s.accMPerS2.z(),
                                       s.gyrRadPerS.x(), s.gyrRadPerS.y(), s.gyrRadPerS.z(),
                                       s.magUT.x(), s.magUT.y(), s.magUT.z()};
        });
    const auto back = core::parseShoulderMargCsv(again, fileName);
    check(back.size() == samples->size());
    for (std::size_t i = 0; i < back.size(); ++i) {
        const core::MargSample& a = (*samples)[i];
        check(back[i].t == a.t && back[i].accMPerS2 == a.accMPerS2 && back[i].gyrRadPerS == a.gyrRadPerS &&
              back[i].magUT == a.magUT);
    }
}

bool sameOrBothNan(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

/// Header names the writer can reproduce (it neither quotes nor escapes).
bool plainName(const std::string& name) {
    return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) { return c > ' ' && c < 0x7f; });
}

void fuzzCsv(std::string_view text, const std::string& fileName, const core::io::CsvReadOptions& options) {
    const auto table = tryRead(text, fileName, [&] { return core::io::parseCsv(text, fileName, options); });
    if (!table) return;
    const std::size_t cols = table->cols();
    check(cols >= 1);
    if (!options.columns.empty()) {
        check(cols == options.columns.size());
        for (std::size_t c = 0; c < cols; ++c) check(table->columns[c] == options.columns[c].name);
    }
    check(table->values.size() == table->rows() * cols);
    check(table->rows() >= options.minRows);
    const std::size_t lines = lineCount(text);
    for (std::size_t r = 0; r < table->rows(); ++r) {
        check(table->lineOfRow[r] >= 2 && table->lineOfRow[r] <= lines);
        check(r == 0 || table->lineOfRow[r] > table->lineOfRow[r - 1]);
        for (std::size_t c = 0; c < cols; ++c) {
            const bool nanOk = !options.columns.empty() && options.columns[c].allowNan;
            check(std::isfinite(table->at(r, c)) || (nanOk && std::isnan(table->at(r, c))));
        }
    }
    if (!options.strictlyIncreasing.empty()) {
        const std::size_t t = table->columnIndex(options.strictlyIncreasing);
        for (std::size_t r = 0; r < table->rows(); ++r) {
            check(!std::isnan(table->at(r, t)));
            check(r == 0 || table->at(r, t) > table->at(r - 1, t));
        }
    }
    // Written back by core's number formatter, the table reads back identically.
    if (!std::all_of(table->columns.begin(), table->columns.end(), plainName)) return;
    std::string again;
    for (std::size_t c = 0; c < cols; ++c) again += (c ? "," : "") + table->columns[c];
    again += '\n';
    for (std::size_t r = 0; r < table->rows(); ++r) {
        for (std::size_t c = 0; c < cols; ++c) {
            if (c) again += ',';
            core::io::appendNumber(again, table->at(r, c), {});
        }
        again += '\n';
    }
    const core::io::CsvTable back = core::io::parseCsv(again, fileName, options);
    check(back.columns == table->columns && back.rows() == table->rows());
    for (std::size_t i = 0; i < back.values.size(); ++i) check(sameOrBothNan(back.values[i], table->values[i]));
}

}  // namespace

int shimmerParserOne(const std::uint8_t* data, std::size_t size) {
    using namespace shimmer;
    if (size < 1) return 0;
    const std::uint8_t mode = data[0];
    const std::span<const std::uint8_t> body(data + 1, size - 1);

    // 1. The stream decoder with the §8 layout (or auto layout), any CRC mode, any chunking.
    StreamDecoder decoder;
    decoder.setCrcBytes(mode & 0x03);
    decoder.setAckHint(static_cast<StreamDecoder::AckHint>((mode >> 2) % 3));
    if (mode & 0x10) {
        InquiryInfo info;
        info.divider = 640;
        info.channels = {0x00, 0x01, 0x02, 0x03, 0x0A, 0x0B, 0x0C, 0x07, 0x09, 0x08};
        decoder.setLayout(makeLayout(info, (mode & 0x20) ? 2 : 3, MagLayout::Dlhc), 640);
    }
    const std::size_t chunk = 1 + (mode >> 6) * 7;
    std::vector<StreamEvent> events;
    for (std::size_t i = 0; i < body.size(); i += chunk) decoder.feed(body.subspan(i, std::min(chunk, body.size() - i)), events);
    decoder.finish(events);
    const StreamStats& st = decoder.stats();
    check(st.bytesIn == body.size());
    check(st.skippedBytes <= st.bytesIn);
    check(decoder.pendingBytes() == 0);  // finish() leaves nothing behind
    std::uint64_t lastTicks = 0;
    bool first = true;
    for (const StreamEvent& ev : events) {
        if (ev.kind == StreamEvent::Kind::Response && ev.opcode == op::kInquiryRsp) first = true;  // a new layout restarts time
        if (ev.kind != StreamEvent::Kind::Packet) continue;
        check(first || ev.ticks > lastTicks);  // unwrapped time never goes back
        lastTicks = ev.ticks;
        first = false;
    }

    // 2. Boundary parsers: either a value or std::invalid_argument, nothing else.
    try {
        const InquiryInfo info = parseInquiry(body);
        check(serializeInquiry(info) == std::vector<std::uint8_t>(body.begin(), body.end()));
    } catch (const std::invalid_argument&) {
    }
    if (body.size() >= kCalibrationBlockBytes) {
        const auto block = parseCalibrationBlock(body.first(kCalibrationBlockBytes), static_cast<CalSensor>(mode % 4));
        if (block) {
            try {
                const AppliedCalibration cal(*block);
                (void)cal.apply({static_cast<std::int32_t>(mode), -1, 4095});
            } catch (const std::invalid_argument&) {
            }
        }
    }
    try {
        const auto records = parseCapture(body);
        (void)decodeCapture(records);
    } catch (const std::invalid_argument&) {
    }
    return 0;
}

int robotParserOne(const std::uint8_t* data, std::size_t size) {
    using namespace robot;
    ParseError err = ParseError::None;
    const auto m = parseMessage(std::span<const std::uint8_t>(data, size), &err);
    check(m.has_value() == (err == ParseError::None));
    if (!m) return 0;
    // What parses re-serialises to something that parses to the same bytes again.
    const auto once = serializeMessage(*m);
    const auto again = parseMessage(once);
    check(again.has_value());
    check(serializeMessage(*again) == once);
    check(again->seq == m->seq && again->type() == m->type());
    return 0;
}

int sessionReadersOne(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const std::uint8_t selector = data[0];
    // The bytes are text to the readers; char may be signed, the bytes are unchanged.
    const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    core::io::CsvReadOptions csv;
    if ((selector & 0x08) == 0) csv.strictlyIncreasing = "t";
    csv.minRows = (selector & 0x10) != 0 ? 1 : 0;
    // The readers' own errors were checked in tryRead; anything escaping here
    // comes from a round trip through core's writers, which must not fail.
    try {
        switch (selector % 8) {
            case 0: fuzzMeta(text, "meta.json"); break;
            case 1: fuzzRobot(text, "robot.csv"); break;
            case 2: fuzzArmAcc(text, "arm_acc.csv"); break;
            case 3: fuzzShoulderMarg(text, "shoulder_marg.csv"); break;
            case 4: fuzzCsv(text, "fuzz.csv", csv); break;
            case 5:
                fuzzJson(text, "fuzz.json", {});
                checkJsonOverflowError(text, "fuzz.json");
                break;
            case 6:
                csv.columns = {{"t", false}, {"a", true}, {"b", false}};
                fuzzCsv(text, "fuzz.csv", csv);
                break;
            default: fuzzJson(text, "fuzz.json", {static_cast<std::size_t>(selector / 8)}); break;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz_targets.cpp: round trip threw: %s\n", e.what());
        std::abort();
    }
    return 0;
}

}  // namespace armrehab::devices::fuzz
