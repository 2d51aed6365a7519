// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/session/session_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <unistd.h>

namespace armrehab::core {
namespace {

namespace fs = std::filesystem;

const fs::path kExample = fs::path(ARMREHAB_TEST_DATA_DIR) / "session_example";

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void writeAll(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << text;
}

/// A private copy of the example session that a test may break.
class SessionDir : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() /
                ("armrehab_session_" + std::to_string(::getpid()) + "_" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
        for (const char* f : {"meta.json", "robot.csv", "arm_acc.csv", "shoulder_marg.csv"}) {
            fs::copy_file(kExample / f, m_dir / f);
        }
    }
    void TearDown() override { fs::remove_all(m_dir); }

    /// Replaces the first occurrence of `from` in `file` by `to`.
    void edit(const char* file, const std::string& from, const std::string& to) {
        std::string text = readAll(m_dir / file);
        const auto at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
        writeAll(m_dir / file, text);
    }

    /// readSession must fail; returns the error.
    io::FileFormatError failure() {
        try {
            (void)readSession(m_dir);
        } catch (const io::FileFormatError& e) {
            return e;
        }
        ADD_FAILURE() << "readSession accepted the broken session";
        return io::FileFormatError("none", 0, "none");
    }

    fs::path m_dir;
};

TEST(SessionIo, contract_example_parses_with_every_field) {
    const SessionData s = readSession(kExample);
    const SessionMeta& m = s.meta;
    EXPECT_EQ(m.upperArmLengthM, 0.32);
    EXPECT_EQ(m.forearmLengthM, 0.25);
    EXPECT_EQ(m.side, ArmSide::Right);
    EXPECT_TRUE(m.T_ee_w.isApprox(Eigen::Isometry3d::Identity()));
    EXPECT_EQ(m.margDock.tStartS, 0.0);
    EXPECT_EQ(m.margDock.tEndS, 5.0);
    EXPECT_EQ(m.referencePose.tStartS, 12.0);
    EXPECT_EQ(m.referencePose.tEndS, 17.0);
    Eigen::Matrix3d R;
    R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    EXPECT_TRUE(m.R_r_s0_ref.isApprox(R, 1e-15));
    ASSERT_TRUE(m.exercise.has_value());
    EXPECT_EQ(m.exercise->kind, "roulette");
    EXPECT_TRUE(m.exercise->center_r.isApprox(Eigen::Vector3d(0.0, 0.45, 0.10)));
    EXPECT_EQ(m.exercise->radiusM, 0.18);
    EXPECT_EQ(m.exercise->targets, 8);
    EXPECT_EQ(m.exercise->movements, 24);
    EXPECT_EQ(m.exercise->startS, 17.0);

    ASSERT_EQ(s.robot.size(), 3u);
    EXPECT_EQ(s.robot[1].t, 0.01);
    EXPECT_EQ(s.robot[1].p_r_ee.x(), 0.001);
    EXPECT_NEAR(s.robot[1].q_r_ee.norm(), 1.0, 1e-15);  // normalised
    EXPECT_NEAR(s.robot[1].q_r_ee.z(), 0.001, 1e-6);
    ASSERT_EQ(s.armAcc.size(), 3u);
    EXPECT_EQ(s.armAcc[2].accMPerS2.y(), 9.79);
    ASSERT_EQ(s.shoulderMarg.size(), 2u);  // CRLF file
    EXPECT_EQ(s.shoulderMarg[1].t, 0.0128);
    EXPECT_EQ(s.shoulderMarg[1].gyrRadPerS.z(), 0.0004);
    EXPECT_EQ(s.shoulderMarg[1].magUT.z(), -40.2);
}

SessionData sampleSession(ArmSide side) {
    SessionData s;
    SessionMeta& m = s.meta;
    m.upperArmLengthM = 0.301;
    m.forearmLengthM = 0.263;
    m.side = side;
    m.T_ee_w = Eigen::Isometry3d::Identity();
    m.T_ee_w.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    m.T_ee_w.translation() = Eigen::Vector3d(0.01, -0.07, 0.03);
    m.R_e_acc = Eigen::AngleAxisd(-1.1, Eigen::Vector3d(0.2, -1, 0.4).normalized()).toRotationMatrix();
    m.margDock = {0.0, 5.0};
    m.R_r_m_dock = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    m.referencePose = {12.5, 17.25};
    m.R_r_s0_ref = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    m.exercise = ExerciseInfo{"roulette", Eigen::Vector3d(0.01, 0.45, 0.1), 0.18, 8, 24, 17.25};
    std::mt19937_64 rng(3);
    std::normal_distribution<double> n;
    for (int i = 0; i < 200; ++i) {
        RobotSample r;
        r.t = i * 0.01 + 0.001 * n(rng) * 0.1;
        r.p_r_ee = Eigen::Vector3d(n(rng), n(rng), n(rng)) * 0.1;
        r.q_r_ee = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
        s.robot.push_back(r);
        AccSample a;
        a.t = i / 102.4;
        a.accMPerS2 = Eigen::Vector3d(n(rng), n(rng), 9.81 + n(rng));
        s.armAcc.push_back(a);
        MargSample g;
        g.t = i / 51.2 + 0.003;
        g.accMPerS2 = Eigen::Vector3d(n(rng), n(rng), n(rng));
        g.gyrRadPerS = Eigen::Vector3d(n(rng), n(rng), n(rng)) * 0.01;
        g.magUT = Eigen::Vector3d(n(rng), n(rng), n(rng)) * 40.0;
        s.shoulderMarg.push_back(g);
    }
    return s;
}

void expectSameSession(const SessionData& a, const SessionData& b, double tol) {
    EXPECT_EQ(a.meta.side, b.meta.side);
    EXPECT_NEAR(a.meta.upperArmLengthM, b.meta.upperArmLengthM, tol);
    EXPECT_TRUE(a.meta.T_ee_w.matrix().isApprox(b.meta.T_ee_w.matrix(), 1e-12));
    EXPECT_TRUE(a.meta.R_e_acc.isApprox(b.meta.R_e_acc, 1e-12));
    EXPECT_TRUE(a.meta.R_r_m_dock.isApprox(b.meta.R_r_m_dock, 1e-12));
    EXPECT_TRUE(a.meta.R_r_s0_ref.isApprox(b.meta.R_r_s0_ref, 1e-12));
    EXPECT_EQ(a.meta.referencePose.tStartS, b.meta.referencePose.tStartS);
    ASSERT_EQ(a.meta.exercise.has_value(), b.meta.exercise.has_value());
    if (a.meta.exercise) {
        EXPECT_EQ(a.meta.exercise->startS, b.meta.exercise->startS);
    }
    ASSERT_EQ(a.robot.size(), b.robot.size());
    ASSERT_EQ(a.armAcc.size(), b.armAcc.size());
    ASSERT_EQ(a.shoulderMarg.size(), b.shoulderMarg.size());
    for (std::size_t i = 0; i < a.robot.size(); ++i) {
        EXPECT_NEAR(a.robot[i].t, b.robot[i].t, tol);
        EXPECT_LT((a.robot[i].p_r_ee - b.robot[i].p_r_ee).norm(), tol);
        EXPECT_LT((a.robot[i].q_r_ee.coeffs() - b.robot[i].q_r_ee.coeffs()).norm(), 10 * tol);
        EXPECT_LT((a.armAcc[i].accMPerS2 - b.armAcc[i].accMPerS2).norm(), 10 * tol);
        EXPECT_LT((a.shoulderMarg[i].magUT - b.shoulderMarg[i].magUT).norm(), 100 * tol);
        EXPECT_LT((a.shoulderMarg[i].gyrRadPerS - b.shoulderMarg[i].gyrRadPerS).norm(), tol);
    }
}

TEST(SessionIo, write_then_read_round_trips_exactly_or_to_the_requested_digits) {
    const fs::path dir = fs::temp_directory_path() / ("armrehab_session_rt_" + std::to_string(::getpid()));
    for (ArmSide side : {ArmSide::Right, ArmSide::Left}) {
        const SessionData s = sampleSession(side);
        writeSession(dir / "exact", s, {-1});
        const SessionData exact = readSession(dir / "exact");
        expectSameSession(s, exact, 0.0 + 1e-15);
        EXPECT_EQ(exact.robot[17].t, s.robot[17].t);
        EXPECT_EQ(exact.shoulderMarg[17].magUT, s.shoulderMarg[17].magUT);
        writeSession(dir / "ten", s);
        expectSameSession(s, readSession(dir / "ten"), 1e-8);
        // A meta without exercise round-trips without one.
        SessionData noEx = s;
        noEx.meta.exercise.reset();
        writeSession(dir / "noex", noEx);
        EXPECT_FALSE(readSession(dir / "noex").meta.exercise.has_value());
    }
    // The header line is exactly the contract's.
    const std::string robot = readAll(dir / "ten" / "robot.csv");
    EXPECT_EQ(robot.substr(0, robot.find('\n')), "t,px,py,pz,qw,qx,qy,qz");
    const std::string marg = readAll(dir / "ten" / "shoulder_marg.csv");
    EXPECT_EQ(marg.substr(0, marg.find('\n')), "t,ax,ay,az,gx,gy,gz,mx,my,mz");
    const std::string acc = readAll(dir / "ten" / "arm_acc.csv");
    EXPECT_EQ(acc.substr(0, acc.find('\n')), "t,ax,ay,az");
    fs::remove_all(dir);
}

TEST(SessionIo, writer_rejects_invalid_sessions) {
    const fs::path dir = fs::temp_directory_path() / ("armrehab_session_bad_" + std::to_string(::getpid()));
    SessionData s = sampleSession(ArmSide::Right);
    s.robot[5].t = s.robot[4].t;
    EXPECT_THROW(writeSession(dir, s), std::invalid_argument);
    s = sampleSession(ArmSide::Right);
    s.meta.upperArmLengthM = 0.0;
    EXPECT_THROW(writeSession(dir, s), std::invalid_argument);
    s = sampleSession(ArmSide::Right);
    s.meta.R_e_acc(0, 0) = 2.0;
    EXPECT_THROW(writeSession(dir, s), std::invalid_argument);
    fs::remove_all(dir);
}

TEST_F(SessionDir, extra_json_keys_and_csv_columns_are_ignored) {
    edit("meta.json", "\"version\": 1,", "\"version\": 1, \"operator\": {\"name\": \"x\"}, \"notes\": [1,2],");
    edit("robot.csv", "t,px,py,pz,qw,qx,qy,qz\n", "status,t,px,py,pz,qw,qx,qy,qz,extra\n");
    std::string text = readAll(m_dir / "robot.csv");
    std::string out;
    std::istringstream lines(text);
    std::string line;
    std::getline(lines, line);
    out = line + "\n";
    while (std::getline(lines, line)) out += "ok," + line + ",hello\n";
    writeAll(m_dir / "robot.csv", out);
    const SessionData s = readSession(m_dir);
    EXPECT_EQ(s.robot.size(), 3u);
    EXPECT_EQ(s.robot[2].p_r_ee.y(), 0.451);
}

TEST_F(SessionDir, exercise_is_optional) {
    std::string text = readAll(m_dir / "meta.json");
    const auto at = text.find(",\n  \"exercise\"");
    ASSERT_NE(at, std::string::npos);
    text = text.substr(0, at) + "\n}\n";
    writeAll(m_dir / "meta.json", text);
    EXPECT_FALSE(readSession(m_dir).meta.exercise.has_value());
}

TEST_F(SessionDir, missing_folder_and_files_are_named) {
    fs::remove(m_dir / "arm_acc.csv");
    io::FileFormatError e = failure();
    EXPECT_EQ(e.file(), (m_dir / "arm_acc.csv").string());
    EXPECT_NE(e.problem().find("cannot open"), std::string::npos);
    fs::remove(m_dir / "meta.json");
    e = failure();
    EXPECT_EQ(e.file(), (m_dir / "meta.json").string());
    EXPECT_THROW((void)readSession(m_dir / "nope"), io::FileFormatError);
    EXPECT_THROW((void)readSession(m_dir / "robot.csv"), io::FileFormatError);
}

struct MetaCase {
    const char* from;
    const char* to;
    const char* problem;  // expected substring of the problem
};

TEST_F(SessionDir, every_meta_violation_is_reported_with_position) {
    const std::string original = readAll(m_dir / "meta.json");
    const MetaCase cases[] = {
        {"\"upper_arm_length_m\": 0.32", "\"upper_arm_length_m\": 0", "expected upper-arm length in (0.15, 0.6) m at 'subject.upper_arm_length_m', got 0"},
        {"\"upper_arm_length_m\": 0.32", "\"upper_arm_length_m\": 32", "expected upper-arm length"},
        {"\"forearm_length_m\": 0.25", "\"forearm_length_m\": -0.25", "expected forearm length"},
        {"\"upper_arm_length_m\": 0.32", "\"upper_arm_length_m\": \"0.32\"", "expected number at 'subject.upper_arm_length_m', got string"},
        {"\"side\": \"right\"", "\"side\": \"Right\"", "expected \"right\" or \"left\" at 'subject.side', got \"Right\""},
        {", \"side\": \"right\"", "", "missing key 'side' at 'subject'"},
        {"\"R_e_acc\": [[1,0,0],[0,1,0],[0,0,1]]", "\"R_e_acc\": [[-1,0,0],[0,1,0],[0,0,1]]", "(det +1), got det -1"},
        {"\"R_e_acc\": [[1,0,0],[0,1,0],[0,0,1]]", "\"R_e_acc\": [[1,0.1,0],[0,1,0],[0,0,1]]", "expected a rotation matrix at 'R_e_acc'"},
        {"\"R_e_acc\": [[1,0,0],[0,1,0],[0,0,1]]", "\"R_e_acc\": [[1,0,0],[0,1,0]]", "expected a 3x3 matrix at 'R_e_acc', got 2 rows"},
        {"\"R_e_acc\": [[1,0,0],[0,1,0],[0,0,1]]", "\"R_e_acc\": [[1,0,0],[0,1,0],[0,0]]", "expected 3 numbers at 'R_e_acc[2]', got 2"},
        {"[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]", "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0.5,1]]", "expected a rigid transform at 'T_ee_w'"},
        {"[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]", "[[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]", "expected a rotation matrix at 'T_ee_w'"},
        {"\"t_start\": 0.0, \"t_end\": 5.0", "\"t_start\": 5.0, \"t_end\": 5.0", "expected t_end > t_start (5) at 'marg_dock.t_end', got 5"},
        {"\"t_start\": 12.0", "\"t_start\": 4.0", "expected reference_pose.t_start >= marg_dock.t_end (5), got 4"},
        {"\"start\": 17.0", "\"start\": 16.0", "expected exercise.start >= reference_pose.t_end (17), got 16"},
        {"\"targets\": 8", "\"targets\": 8.5", "expected an integer in [1, 1000] at 'exercise.targets', got 8.5"},
        {"\"radius_m\": 0.18", "\"radius_m\": -0.18", "expected radius in (0, 2) m at 'exercise.radius_m'"},
        {"\"version\": 1", "\"version\": 2", "expected version 1 at 'version', got 2"},
        {"\"format\": \"armrehab-session\"", "\"format\": \"other\"", "expected format \"armrehab-session\""},
        {"\"R_r_s0\": [[1,0,0],[0,0,-1],[0,1,0]]", "\"R_r_s0\": 7", "expected a 3x3 matrix (array of rows) at 'reference_pose.R_r_s0', got number"},
        {"\"marg_dock\"", "\"marg_dok\"", "missing key 'marg_dock' at the document root"},
        {"\"version\": 1,", "\"version\": 1", "expected ',' or '}'"},
    };
    for (const MetaCase& c : cases) {
        writeAll(m_dir / "meta.json", original);
        edit("meta.json", c.from, c.to);
        const io::FileFormatError e = failure();
        EXPECT_EQ(e.file(), (m_dir / "meta.json").string()) << c.to;
        EXPECT_GE(e.line(), 1u) << c.to;
        EXPECT_NE(e.problem().find(c.problem), std::string::npos) << "got: " << e.what() << "\nwanted: " << c.problem;
    }
}

TEST_F(SessionDir, rotation_tolerance_accepts_rounded_matrices_and_reorthonormalises) {
    const double c = std::cos(0.3);
    const double s = std::sin(0.3);
    char buf[200];
    std::snprintf(buf, sizeof buf, "\"R_e_acc\": [[%.6f,%.6f,0],[%.6f,%.6f,0],[0,0,1]]", c, -s, s, c);
    edit("meta.json", "\"R_e_acc\": [[1,0,0],[0,1,0],[0,0,1]]", buf);
    const SessionData d = readSession(m_dir);
    EXPECT_LT((d.meta.R_e_acc.transpose() * d.meta.R_e_acc - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(d.meta.R_e_acc(1, 0), s, 1e-6);
}

TEST_F(SessionDir, robot_quaternion_must_be_unit) {
    edit("robot.csv", "0.01,0.001,0.45,0.10,0.9999995,0,0,0.001", "0.01,0.001,0.45,0.10,0.5,0,0,0.001");
    const io::FileFormatError e = failure();
    EXPECT_EQ(e.file(), (m_dir / "robot.csv").string());
    EXPECT_EQ(e.line(), 3u);
    EXPECT_NE(e.problem().find("expected a unit quaternion"), std::string::npos) << e.what();
}

TEST_F(SessionDir, stream_errors_name_file_and_line) {
    struct Case {
        const char* file;
        const char* from;
        const char* to;
        std::size_t line;
        const char* problem;
    };
    const Case cases[] = {
        {"arm_acc.csv", "0.0098,0.02,9.81,0.01", "0.0098,0.02,9.81", 3, "expected 4 fields, got 3"},
        {"arm_acc.csv", "0.0195,", "0.0098,", 4, "column 't': expected a value greater than 0.0098 (line 3), got 0.0098"},
        {"arm_acc.csv", "9.81", "9.8.1", 3, "column 'ay': expected a number, got '9.8.1'"},
        {"arm_acc.csv", "t,ax,ay,az", "t,ax,ay,a_z", 1, "missing column 'az'"},
        {"shoulder_marg.csv", "-40.2\r\n", "-40.2\r\n0.02,0,0", 4, "truncated last line: expected 10 fields, got 3"},
        {"shoulder_marg.csv", "20.1", "nan", 2, "column 'mx': expected a number, got 'nan'"},
        {"robot.csv", "0.02,0.002,0.451,0.10,0.999998,0,0,0.002\n", "", 0, "expected at least 1 data row"},
    };
    for (const Case& c : cases) {
        SetUp();
        if (std::string(c.file) == "robot.csv" && c.line == 0) {
            writeAll(m_dir / "robot.csv", "t,px,py,pz,qw,qx,qy,qz\n");
        } else {
            edit(c.file, c.from, c.to);
        }
        const io::FileFormatError e = failure();
        EXPECT_EQ(e.file(), (m_dir / c.file).string()) << c.to;
        EXPECT_EQ(e.line(), c.line) << e.what();
        EXPECT_NE(e.problem().find(c.problem), std::string::npos) << "got: " << e.what() << "\nwanted: " << c.problem;
    }
}

}  // namespace
}  // namespace armrehab::core
