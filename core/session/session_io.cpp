// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/session/session_io.h"

#include "core/io/csv_writer.h"

#include <Eigen/SVD>

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace armrehab::core {

namespace {

using io::FileFormatError;
using io::JsonValue;

std::string formatNumber(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
    return std::string(buf, r.ptr);
}

double positiveNumberIn(const JsonValue& v, double lo, double hi, const char* what) {
    const double d = v.asNumber();
    if (!(d > lo && d < hi)) {
        v.fail(std::string("expected ") + what + " in (" + formatNumber(lo) + ", " + formatNumber(hi) + ") m at " +
               v.where() + ", got " + formatNumber(d));
    }
    return d;
}

Eigen::MatrixXd readMatrix(const JsonValue& v, int rows, int cols) {
    const std::string shape = std::to_string(rows) + "x" + std::to_string(cols);
    if (!v.isArray()) v.failExpected("a " + shape + " matrix (array of rows)");
    if (v.size() != static_cast<std::size_t>(rows)) {
        v.fail("expected a " + shape + " matrix at " + v.where() + ", got " + std::to_string(v.size()) + " rows");
    }
    Eigen::MatrixXd m(rows, cols);
    for (int r = 0; r < rows; ++r) {
        const JsonValue& row = v.at(static_cast<std::size_t>(r));
        if (!row.isArray()) row.failExpected("a row of " + std::to_string(cols) + " numbers");
        if (row.size() != static_cast<std::size_t>(cols)) {
            row.fail("expected " + std::to_string(cols) + " numbers at " + row.where() + ", got " +
                     std::to_string(row.size()));
        }
        for (int c = 0; c < cols; ++c) m(r, c) = row.at(static_cast<std::size_t>(c)).asNumber();
    }
    return m;
}

/// Nearest rotation (polar decomposition), after checking it is close to one.
Eigen::Matrix3d checkedRotation(const JsonValue& v, const Eigen::Matrix3d& R, double tolerance) {
    const double orthoError = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    const double det = R.determinant();
    if (!(orthoError <= tolerance)) {
        v.fail("expected a rotation matrix at " + v.where() + " (orthonormal within " + formatNumber(tolerance) +
               "), got max |R^T R - I| = " + formatNumber(orthoError));
    }
    if (!(std::abs(det - 1.0) <= tolerance)) {
        v.fail("expected a rotation matrix at " + v.where() + " (det +1), got det " + formatNumber(det));
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
    return svd.matrixU() * svd.matrixV().transpose();
}

Eigen::Matrix3d readRotation(const JsonValue& v, double tolerance) {
    const Eigen::Matrix3d R = readMatrix(v, 3, 3);
    return checkedRotation(v, R, tolerance);
}

Eigen::Isometry3d readRigidTransform(const JsonValue& v, const MetaTolerances& tol) {
    const Eigen::Matrix4d T = readMatrix(v, 4, 4);
    const Eigen::RowVector4d bottom = T.row(3);
    const double rowError = (bottom - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff();
    if (!(rowError <= tol.transformRow)) {
        v.fail("expected a rigid transform at " + v.where() + " (last row 0 0 0 1), got last row " +
               formatNumber(bottom(0)) + " " + formatNumber(bottom(1)) + " " + formatNumber(bottom(2)) + " " +
               formatNumber(bottom(3)));
    }
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.linear() = checkedRotation(v, T.topLeftCorner<3, 3>(), tol.rotation);
    out.translation() = T.topRightCorner<3, 1>();
    return out;
}

TimeInterval readInterval(const JsonValue& obj) {
    TimeInterval iv;
    iv.tStartS = obj.at("t_start").asNumber();
    iv.tEndS = obj.at("t_end").asNumber();
    if (!(iv.tStartS < iv.tEndS)) {
        obj.at("t_end").fail("expected t_end > t_start (" + formatNumber(iv.tStartS) + ") at " +
                             obj.at("t_end").where() + ", got " + formatNumber(iv.tEndS));
    }
    return iv;
}

JsonValue matrixJson(const Eigen::MatrixXd& m) {
    JsonValue rows = JsonValue::array();
    for (int r = 0; r < m.rows(); ++r) {
        JsonValue row = JsonValue::array();
        for (int c = 0; c < m.cols(); ++c) row.push(m(r, c));
        rows.push(std::move(row));
    }
    return rows;
}

}  // namespace

SessionMeta parseSessionMeta(const JsonValue& doc, const MetaTolerances& tol) {
    SessionMeta meta;
    (void)doc.asObject();
    if (const JsonValue* f = doc.find("format"); f != nullptr && f->asString() != "armrehab-session") {
        f->fail("expected format \"armrehab-session\" at 'format', got \"" + f->asString() + "\"");
    }
    if (const JsonValue* v = doc.find("version"); v != nullptr) {
        const double version = v->asNumber();
        if (version != 1.0) v->fail("expected version 1 at 'version', got " + formatNumber(version));
    }
    const JsonValue& subject = doc.at("subject");
    meta.upperArmLengthM =
        positiveNumberIn(subject.at("upper_arm_length_m"), kMinUpperArmLengthM, kMaxUpperArmLengthM, "upper-arm length");
    meta.forearmLengthM =
        positiveNumberIn(subject.at("forearm_length_m"), kMinForearmLengthM, kMaxForearmLengthM, "forearm length");
    const JsonValue& side = subject.at("side");
    const auto parsedSide = armSideFromString(side.asString());
    if (!parsedSide) side.fail("expected \"right\" or \"left\" at 'subject.side', got \"" + side.asString() + "\"");
    meta.side = *parsedSide;

    meta.T_ee_w = readRigidTransform(doc.at("T_ee_w"), tol);
    meta.R_e_acc = readRotation(doc.at("R_e_acc"), tol.rotation);

    const JsonValue& dock = doc.at("marg_dock");
    meta.margDock = readInterval(dock);
    meta.R_r_m_dock = readRotation(dock.at("R_r_m"), tol.rotation);

    const JsonValue& ref = doc.at("reference_pose");
    meta.referencePose = readInterval(ref);
    meta.R_r_s0_ref = readRotation(ref.at("R_r_s0"), tol.rotation);
    if (meta.margDock.tEndS > meta.referencePose.tStartS) {
        ref.at("t_start").fail("expected reference_pose.t_start >= marg_dock.t_end (" +
                               formatNumber(meta.margDock.tEndS) + "), got " +
                               formatNumber(meta.referencePose.tStartS));
    }

    if (const JsonValue* q = ref.find("q_rad"); q != nullptr && !q->isNull()) {
        if (!q->isArray()) q->failExpected("an array of 5 joint angles (rad)");
        if (q->size() != 5) q->fail("expected 5 joint angles at " + q->where() + ", got " + std::to_string(q->size()));
        Eigen::Matrix<double, 5, 1> qv;
        for (std::size_t i = 0; i < 5; ++i) {
            const JsonValue& e = q->at(i);
            qv[static_cast<Eigen::Index>(i)] = e.asNumber();
            if (!(std::abs(qv[static_cast<Eigen::Index>(i)]) <= 1.6)) {
                e.fail("expected a joint angle in [-1.6, 1.6] rad at " + e.where() + ", got " +
                       formatNumber(qv[static_cast<Eigen::Index>(i)]) + " (degrees instead of radians?)");
            }
        }
        meta.referenceQRad = qv;
    }
    if (const JsonValue* mr = doc.find("mag_rotation"); mr != nullptr && !mr->isNull()) {
        meta.magRotation = readInterval(*mr);
    }
    if (const JsonValue* mc = doc.find("marg_calibration"); mc != nullptr && !mc->isNull()) {
        (void)mc->asObject();
        MargCalibrationInfo info;
        const auto vec3 = [](const JsonValue& v, double limit, const char* unit) {
            if (!v.isArray()) v.failExpected("an array of 3 numbers");
            if (v.size() != 3) v.fail("expected 3 numbers at " + v.where() + ", got " + std::to_string(v.size()));
            Eigen::Vector3d out;
            for (std::size_t i = 0; i < 3; ++i) {
                const JsonValue& e = v.at(i);
                out[static_cast<Eigen::Index>(i)] = e.asNumber();
                if (!(std::abs(out[static_cast<Eigen::Index>(i)]) <= limit)) {
                    e.fail("expected |value| <= " + formatNumber(limit) + " " + unit + " at " + e.where() + ", got " +
                           formatNumber(out[static_cast<Eigen::Index>(i)]));
                }
            }
            return out;
        };
        if (const JsonValue* h = mc->find("mag_hard_iron_uT")) info.magHardIronUT = vec3(*h, 1000.0, "uT");
        if (const JsonValue* g = mc->find("gyro_bias_rad_s")) info.gyroBiasRadPerS = vec3(*g, 1.0, "rad/s");
        if (const JsonValue* w = mc->find("mag_soft_iron")) {
            const Eigen::Matrix3d S = readMatrix(*w, 3, 3);
            const double det = S.determinant();
            if (!(std::abs(det) > 1e-3) || !S.allFinite()) {
                w->fail("expected an invertible soft-iron matrix at " + w->where() + ", got det " + formatNumber(det));
            }
            info.magSoftIron = S;
        }
        meta.margCalibration = info;
    }

    if (const JsonValue* ex = doc.find("exercise"); ex != nullptr && !ex->isNull()) {
        ExerciseInfo info;
        info.kind = ex->at("kind").asString();
        const JsonValue& start = ex->at("start");
        info.startS = start.asNumber();
        if (info.startS < meta.referencePose.tEndS) {
            start.fail("expected exercise.start >= reference_pose.t_end (" + formatNumber(meta.referencePose.tEndS) +
                       "), got " + formatNumber(info.startS));
        }
        // The roulette's geometry is needed for segmentation; other kinds may omit it.
        const bool roulette = info.kind == "roulette";
        if (const JsonValue* c = roulette ? &ex->at("center_r") : ex->find("center_r"); c != nullptr) {
            if (!c->isArray()) c->failExpected("an array of 3 numbers");
            if (c->size() != 3) {
                c->fail("expected 3 numbers at " + c->where() + ", got " + std::to_string(c->size()));
            }
            info.center_r = Eigen::Vector3d(c->at(std::size_t{0}).asNumber(), c->at(std::size_t{1}).asNumber(),
                                            c->at(std::size_t{2}).asNumber());
        }
        if (const JsonValue* r = roulette ? &ex->at("radius_m") : ex->find("radius_m"); r != nullptr) {
            info.radiusM = r->asNumber();
            if (!(info.radiusM > 0.0 && info.radiusM < 2.0)) {
                r->fail("expected radius in (0, 2) m at " + r->where() + ", got " + formatNumber(info.radiusM));
            }
        }
        if (const JsonValue* n = roulette ? &ex->at("targets") : ex->find("targets"); n != nullptr) {
            info.targets = static_cast<int>(n->asInteger(1, 1000));
        }
        if (const JsonValue* n = roulette ? &ex->at("movements") : ex->find("movements"); n != nullptr) {
            info.movements = static_cast<int>(n->asInteger(1, 100000));
        }
        meta.exercise = info;
    }
    return meta;
}

SessionMeta readSessionMeta(const std::filesystem::path& file, const MetaTolerances& tolerances) {
    return parseSessionMeta(io::readJsonFile(file), tolerances);
}

JsonValue sessionMetaToJson(const SessionMeta& meta) {
    JsonValue doc = JsonValue::object();
    doc.set("format", "armrehab-session");
    doc.set("version", 1);
    JsonValue subject = JsonValue::object();
    subject.set("upper_arm_length_m", meta.upperArmLengthM);
    subject.set("forearm_length_m", meta.forearmLengthM);
    subject.set("side", std::string(toString(meta.side)));
    doc.set("subject", std::move(subject));
    doc.set("T_ee_w", matrixJson(meta.T_ee_w.matrix()));
    doc.set("R_e_acc", matrixJson(meta.R_e_acc));
    JsonValue dock = JsonValue::object();
    dock.set("t_start", meta.margDock.tStartS);
    dock.set("t_end", meta.margDock.tEndS);
    dock.set("R_r_m", matrixJson(meta.R_r_m_dock));
    doc.set("marg_dock", std::move(dock));
    JsonValue ref = JsonValue::object();
    ref.set("t_start", meta.referencePose.tStartS);
    ref.set("t_end", meta.referencePose.tEndS);
    ref.set("R_r_s0", matrixJson(meta.R_r_s0_ref));
    if (meta.referenceQRad) {
        JsonValue q = JsonValue::array();
        for (int i = 0; i < 5; ++i) q.push((*meta.referenceQRad)[i]);
        ref.set("q_rad", std::move(q));
    }
    doc.set("reference_pose", std::move(ref));
    if (meta.magRotation) {
        JsonValue mr = JsonValue::object();
        mr.set("t_start", meta.magRotation->tStartS);
        mr.set("t_end", meta.magRotation->tEndS);
        doc.set("mag_rotation", std::move(mr));
    }
    if (meta.margCalibration) {
        const MargCalibrationInfo& c = *meta.margCalibration;
        JsonValue mc = JsonValue::object();
        if (c.magHardIronUT) mc.set("mag_hard_iron_uT", io::JsonArray{c.magHardIronUT->x(), c.magHardIronUT->y(), c.magHardIronUT->z()});
        if (c.magSoftIron) mc.set("mag_soft_iron", matrixJson(*c.magSoftIron));
        if (c.gyroBiasRadPerS) {
            mc.set("gyro_bias_rad_s", io::JsonArray{c.gyroBiasRadPerS->x(), c.gyroBiasRadPerS->y(), c.gyroBiasRadPerS->z()});
        }
        doc.set("marg_calibration", std::move(mc));
    }
    if (meta.exercise) {
        const ExerciseInfo& e = *meta.exercise;
        JsonValue ex = JsonValue::object();
        ex.set("kind", e.kind);
        // Other kinds may lack the roulette's geometry; the reader leaves it at the
        // defaults (zero), which must not be written, as zero is outside the
        // accepted ranges and the file would not read back.
        const bool roulette = e.kind == "roulette";
        if (roulette || !e.center_r.isZero(0.0)) {
            ex.set("center_r", io::JsonArray{e.center_r.x(), e.center_r.y(), e.center_r.z()});
        }
        if (roulette || e.radiusM != 0.0) ex.set("radius_m", e.radiusM);
        if (roulette || e.targets != 0) ex.set("targets", e.targets);
        if (roulette || e.movements != 0) ex.set("movements", e.movements);
        ex.set("start", e.startS);
        doc.set("exercise", std::move(ex));
    }
    return doc;
}

// ---------------------------------------------------------------- streams

namespace {

io::CsvTable parseStream(std::string_view text, const std::string& fileName, std::initializer_list<const char*> names) {
    io::CsvReadOptions o;
    for (const char* n : names) o.columns.push_back({n, false});
    o.strictlyIncreasing = "t";
    o.minRows = 1;
    return io::parseCsv(text, fileName, o);
}

}  // namespace

std::vector<RobotSample> parseRobotCsv(std::string_view text, const std::string& fileName) {
    const io::CsvTable t = parseStream(text, fileName, {"t", "px", "py", "pz", "qw", "qx", "qy", "qz"});
    std::vector<RobotSample> out(t.rows());
    for (std::size_t r = 0; r < t.rows(); ++r) {
        const auto v = t.row(r);
        RobotSample& s = out[r];
        s.t = v[0];
        s.p_r_ee = Eigen::Vector3d(v[1], v[2], v[3]);
        Eigen::Quaterniond q(v[4], v[5], v[6], v[7]);
        const double norm = q.norm();
        if (!(std::abs(norm - 1.0) <= kQuaternionNormTolerance)) {
            throw FileFormatError(fileName, t.lineOfRow[r],
                                  "expected a unit quaternion qw,qx,qy,qz (norm 1 +- " +
                                      formatNumber(kQuaternionNormTolerance) + "), got norm " + formatNumber(norm));
        }
        q.coeffs() /= norm;
        s.q_r_ee = q;
    }
    return out;
}

std::vector<AccSample> parseArmAccCsv(std::string_view text, const std::string& fileName) {
    const io::CsvTable t = parseStream(text, fileName, {"t", "ax", "ay", "az"});
    std::vector<AccSample> out(t.rows());
    for (std::size_t r = 0; r < t.rows(); ++r) {
        const auto v = t.row(r);
        out[r].t = v[0];
        out[r].accMPerS2 = Eigen::Vector3d(v[1], v[2], v[3]);
    }
    return out;
}

std::vector<MargSample> parseShoulderMargCsv(std::string_view text, const std::string& fileName) {
    const io::CsvTable t = parseStream(text, fileName, {"t", "ax", "ay", "az", "gx", "gy", "gz", "mx", "my", "mz"});
    std::vector<MargSample> out(t.rows());
    for (std::size_t r = 0; r < t.rows(); ++r) {
        const auto v = t.row(r);
        MargSample& s = out[r];
        s.t = v[0];
        s.accMPerS2 = Eigen::Vector3d(v[1], v[2], v[3]);
        s.gyrRadPerS = Eigen::Vector3d(v[4], v[5], v[6]);
        s.magUT = Eigen::Vector3d(v[7], v[8], v[9]);
    }
    return out;
}

// The file readers name the path as given, like io::readCsv.
std::vector<RobotSample> readRobotCsv(const std::filesystem::path& file) {
    return parseRobotCsv(io::readTextFile(file), file.string());
}

std::vector<AccSample> readArmAccCsv(const std::filesystem::path& file) {
    return parseArmAccCsv(io::readTextFile(file), file.string());
}

std::vector<MargSample> readShoulderMargCsv(const std::filesystem::path& file) {
    return parseShoulderMargCsv(io::readTextFile(file), file.string());
}

SessionData readSession(const std::filesystem::path& dir, const MetaTolerances& tolerances) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
        throw FileFormatError(dir.string(), 0, "expected a session folder, got " +
                                                   std::string(std::filesystem::exists(dir, ec) ? "a file" : "nothing"));
    }
    SessionData s;
    s.meta = readSessionMeta(dir / "meta.json", tolerances);
    s.robot = readRobotCsv(dir / "robot.csv");
    s.armAcc = readArmAccCsv(dir / "arm_acc.csv");
    s.shoulderMarg = readShoulderMargCsv(dir / "shoulder_marg.csv");
    return s;
}

// ---------------------------------------------------------------- streaming readers

namespace {

io::CsvReadOptions streamOptions(std::initializer_list<const char*> names) {
    io::CsvReadOptions o;
    for (const char* n : names) o.columns.push_back({n, false});
    o.strictlyIncreasing = "t";
    o.minRows = 1;
    return o;
}

}  // namespace

RobotCsvStream::RobotCsvStream(const std::filesystem::path& file)
    : m_reader(file, streamOptions({"t", "px", "py", "pz", "qw", "qx", "qy", "qz"})) {}

bool RobotCsvStream::next(RobotSample& s) {
    if (!m_reader.next()) return false;
    const auto v = m_reader.row();
    s.t = v[0];
    s.p_r_ee = Eigen::Vector3d(v[1], v[2], v[3]);
    Eigen::Quaterniond q(v[4], v[5], v[6], v[7]);
    const double norm = q.norm();
    if (!(std::abs(norm - 1.0) <= kQuaternionNormTolerance)) {
        throw FileFormatError(m_reader.fileName(), m_reader.line(),
                              "expected a unit quaternion qw,qx,qy,qz (norm 1 +- " +
                                  formatNumber(kQuaternionNormTolerance) + "), got norm " + formatNumber(norm));
    }
    q.coeffs() /= norm;
    s.q_r_ee = q;
    return true;
}

ArmAccCsvStream::ArmAccCsvStream(const std::filesystem::path& file)
    : m_reader(file, streamOptions({"t", "ax", "ay", "az"})) {}

bool ArmAccCsvStream::next(AccSample& s) {
    if (!m_reader.next()) return false;
    const auto v = m_reader.row();
    s.t = v[0];
    s.accMPerS2 = Eigen::Vector3d(v[1], v[2], v[3]);
    return true;
}

ShoulderMargCsvStream::ShoulderMargCsvStream(const std::filesystem::path& file)
    : m_reader(file, streamOptions({"t", "ax", "ay", "az", "gx", "gy", "gz", "mx", "my", "mz"})) {}

bool ShoulderMargCsvStream::next(MargSample& s) {
    if (!m_reader.next()) return false;
    const auto v = m_reader.row();
    s.t = v[0];
    s.accMPerS2 = Eigen::Vector3d(v[1], v[2], v[3]);
    s.gyrRadPerS = Eigen::Vector3d(v[4], v[5], v[6]);
    s.magUT = Eigen::Vector3d(v[7], v[8], v[9]);
    return true;
}

// ---------------------------------------------------------------- writing

namespace {

template <typename Samples>
void checkIncreasing(const Samples& samples, const char* name) {
    for (std::size_t i = 1; i < samples.size(); ++i) {
        if (!(samples[i].t > samples[i - 1].t)) {
            throw std::invalid_argument(std::string("writeSession: expected strictly increasing t in ") + name +
                                        ", got " + formatNumber(samples[i].t) + " after " +
                                        formatNumber(samples[i - 1].t) + " at sample " + std::to_string(i));
        }
    }
}

}  // namespace

void writeSession(const std::filesystem::path& dir, const SessionData& session, const SessionWriteOptions& options) {
    const JsonValue metaJson = sessionMetaToJson(session.meta);
    try {
        (void)parseSessionMeta(io::parseJson(io::writeJson(metaJson), "meta.json"));
    } catch (const FileFormatError& e) {
        throw std::invalid_argument(std::string("writeSession: invalid meta: ") + e.problem());
    }
    checkIncreasing(session.robot, "robot");
    checkIncreasing(session.armAcc, "arm_acc");
    checkIncreasing(session.shoulderMarg, "shoulder_marg");

    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error(dir.string() + ": cannot create folder (" + ec.message() + ")");
    io::writeJsonFile(dir / "meta.json", metaJson);

    const io::CsvNumberFormat fmt{options.significantDigits, false};
    {
        io::CsvWriter w(dir / "robot.csv", {"t", "px", "py", "pz", "qw", "qx", "qy", "qz"}, fmt);
        for (const RobotSample& s : session.robot) {
            const Eigen::Quaterniond q = s.q_r_ee.normalized();
            w.writeRow({s.t, s.p_r_ee.x(), s.p_r_ee.y(), s.p_r_ee.z(), q.w(), q.x(), q.y(), q.z()});
        }
        w.close();
    }
    {
        io::CsvWriter w(dir / "arm_acc.csv", {"t", "ax", "ay", "az"}, fmt);
        for (const AccSample& s : session.armAcc) w.writeRow({s.t, s.accMPerS2.x(), s.accMPerS2.y(), s.accMPerS2.z()});
        w.close();
    }
    {
        io::CsvWriter w(dir / "shoulder_marg.csv", {"t", "ax", "ay", "az", "gx", "gy", "gz", "mx", "my", "mz"}, fmt);
        for (const MargSample& s : session.shoulderMarg) {
            w.writeRow({s.t, s.accMPerS2.x(), s.accMPerS2.y(), s.accMPerS2.z(), s.gyrRadPerS.x(), s.gyrRadPerS.y(),
                        s.gyrRadPerS.z(), s.magUT.x(), s.magUT.y(), s.magUT.z()});
        }
        w.close();
    }
}

}  // namespace armrehab::core
