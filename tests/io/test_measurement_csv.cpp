// Measurement files: round trips of each kind, the SMR frame, the header
// variants people write, and every input defect by the text of its message.
#include "poecal/core/measurement.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/lie.hpp"
#include "poecal/core/model.hpp"
#include "poecal/io/measurement_csv.hpp"

#include "locale_guard.hpp"
#include "test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <clocale>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <locale>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace poecal {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr double kEps = std::numeric_limits<double>::epsilon();
/// R -> unit quaternion -> R costs a few ulps of the entries (at most 1).
constexpr double kRotationRoundTrip = 1e-15;
/// Orthonormality of a frame built from normalised cross products: a few ulps.
constexpr double kOrthonormal = 8 * kEps;
/// The reader's line cap (measurement_csv.cpp); the tests pin its boundary.
constexpr std::size_t kMaxLineLength = 64 * 1024;

constexpr std::string_view kPoseHeader6 = "q1,q2,q3,q4,q5,q6,x,y,z,qw,qx,qy,qz\n";
constexpr std::string_view kPoseRow6 = "0.1,0.2,0.3,0.4,0.5,0.6,1,2,3,1,0,0,0\n";
constexpr std::string_view kSmrHeader2 = "q1,q2,t1x,t1y,t1z,t2x,t2y,t2z,t3x,t3y,t3z\n";

MeasurementSet parse(std::string_view text, const std::string& source = "cal.csv") {
  std::istringstream in{std::string(text)};
  return parse_measurements(in, source);
}

using test::input_error_message;

std::string parse_error(std::string_view text) {
  return input_error_message([&] { parse(text); });
}

void expect_bit_equal(double expected, double actual) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(expected), std::bit_cast<std::uint64_t>(actual))
      << expected << " vs " << actual;
}

void expect_bit_equal(const Eigen::MatrixXd& expected, const Eigen::MatrixXd& actual) {
  ASSERT_EQ(expected.rows(), actual.rows());
  ASSERT_EQ(expected.cols(), actual.cols());
  for (Eigen::Index j = 0; j < expected.cols(); ++j)
    for (Eigen::Index i = 0; i < expected.rows(); ++i) expect_bit_equal(expected(i, j), actual(i, j));
}

void expect_orthonormal_right_handed(const Mat3& R) {
  EXPECT_LT((R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff(), kOrthonormal);
  EXPECT_NEAR(R.determinant(), 1.0, kOrthonormal);
}

/// Joint values and coordinates that stress shortest round-trip formatting.
Eigen::MatrixXd random_joints(int dof, int m, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  Eigen::MatrixXd q(dof, m);
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < dof; ++j) q(j, k) = angle(rng);
  const double special[] = {0.1, 1.0 / 3, -0.0, 1e-300, 1.2345678901234567e17, -2.5e-8};
  for (int k = 0; k < std::min<int>(m, std::size(special)); ++k) q(0, k) = special[k];
  return q;
}

Vec3 random_point(std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  const double x = coordinate(rng), y = coordinate(rng), z = coordinate(rng);
  return {x, y, z};
}

MeasurementSet random_set(MeasurementKind kind, int dof, int m, unsigned seed) {
  std::mt19937 rng(seed);
  MeasurementSet set;
  set.source = "memory";
  set.kind = kind;
  set.joints = random_joints(dof, m, rng);
  for (int k = 0; k < m; ++k) {
    switch (kind) {
      case MeasurementKind::pose: set.poses.push_back({exp_so3(random_point(rng)), random_point(rng)}); break;
      case MeasurementKind::smr3: {
        const Vec3 t1 = random_point(rng), t2 = random_point(rng), t3 = random_point(rng);
        set.smr.push_back({t1, t2, t3});
        set.poses.push_back(smr_frame(set.smr.back(), "memory", 0));
        break;
      }
      case MeasurementKind::point: set.poses.push_back({Mat3::Identity(), random_point(rng)}); break;
      case MeasurementKind::points: {
        set.points_per_pose = 4;
        for (int i = 0; i < 4; ++i) set.points.push_back(random_point(rng));
        const auto p = set.body_points(static_cast<std::size_t>(k));
        set.poses.push_back(smr_frame({p[0], p[1], p[2]}, "memory", 0));
        break;
      }
    }
    set.lines.push_back(static_cast<std::size_t>(k) + 2);
  }
  return set;
}

MeasurementSet write_and_parse(const MeasurementSet& set) {
  std::ostringstream out;
  write_measurements(out, set);
  return parse(out.str(), set.source);
}

void expect_same_metadata(const MeasurementSet& expected, const MeasurementSet& actual) {
  EXPECT_EQ(actual.kind, expected.kind);
  EXPECT_EQ(actual.source, expected.source);
  EXPECT_EQ(actual.size(), expected.size());
  EXPECT_EQ(actual.lines, expected.lines);
  expect_bit_equal(expected.joints, actual.joints);
}

// ---------------------------------------------------------------- kinds, frames

TEST(MeasurementKind, Names) {
  EXPECT_EQ(kind_name(MeasurementKind::pose), "pose");
  EXPECT_EQ(kind_name(MeasurementKind::smr3), "smr3");
  EXPECT_EQ(kind_name(MeasurementKind::point), "point");
}

TEST(SmrFrame, KnownCase) {
  const Vec3 t1(1, 2, 3);
  // T1T3 along +y, T2 in the half plane of +x: then z = y x x = -z of {S}.
  const SmrPoints t{t1, t1 + Vec3(0.5, 0.3, 0), t1 + Vec3(0, 2, 0)};
  const SE3 g = smr_frame(t, "cal.csv", 2);
  Mat3 expected;
  expected.col(0) = Vec3(0, 1, 0);
  expected.col(1) = Vec3(1, 0, 0);
  expected.col(2) = Vec3(0, 0, -1);
  EXPECT_TRUE(g.R.isApprox(expected, kOrthonormal)) << g.R;
  EXPECT_EQ(g.p, t1);
  expect_orthonormal_right_handed(g.R);
}

TEST(SmrFrame, GenericPointsGiveARightHandedFrameAtT1) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    const SmrPoints t{random_point(rng), random_point(rng), random_point(rng)};
    const SE3 g = smr_frame(t, "memory", 0);
    expect_orthonormal_right_handed(g.R);
    EXPECT_EQ(g.p, t[0]);
    const Vec3 t13 = t[2] - t[0], t12 = t[1] - t[0];
    EXPECT_NEAR(g.R.col(0).dot(t13), t13.norm(), 16 * kEps * t13.norm());  // x along T1T3
    EXPECT_NEAR(g.R.col(2).dot(t12), 0.0, 16 * kEps * t12.norm());         // T2 in the x-y plane
    EXPECT_GT(g.R.col(1).dot(t12), 0.0);                                   // on the +y side
  }
}

TEST(SmrFrame, RejectsCoincidentPoints) {
  const Vec3 a(0.1, 0.2, 0.3);
  const SmrPoints t{a, Vec3(1, 0, 0), a + Vec3(0, 0, 5e-7)};
  EXPECT_THAT(input_error_message([&] { smr_frame(t, "cal.csv", 7); }),
              AllOf(StartsWith("cal.csv:7: "), HasSubstr("SMR points T1 and T3 coincide"),
                    HasSubstr("expected at least 1e-06 m apart, got 5e-07 m")));
}

TEST(SmrFrame, RejectsNearlyCollinearPoints) {
  // T2 is 1e-4 m off the line T1T3 at 1 m: sine 1e-4.
  const SmrPoints t{Vec3(0, 0, 0), Vec3(1, 1e-4, 0), Vec3(2, 0, 0)};
  EXPECT_THAT(input_error_message([&] { smr_frame(t, "cal.csv", 9); }),
              AllOf(StartsWith("cal.csv:9: "), HasSubstr("nearly collinear"), HasSubstr("at least 0.001, got 0.0001")));
}

TEST(SmrFrame, RejectsNonFinitePoints) {
  const SmrPoints t{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, std::nan(""), 0)};
  EXPECT_THAT(input_error_message([&] { smr_frame(t, "cal.csv", 4); }),
              HasSubstr("cal.csv:4: SMR point T3 is not finite"));
}

// ---------------------------------------------------------------- round trips

TEST(MeasurementRoundTrip, Pose) {
  const MeasurementSet set = random_set(MeasurementKind::pose, 6, 40, 1);
  const MeasurementSet back = write_and_parse(set);
  expect_same_metadata(set, back);
  EXPECT_TRUE(back.smr.empty());
  for (std::size_t k = 0; k < set.size(); ++k) {
    for (int i = 0; i < 3; ++i) expect_bit_equal(set.poses[k].p[i], back.poses[k].p[i]);
    EXPECT_LT((set.poses[k].R - back.poses[k].R).cwiseAbs().maxCoeff(), kRotationRoundTrip);
  }
}

TEST(MeasurementRoundTrip, Smr3) {
  const MeasurementSet set = random_set(MeasurementKind::smr3, 8, 30, 2);
  const MeasurementSet back = write_and_parse(set);
  expect_same_metadata(set, back);
  ASSERT_EQ(back.smr.size(), set.size());
  for (std::size_t k = 0; k < set.size(); ++k) {
    for (std::size_t s = 0; s < 3; ++s)
      for (int i = 0; i < 3; ++i) expect_bit_equal(set.smr[k][s][i], back.smr[k][s][i]);
    // The same points give the same frame, to the bit.
    EXPECT_EQ(back.poses[k].R, set.poses[k].R);
    EXPECT_EQ(back.poses[k].p, set.poses[k].p);
  }
}

TEST(MeasurementRoundTrip, Points) {
  const MeasurementSet set = random_set(MeasurementKind::points, 7, 20, 5);
  const MeasurementSet back = write_and_parse(set);
  expect_same_metadata(set, back);
  ASSERT_EQ(back.points_per_pose, 4u);
  ASSERT_EQ(back.points.size(), set.points.size());
  for (std::size_t j = 0; j < set.points.size(); ++j)
    for (int i = 0; i < 3; ++i) expect_bit_equal(set.points[j][i], back.points[j][i]);
  for (std::size_t k = 0; k < set.size(); ++k) EXPECT_EQ(back.poses[k].R, set.poses[k].R);
}

TEST(MeasurementRoundTrip, Point) {
  const MeasurementSet set = random_set(MeasurementKind::point, 1, 25, 3);
  const MeasurementSet back = write_and_parse(set);
  expect_same_metadata(set, back);
  EXPECT_FALSE(back.has_orientation());
  for (std::size_t k = 0; k < set.size(); ++k) {
    for (int i = 0; i < 3; ++i) expect_bit_equal(set.poses[k].p[i], back.poses[k].p[i]);
    EXPECT_EQ(back.poses[k].R, Mat3::Identity());
  }
}

TEST(MeasurementWrite, HeaderAndQuaternionWithNonNegativeW) {
  MeasurementSet set;
  set.kind = MeasurementKind::pose;
  set.joints = Eigen::MatrixXd::Constant(2, 1, 0.5);
  set.poses.push_back({rotation_from_quaternion(-0.5, 0.5, 0.5, 0.5), Vec3(1, -2, 0.25)});
  std::ostringstream out;
  write_measurements(out, set);
  const std::string text = out.str();
  EXPECT_THAT(text, StartsWith("q1,q2,x,y,z,qw,qx,qy,qz\n0.5,0.5,1,-2,0.25,0.5,-0.5,-0.5,-0.5"));
}

TEST(MeasurementRead, ReadsAFileAndKeepsItsNameAsSource) {
  const std::string path = testing::TempDir() + "poecal_measurement_read.csv";
  {
    std::ofstream file(path, std::ios::binary);
    file << "q1,x,y,z\n0.5,1,2,3\n-0.5,4,5,6\n";
  }
  const MeasurementSet set = read_measurements(path);
  std::filesystem::remove(path);
  EXPECT_EQ(set.source, path);
  EXPECT_EQ(set.kind, MeasurementKind::point);
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set.dof(), 1);
  EXPECT_EQ(set.joints(0, 1), -0.5);
  EXPECT_EQ(set.poses[1].p, Vec3(4, 5, 6));
  EXPECT_EQ(set.lines, (std::vector<std::size_t>{2, 3}));
}

// ---------------------------------------------------------------- header variants

TEST(MeasurementHeader, WhitespaceCrlfBomCommentsAndBlankLines) {
  const std::string text = "\xEF\xBB\xBF# exported by the tracker\r\n"
                           "\r\n"
                           "  q1 , q2\t,x, y ,z , qw,qx,qy,qz  \r\n"
                           "# first pose after the header\r\n"
                           " 0.25 , -1e-3 ,1,2,3, 1,0,0,0 \r\n"
                           "   \r\n"
                           "\t# an indented comment\r\n"
                           "0.5,0.75,4,5,6,0,1,0,0";  // no line ending at the end
  const MeasurementSet set = parse(text);
  EXPECT_EQ(set.kind, MeasurementKind::pose);
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set.dof(), 2);
  EXPECT_EQ(set.lines, (std::vector<std::size_t>{5, 8}));
  EXPECT_EQ(set.joints(1, 0), -1e-3);
  EXPECT_EQ(set.joints(1, 1), 0.75);
  EXPECT_EQ(set.poses[0].p, Vec3(1, 2, 3));
  EXPECT_EQ(set.poses[1].R, Vec3(1, -1, -1).asDiagonal().toDenseMatrix());  // half turn about x
}

TEST(MeasurementHeader, BomBeforeTheHeader) {
  const MeasurementSet set = parse("\xEF\xBB\xBFq1,x,y,z\n1,2,3,4\n");
  EXPECT_EQ(set.kind, MeasurementKind::point);
  EXPECT_EQ(set.lines, (std::vector<std::size_t>{2}));
}

TEST(MeasurementHeader, NamesAreCaseInsensitive) {
  const MeasurementSet set = parse("Q1,Q2,X,Y,Z,QW,QX,QY,QZ\n1,2,3,4,5,1,0,0,0\n");
  EXPECT_EQ(set.kind, MeasurementKind::pose);
  EXPECT_EQ(set.dof(), 2);
}

TEST(MeasurementHeader, RecognisesEachKind) {
  EXPECT_EQ(parse("q1,x,y,z\n1,2,3,4\n").kind, MeasurementKind::point);
  EXPECT_EQ(parse("q1,x,y,z,qw,qx,qy,qz\n1,2,3,4,1,0,0,0\n").kind, MeasurementKind::pose);
  EXPECT_EQ(parse(std::string(kSmrHeader2) + "1,2,0,0,0,0,1,0,1,0,0\n").kind, MeasurementKind::smr3);
}

TEST(MeasurementRows, LeadingPlusIsAccepted) {
  EXPECT_EQ(parse("q1,x,y,z\n+1.5,2,+3e+2,-4\n").poses[0].p, Vec3(2, 300, -4));
}

TEST(MeasurementRows, QuaternionWithNegativeWIsTheSameRotation) {
  const MeasurementSet plus = parse("q1,x,y,z,qw,qx,qy,qz\n0,0,0,0,0.5,0.5,0.5,0.5\n");
  const MeasurementSet minus = parse("q1,x,y,z,qw,qx,qy,qz\n0,0,0,0,-0.5,-0.5,-0.5,-0.5\n");
  EXPECT_LT((plus.poses[0].R - minus.poses[0].R).cwiseAbs().maxCoeff(), kOrthonormal);
}

TEST(MeasurementRows, QuaternionNearUnitIsNormalised) {
  const MeasurementSet set = parse("q1,x,y,z,qw,qx,qy,qz\n0,0,0,0,0.9995,0,0,0\n");
  expect_orthonormal_right_handed(set.poses[0].R);
  EXPECT_LT((set.poses[0].R - Mat3::Identity()).cwiseAbs().maxCoeff(), kOrthonormal);
}

TEST(MeasurementRows, SmrRowsGiveTheirFrame) {
  const MeasurementSet set = parse(std::string(kSmrHeader2) + "1,2, 1,2,3, 1.5,2.3,3, 1,4,3\n");
  ASSERT_EQ(set.smr.size(), 1u);
  EXPECT_EQ(set.smr[0][1], Vec3(1.5, 2.3, 3));
  const SE3 expected = smr_frame(set.smr[0], "cal.csv", 2);
  EXPECT_EQ(set.poses[0].R, expected.R);
  EXPECT_EQ(set.poses[0].p, Vec3(1, 2, 3));
}

TEST(MeasurementRows, ALineOfExactlyTheMaximumLengthIsAccepted) {
  const std::string_view row = "1,2,3,4";
  const std::string padded = std::string(kMaxLineLength - row.size(), ' ') + std::string(row);
  EXPECT_EQ(parse("q1,x,y,z\n" + padded + "\n").size(), 1u);
  EXPECT_EQ(parse("q1,x,y,z\n" + padded).size(), 1u);
}

// ---------------------------------------------------------------- file errors

TEST(MeasurementErrors, MissingFile) {
  const std::string path = testing::TempDir() + "poecal_no_such_file.csv";
  EXPECT_THAT(input_error_message([&] { read_measurements(path); }),
              AllOf(HasSubstr("cannot open measurement file '" + path + "'"), HasSubstr("No such file or directory")));
}

TEST(MeasurementErrors, DirectoryIsNotAMeasurementFile) {
  const std::string path = testing::TempDir();
  EXPECT_THAT(input_error_message([&] { read_measurements(path); }),
              HasSubstr("cannot open measurement file '" + path + "': it is a directory"));
}

TEST(MeasurementErrors, EmptyFile) {
  EXPECT_THAT(parse_error(""),
              AllOf(StartsWith("cal.csv: empty file: expected a header row"), HasSubstr("x,y,z,qw,qx,qy,qz (pose)")));
}

TEST(MeasurementErrors, OnlyCommentsAndBlankLinesIsEmpty) {
  EXPECT_THAT(parse_error("\xEF\xBB\xBF# nothing here\r\n\r\n   \n"), StartsWith("cal.csv: empty file"));
}

TEST(MeasurementErrors, HeaderWithoutDataRows) {
  EXPECT_EQ(parse_error("# comment\nq1,x,y,z\n\n# more comment\n"), "cal.csv: no data rows after the header on line 2");
}

TEST(MeasurementErrors, LineTooLong) {
  const std::string row = "1,2,3," + std::string(kMaxLineLength, '4');
  EXPECT_THAT(parse_error("q1,x,y,z\n\n" + row + "\n"), StartsWith("cal.csv:3: line longer than 65536 characters"));
}

// ---------------------------------------------------------------- header errors

TEST(MeasurementErrors, HeaderMissingADataColumnNamesIt) {
  EXPECT_EQ(parse_error("# c\nq1,q2,x,y\n1,2,3,4\n"),
            "cal.csv:2: column 'z': header: column missing: point data has the columns x,y,z");
}

TEST(MeasurementErrors, HeaderWithOnlyJointColumnsListsTheColumnGroups) {
  EXPECT_EQ(parse_error("q1,q2,q3\n1,2,3\n"),
            "cal.csv:1: header: besides the joint columns expected one of "
            "x,y,z,qw,qx,qy,qz (pose), t1x,t1y,t1z,t2x,t2y,t2z,t3x,t3y,t3z (smr3), x,y,z "
            "(point) or p1x,p1y,p1z,...,pkx,pky,pkz (points, k >= 3); got ''");
}

TEST(MeasurementErrors, JointColumnsWithAGap) {
  EXPECT_EQ(parse_error("q1,q2,q4,x,y,z\n"),
            "cal.csv:1: column 'q3': header: joint column missing: the joint columns are q1..qn without gaps, and "
            "q4 is there");
}

TEST(MeasurementHeader, JointColumnsInAnyOrder) {
  const MeasurementSet set = parse("q2,q1,x,y,z\n0.5,0.25,1,2,3\n");
  EXPECT_EQ(set.dof(), 2);
  EXPECT_EQ(set.joints(0, 0), 0.25);
  EXPECT_EQ(set.joints(1, 0), 0.5);
}

TEST(MeasurementErrors, NoJointColumns) {
  EXPECT_EQ(parse_error("x,y,z\n1,2,3\n"),
            "cal.csv:1: header: no joint columns: expected q1..qn (in any order), got 'x,y,z'");
}

TEST(MeasurementErrors, SemicolonSeparatedFile) {
  EXPECT_THAT(parse_error("q1;x;y;z\n0,5;1;2;3\n"),
              AllOf(StartsWith("cal.csv:1: header: columns must be separated by ','"),
                    HasSubstr("found ';' in 'q1;x;y;z'")));
}

// ---------------------------------------------------------------- row errors

TEST(MeasurementErrors, TooFewFields) {
  const std::string text = std::string(kPoseHeader6) + "# 2\n# 3\n\n# 5\n" + std::string(kPoseRow6) +
                           "0.1,0.2,0.3,0.4,0.5,0.6,1,2,3,1,0,0\n";
  EXPECT_EQ(parse_error(text), "cal.csv:7: expected 13 fields (q1..q6,x,y,z,qw,qx,qy,qz), got 12");
}

TEST(MeasurementErrors, TooManyFields) {
  EXPECT_EQ(parse_error("q1,x,y,z\n1.5,2.5,3.5,4.5,5.5\n"), "cal.csv:2: expected 4 fields (q1,x,y,z), got 5");
}

TEST(MeasurementErrors, DecimalCommaIsNamed) {
  EXPECT_EQ(parse_error("q1,x,y,z\n0.5,1,25,2,3\n"),
            "cal.csv:2: column 'x': expected 4 fields (q1,x,y,z), got 5: '1,25' looks like a number with a "
            "decimal comma; write 1.25");
  EXPECT_EQ(parse_error("q1,x,y,z\n-0,5,1,2,3,4,5\n"),
            "cal.csv:2: column 'q1': expected 4 fields (q1,x,y,z), got 7: '-0,5' looks like a number with a "
            "decimal comma; write -0.5");
}

TEST(MeasurementErrors, NonNumericValue) {
  std::string text(kPoseHeader6);
  for (int line = 2; line < 12; ++line) text += line % 2 == 0 ? "\n" : "# comment\n";
  text += "0.1,0.2,0.3,0.4,0.5,0.6,1,2,3,abc,0,0,0\n";
  EXPECT_EQ(parse_error(text), "cal.csv:12: column 'qw': expected a number, got 'abc'");
}

TEST(MeasurementErrors, TrailingGarbage) {
  EXPECT_EQ(parse_error("q1,x,y,z\n1.5abc,2,3,4\n"), "cal.csv:2: column 'q1': expected a number, got '1.5abc'");
}

TEST(MeasurementErrors, EmbeddedSpace) {
  EXPECT_EQ(parse_error("q1,x,y,z\n1,2 5,3,4\n"), "cal.csv:2: column 'x': expected a number, got '2 5'");
}

TEST(MeasurementErrors, EmptyField) {
  EXPECT_EQ(parse_error("q1,x,y,z\n1,2, ,4\n"), "cal.csv:2: column 'y': expected a number, got an empty field");
}

TEST(MeasurementErrors, NanAndInfinityAreRejected) {
  for (const std::string value : {"nan", "NaN", "-nan", "nan(1)", "inf", "-inf", "+inf", "Infinity"}) {
    SCOPED_TRACE(value);
    EXPECT_EQ(parse_error("q1,x,y,z\n1,2,3," + value + "\n"),
              "cal.csv:2: column 'z': expected a finite number, got '" + value + "'");
  }
}

TEST(MeasurementErrors, OutOfRange) {
  EXPECT_EQ(parse_error("q1,q2,x,y,z\n1,1e999,3,4,5\n"),
            "cal.csv:2: column 'q2': expected a number within the range of a double, got '1e999'");
}

TEST(MeasurementRows, QuotedNumber) { EXPECT_EQ(parse("q1,x,y,z\n\"1.5\",2,3,4\n").joints(0, 0), 1.5); }

TEST(MeasurementErrors, QuaternionFarFromUnitNorm) {
  EXPECT_EQ(parse_error("q1,x,y,z,qw,qx,qy,qz\n0,0,0,0,1.1,0,0,0\n"),
            "cal.csv:2: column 'qw': expected a unit quaternion (qw,qx,qy,qz), got norm 1.1 "
            "(tolerance 0.001)");
}

TEST(MeasurementErrors, ZeroQuaternion) {
  EXPECT_THAT(parse_error("q1,x,y,z,qw,qx,qy,qz\n0,0,0,0,0,0,0,0\n"),
              StartsWith("cal.csv:2: column 'qw': expected a unit quaternion (qw,qx,qy,qz), got "
                         "norm 0"));
}

TEST(MeasurementErrors, SmrPointsCoincident) {
  const std::string text = std::string(kSmrHeader2) + "0,0, 0,0,0, 1,0,0, 0,1,0\n" +
                           "# next\n0,0, 0,0,0, 1,0,0, 1,0,0\n";
  EXPECT_THAT(parse_error(text), StartsWith("cal.csv:4: SMR points T2 and T3 coincide"));
}

TEST(MeasurementErrors, SmrPointsCollinear) {
  const std::string text = std::string(kSmrHeader2) + "0,0, 0,0,0, 0.5,0,1e-5, 1,0,0\n";
  EXPECT_THAT(parse_error(text), StartsWith("cal.csv:2: SMR points T1, T2, T3 are nearly collinear"));
}

// ---------------------------------------------------------------- joint count

TEST(MeasurementErrors, JointCountNotMatchingTheRobot) {
  Model model;
  model.name = "ur5";
  model.joints.resize(6);
  MeasurementSet set = parse("q1,q2,q3,q4,q5,x,y,z\n1,2,3,4,5,6,7,8\n");
  EXPECT_EQ(input_error_message([&] { check_joint_count(set, model); }),
            "cal.csv:1: header: expected 6 joint columns q1..q6 for robot 'ur5', found 5");
  model.joints.resize(5);
  EXPECT_NO_THROW(check_joint_count(set, model));
}

// ---------------------------------------------------------------- locale

TEST(MeasurementLocale, ParsingAndWritingIgnoreAGermanLocale) {
  const MeasurementSet set = random_set(MeasurementKind::pose, 6, 10, 4);
  std::ostringstream out;
  write_measurements(out, set);
  const std::string text = out.str();
  const MeasurementSet expected = parse(text);
  // Not `text`: R -> q after q -> R may differ in the last digit of q.
  std::ostringstream expected_rewrite;
  write_measurements(expected_rewrite, expected);

  const std::optional<std::locale> german = test::german_locale();
  if (!german) GTEST_SKIP() << "locale de_DE.UTF-8 is not installed";
  const test::GlobalLocale guard(*german);
  // The locale really uses a decimal comma, so the test can tell.
  ASSERT_EQ(std::string(std::localeconv()->decimal_point), ",");

  const MeasurementSet actual = parse(text);
  expect_bit_equal(expected.joints, actual.joints);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(actual.poses[k].R, expected.poses[k].R);
    EXPECT_EQ(actual.poses[k].p, expected.poses[k].p);
  }
  std::ostringstream rewritten;
  write_measurements(rewritten, actual);
  EXPECT_EQ(rewritten.str(), expected_rewrite.str());
  // Messages format their numbers with '.' too.
  EXPECT_THAT(parse_error("q1,x,y,z,qw,qx,qy,qz\n0,0,0,0,1.1,0,0,0\n"), HasSubstr("got norm 1.1 (tolerance 0.001)"));
}

}  // namespace
}  // namespace poecal
