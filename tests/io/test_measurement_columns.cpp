// Measurement files as instruments write them: columns by name in any order,
// other columns ignored (or an error with strict_columns), quoted fields and
// units. Each file here is made from a canonical one (q1..qn, then the kind's
// columns, SI) by moving, adding, quoting or scaling its columns, and must
// read to what the canonical file reads to.
#include "poecal/core/error.hpp"
#include "poecal/core/measurement.hpp"
#include "poecal/io/measurement_csv.hpp"

#include "test_support.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace poecal {
namespace {

using test::input_error_message;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;

/// Scaled values come back within a few ulps; the brief's bound is 1e-12.
constexpr double kRelative = 1e-12;

/// A CSV file as a header and rows of fields (no quotes, no comments).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::size_t column(std::string_view name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }

  std::string text() const {
    std::string out;
    const auto line = [&out](const std::vector<std::string>& fields) {
      for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + fields[i];
      out += '\n';
    };
    line(header);
    for (const auto& r : rows) line(r);
    return out;
  }

  /// Column `from` moved to position `to`.
  void move(std::size_t from, std::size_t to) {
    const auto shift = [&](std::vector<std::string>& v) {
      std::string f = v[from];
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(from));
      v.insert(v.begin() + static_cast<std::ptrdiff_t>(to), f);
    };
    shift(header);
    for (auto& r : rows) shift(r);
  }

  void insert(std::size_t at, const std::string& name, const std::string& value_prefix) {
    header.insert(header.begin() + static_cast<std::ptrdiff_t>(at), name);
    for (std::size_t k = 0; k < rows.size(); ++k)
      rows[k].insert(rows[k].begin() + static_cast<std::ptrdiff_t>(at), value_prefix + std::to_string(k));
  }

  /// Every value of column `name` times `factor`, at round-trip precision.
  void scale(std::string_view name, double factor) {
    const std::size_t c = column(name);
    for (auto& r : rows) {
      double v = 0;
      std::from_chars(r[c].data(), r[c].data() + r[c].size(), v);
      r[c] = fmt::format("{}", v * factor);
    }
  }
};

Table table(const std::string& text) {
  Table t;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
      fields.push_back(line.substr(start, comma - start));
    fields.push_back(line.substr(start));
    (t.header.empty() ? t.header : t.rows.emplace_back()) = fields;
  }
  return t;
}

/// The canonical file of a kind: q1..q3, then the kind's columns, random SI values.
std::string canonical_text(MeasurementKind kind, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-2, 2);
  std::string header = "q1,q2,q3,";
  switch (kind) {
    case MeasurementKind::pose: header += "x,y,z,qw,qx,qy,qz"; break;
    case MeasurementKind::smr3: header += "t1x,t1y,t1z,t2x,t2y,t2z,t3x,t3y,t3z"; break;
    case MeasurementKind::point: header += "x,y,z"; break;
    case MeasurementKind::points: header += "p1x,p1y,p1z,p2x,p2y,p2z,p3x,p3y,p3z,p4x,p4y,p4z"; break;
  }
  const std::size_t data = static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1 - 3;
  std::string text = header + "\n";
  for (int k = 0; k < 5; ++k) {
    std::vector<double> v;
    for (std::size_t i = 0; i < 3 + data; ++i) v.push_back(u(rng));
    if (kind == MeasurementKind::pose) {
      const double n = std::sqrt(v[6] * v[6] + v[7] * v[7] + v[8] * v[8] + v[9] * v[9]);
      for (int i = 6; i < 10; ++i) v[static_cast<std::size_t>(i)] /= n;
    }
    for (std::size_t i = 0; i < v.size(); ++i) text += fmt::format("{}{}", i ? "," : "", v[i]);
    text += '\n';
  }
  return text;
}

MeasurementSet parse_columns(const std::string& text, const ReadOptions& options = {}, ReadNotes* notes = nullptr) {
  std::istringstream in(text);
  return parse_measurements(in, "cal.csv", options, notes);
}

std::string parse_columns_error(const std::string& text, const ReadOptions& options = {}) {
  return input_error_message([&] { parse_columns(text, options); });
}

void expect_identical(const MeasurementSet& expected, const MeasurementSet& actual) {
  EXPECT_EQ(actual.kind, expected.kind);
  EXPECT_EQ(actual.source, expected.source);
  EXPECT_EQ(actual.joints, expected.joints);
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(actual.poses[k].p, expected.poses[k].p) << k;
    EXPECT_EQ(actual.poses[k].R, expected.poses[k].R) << k;
  }
  EXPECT_EQ(actual.smr, expected.smr);
  EXPECT_EQ(actual.points, expected.points);
  EXPECT_EQ(actual.points_per_pose, expected.points_per_pose);
  EXPECT_EQ(actual.lines, expected.lines);
  EXPECT_EQ(actual.header_line, expected.header_line);
}

void expect_relative(const Eigen::MatrixXd& expected, const Eigen::MatrixXd& actual, double tolerance) {
  ASSERT_EQ(actual.rows(), expected.rows());
  ASSERT_EQ(actual.cols(), expected.cols());
  for (Eigen::Index i = 0; i < expected.size(); ++i)
    EXPECT_LE(std::abs(actual(i) - expected(i)), tolerance * std::abs(expected(i))) << expected(i) << " " << actual(i);
}

void expect_close(const MeasurementSet& expected, const MeasurementSet& actual) {
  EXPECT_EQ(actual.kind, expected.kind);
  expect_relative(expected.joints, actual.joints, kRelative);
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    expect_relative(expected.poses[k].p, actual.poses[k].p, kRelative);
    // Rotations are unitless: the same quaternion, or a frame of scaled points.
    EXPECT_LT((actual.poses[k].R - expected.poses[k].R).cwiseAbs().maxCoeff(), kRelative) << k;
  }
  ASSERT_EQ(actual.points.size(), expected.points.size());
  for (std::size_t i = 0; i < expected.points.size(); ++i)
    expect_relative(expected.points[i], actual.points[i], kRelative);
  ASSERT_EQ(actual.smr.size(), expected.smr.size());
  for (std::size_t k = 0; k < expected.smr.size(); ++k)
    for (std::size_t i = 0; i < 3; ++i) expect_relative(expected.smr[k][i], actual.smr[k][i], kRelative);
}

constexpr MeasurementKind kKinds[] = {MeasurementKind::pose, MeasurementKind::smr3, MeasurementKind::point,
                                      MeasurementKind::points};

/// The columns of a canonical table reversed: every column moves.
void reverse(Table& t) {
  for (std::size_t i = 0; i + 1 < t.header.size(); ++i) t.move(t.header.size() - 1, i);
}

// ---------------------------------------------------------------- order and other columns

TEST(MeasurementColumns, ShuffledWithATimeColumnReadsAsTheCanonicalFile) {
  for (const MeasurementKind kind : kKinds) {
    SCOPED_TRACE(kind_name(kind));
    const std::string canonical = canonical_text(kind);
    Table t = table(canonical);
    reverse(t);
    t.insert(0, "time", "17.");
    ReadNotes notes;
    const MeasurementSet shuffled = parse_columns(t.text(), {}, &notes);
    expect_identical(parse_columns(canonical), shuffled);
    EXPECT_THAT(notes.warnings, ElementsAre(fmt::format("cal.csv:1: ignored column 'time' (not a joint or {} column)",
                                                        kind_name(kind))));
  }
}

TEST(MeasurementColumns, OneWarningNamesEveryIgnoredColumn) {
  Table t = table(canonical_text(MeasurementKind::pose));
  t.insert(0, "time", "");
  t.insert(3, "index", "");
  ReadNotes notes;
  parse_columns(t.text(), {}, &notes);
  EXPECT_THAT(notes.warnings, ElementsAre("cal.csv:1: ignored columns 'time', 'index' (not a joint or pose column)"));
}

TEST(MeasurementColumns, CanonicalFileHasNoWarnings) {
  ReadNotes notes;
  parse_columns(canonical_text(MeasurementKind::smr3), {}, &notes);
  EXPECT_TRUE(notes.warnings.empty());
  EXPECT_EQ(notes.units.length, "m");
  EXPECT_EQ(notes.units.angle, "rad");
  EXPECT_TRUE(notes.units.columns.empty());
}

TEST(MeasurementColumns, PoseWinsOverPointAndNamesAreCaseInsensitive) {
  Table t = table(canonical_text(MeasurementKind::pose));
  t.move(3, 9);  // x after the quaternion
  t.header[t.column("qw")] = "QW";
  expect_identical(parse_columns(canonical_text(MeasurementKind::pose)), parse_columns(t.text()));
}

TEST(MeasurementColumns, StrictColumnsRefusesOtherColumns) {
  Table t = table(canonical_text(MeasurementKind::point));
  t.insert(4, "time", "");
  t.insert(1, "sample", "");
  ReadOptions strict;
  strict.strict_columns = true;
  EXPECT_EQ(parse_columns_error(t.text(), strict),
            "cal.csv:1: column 'sample': header: not a joint or point column, and --strict-columns makes other "
            "columns an error (the header's others: 'sample', 'time')");
  EXPECT_NO_THROW(parse_columns(canonical_text(MeasurementKind::point), strict));
}

TEST(MeasurementColumns, TargetsWithoutJointsInAnyOrder) {
  const std::string text = "qz,qy,qx,qw,z,y,x,pose\n0,0,0,1,3,2,1,a\n";
  std::istringstream in(text);
  ReadNotes notes;
  const MeasurementSet set = parse_targets(in, "targets.csv", {}, &notes);
  EXPECT_EQ(set.dof(), 0);
  EXPECT_EQ(set.poses[0].p, Vec3(1, 2, 3));
  EXPECT_THAT(notes.warnings, ElementsAre("targets.csv:1: ignored column 'pose' (not a joint or pose column)"));
}

TEST(MeasurementColumns, JointsFileInAnyOrderIgnoresOtherColumnsSilently) {
  std::istringstream in("status,q2,q1[deg],residual\nreached,0.5,90,1e-9\n");
  ReadNotes notes;
  ReadOptions strict;
  strict.strict_columns = true;  // not for joints files: a compensation's output has its own columns
  const Eigen::MatrixXd q = parse_joints(in, "seeds.csv", strict, &notes);
  ASSERT_EQ(q.rows(), 2);
  EXPECT_NEAR(q(0, 0), std::numbers::pi / 2, 1e-15);
  EXPECT_EQ(q(1, 0), 0.5);
  EXPECT_TRUE(notes.warnings.empty());
}

// ---------------------------------------------------------------- quoted fields

TEST(MeasurementColumns, QuotedFields) {
  const std::string text = "\"q1\",\"x\" , y,\"z\",\"note\"\n"
                           "\"0.25\",\"1.5\",2,\" 3 \",\"a \"\"quoted\"\", comma-holding note\"\n"
                           "0.5,4,5,6,\"\"\n";
  ReadNotes notes;
  const MeasurementSet set = parse_columns(text, {}, &notes);
  expect_identical(parse_columns("q1,x,y,z\n0.25,1.5,2,3\n0.5,4,5,6\n"), set);
  EXPECT_THAT(notes.warnings, ElementsAre("cal.csv:1: ignored column 'note' (not a joint or point column)"));
}

TEST(MeasurementColumns, QuotedHeaderNameWithACommaIsOneColumn) {
  ReadNotes notes;
  parse_columns("q1,x,y,z,\"time, s\"\n1,2,3,4,5\n", {}, &notes);
  EXPECT_THAT(notes.warnings, ElementsAre("cal.csv:1: ignored column 'time, s' (not a joint or point column)"));
}

TEST(MeasurementErrors, UnterminatedQuoteNamesLineAndColumn) {
  EXPECT_EQ(parse_columns_error("q1,x,y,z\n# c\n1,2,\"3,4\n"),
            "cal.csv:3: column 3: unterminated quoted field: the closing '\"' is missing (a quoted field must end on "
            "its line)");
  EXPECT_EQ(parse_columns_error("q1,\"x,y,z\n"),
            "cal.csv:1: column 2: unterminated quoted field: the closing '\"' is missing (a quoted field must end on "
            "its line)");
}

TEST(MeasurementErrors, TextAfterAClosingQuote) {
  EXPECT_EQ(parse_columns_error("q1,x,y,z\n1,\"2\"5,3,4\n"),
            "cal.csv:2: column 2: text after the closing quote of a quoted field: '5'");
}

// ---------------------------------------------------------------- units

/// The canonical table with lengths in mm and angles in degrees.
Table scaled(MeasurementKind kind, bool suffixes) {
  Table t = table(canonical_text(kind));
  for (std::string& name : t.header) {
    const bool joint = name[0] == 'q' && name.size() == 2 && name[1] >= '1' && name[1] <= '9';
    const bool quaternion = name[0] == 'q' && !joint;
    if (quaternion) continue;
    t.scale(name, joint ? 180 / std::numbers::pi : 1000);
    if (suffixes) name += joint ? "[deg]" : " [mm]";
  }
  return t;
}

TEST(MeasurementUnits, MillimetresAndDegreesByOption) {
  ReadOptions o;
  o.length_unit = LengthUnit::mm;
  o.angle_unit = AngleUnit::deg;
  for (const MeasurementKind kind : kKinds) {
    SCOPED_TRACE(kind_name(kind));
    ReadNotes notes;
    const MeasurementSet set = parse_columns(scaled(kind, false).text(), o, &notes);
    expect_close(parse_columns(canonical_text(kind)), set);
    EXPECT_EQ(notes.units.length, "mm");
    EXPECT_EQ(notes.units.angle, "deg");
    EXPECT_TRUE(notes.units.columns.empty());
  }
}

TEST(MeasurementUnits, HeaderSuffixesOverrideTheOption) {
  for (const MeasurementKind kind : kKinds) {
    SCOPED_TRACE(kind_name(kind));
    ReadNotes notes;
    Table t = scaled(kind, true);
    reverse(t);
    const MeasurementSet set = parse_columns(t.text(), {}, &notes);  // options: m, rad
    expect_close(parse_columns(canonical_text(kind)), set);
    EXPECT_EQ(notes.units.length, "mm");
    EXPECT_EQ(notes.units.angle, "deg");
  }
}

TEST(MeasurementUnits, ColumnsWithAnotherUnitThanTheFileAreListed) {
  ReadOptions o;
  o.length_unit = LengthUnit::mm;
  o.joint_types = {JointType::revolute, JointType::prismatic};
  ReadNotes notes;
  const MeasurementSet set = parse_columns("q2[mm],q1[deg],x,y,z[m]\n250,90,1000,2000,3\n", o, &notes);
  EXPECT_NEAR(set.joints(0, 0), std::numbers::pi / 2, 1e-15);
  EXPECT_DOUBLE_EQ(set.joints(1, 0), 0.25);
  EXPECT_DOUBLE_EQ(set.poses[0].p.x(), 1);
  EXPECT_DOUBLE_EQ(set.poses[0].p.y(), 2);
  EXPECT_EQ(set.poses[0].p.z(), 3);
  // Lengths: q2 and x, y in mm (the option), z in m: the file's length unit is the option's.
  EXPECT_EQ(notes.units.length, "mm");
  EXPECT_EQ(notes.units.angle, "deg");
  EXPECT_THAT(notes.units.columns, ElementsAre(std::pair<std::string, std::string>{"z", "m"}));
}

TEST(MeasurementUnits, PrismaticJointTakesTheLengthUnit) {
  ReadOptions o;
  o.length_unit = LengthUnit::in;
  o.angle_unit = AngleUnit::deg;
  o.joint_types = {JointType::revolute, JointType::prismatic};
  const MeasurementSet set = parse_columns("q1,q2,x,y,z\n180,10,1,2,3\n", o);
  EXPECT_NEAR(set.joints(0, 0), std::numbers::pi, 1e-15);
  EXPECT_NEAR(set.joints(1, 0), 0.254, 1e-16);
  EXPECT_NEAR(set.poses[0].p.z(), 3 * 0.0254, 1e-16);
}

TEST(MeasurementUnits, MicrometresAndItsSpellings) {
  for (const std::string unit : {"um", "UM", "\xC2\xB5m", "\xCE\xBCm"}) {
    SCOPED_TRACE(unit);
    EXPECT_NEAR(parse_columns("q1,x[" + unit + "],y,z\n0,5,0,0\n").poses[0].p.x(), 5e-6, 1e-21);
  }
}

TEST(MeasurementUnits, WrittenBackInSiWithPlainHeaders) {
  ReadOptions o;
  o.length_unit = LengthUnit::mm;
  o.angle_unit = AngleUnit::deg;
  std::ostringstream out;
  write_measurements(out, parse_columns(scaled(MeasurementKind::smr3, false).text(), o));
  const Table written = table(out.str());
  EXPECT_EQ(written.header, table(canonical_text(MeasurementKind::smr3)).header);
  expect_close(parse_columns(canonical_text(MeasurementKind::smr3)), parse_columns(out.str()));
}

TEST(MeasurementErrors, UnknownUnitNamesTheColumn) {
  EXPECT_EQ(parse_columns_error("q1,x[furlong],y,z\n1,2,3,4\n"),
            "cal.csv:1: column 'x': header: unknown unit 'furlong': lengths are m, mm, um or in, angles rad or deg");
}

TEST(MeasurementErrors, UnitOfTheWrongKind) {
  ReadOptions o;
  o.joint_types = {JointType::revolute, JointType::prismatic};
  EXPECT_EQ(parse_columns_error("q1[mm],q2,x,y,z\n1,2,3,4,5\n", o),
            "cal.csv:1: column 'q1': header: joint 1 is revolute, so its unit is an angle (rad or deg), not 'mm'");
  EXPECT_EQ(parse_columns_error("q1,q2[deg],x,y,z\n1,2,3,4,5\n", o),
            "cal.csv:1: column 'q2': header: joint 2 is prismatic, so its unit is a length (m, mm, um or in), not "
            "'deg'");
  EXPECT_EQ(parse_columns_error("q1,x,y[deg],z\n1,2,3,4\n"),
            "cal.csv:1: column 'y': header: a position, so its unit is a length (m, mm, um or in), not 'deg'");
  EXPECT_EQ(parse_columns_error("q1,x,y,z,qw[deg],qx,qy,qz\n1,2,3,4,1,0,0,0\n"),
            "cal.csv:1: column 'qw': header: a quaternion component is unitless; remove the unit '[deg]'");
}

TEST(MeasurementErrors, MalformedUnitSuffix) {
  EXPECT_EQ(parse_columns_error("q1,x[mm,y,z\n1,2,3,4\n"),
            "cal.csv:1: column 'x[mm': header: a unit is written as a suffix in brackets at the end of the name, as "
            "in 'x[mm]'");
}

TEST(MeasurementErrors, UnitsOfIgnoredColumnsAreTheirOwn) {
  ReadNotes notes;
  EXPECT_NO_THROW(parse_columns("time[s],q1,x,y,z\n0,1,2,3,4\n", {}, &notes));
  EXPECT_THAT(notes.warnings, ElementsAre("cal.csv:1: ignored column 'time' (not a joint or point column)"));
}

// ---------------------------------------------------------------- header errors

TEST(MeasurementErrors, DuplicateColumnNamesBoth) {
  EXPECT_EQ(parse_columns_error("q1,x,y,z,X[mm]\n1,2,3,4,5\n"),
            "cal.csv:1: column 'x': header: duplicate column: columns 2 and 5 have the same name");
  EXPECT_EQ(parse_columns_error("q1,q2,q1,x,y,z\n1,2,3,4,5,6\n"),
            "cal.csv:1: column 'q1': header: duplicate column: columns 1 and 3 have the same name");
  EXPECT_EQ(parse_columns_error("q1,time,x,y,z,Time\n1,2,3,4,5,6\n"),
            "cal.csv:1: column 'Time': header: duplicate column: columns 2 and 6 have the same name");
}

TEST(MeasurementErrors, GapInTheJointColumnsNamesTheMissingOne) {
  EXPECT_EQ(parse_columns_error("x,y,z,q4,q1,q2\n"),
            "cal.csv:1: column 'q3': header: joint column missing: the joint columns are q1..qn without gaps, and "
            "q4 is there");
}

TEST(MeasurementErrors, TwoUnrelatedCompleteKinds) {
  EXPECT_EQ(parse_columns_error("q1,x,y,z,t1x,t1y,t1z,t2x,t2y,t2z,t3x,t3y,t3z\n"),
            "cal.csv:1: header: the columns of both smr3 and point data are there; a file holds one kind");
}

TEST(MeasurementErrors, PartOfAPoseIsNotReadAsPointData) {
  EXPECT_EQ(parse_columns_error("q1,x,y,z,qw,qx,qy\n1,2,3,4,1,0,0\n"),
            "cal.csv:1: column 'qw': header: not a column of point data (x,y,z), which the header has");
}

TEST(MeasurementErrors, PointsColumnMissing) {
  EXPECT_EQ(parse_columns_error("q1,p1x,p1y,p1z,p2x,p2y,p2z,p3x,p3z\n"),
            "cal.csv:1: column 'p3y': header: points column missing: points data has p1x,p1y,p1z,...,p3x,p3y,p3z, "
            "three columns per point");
}

TEST(MeasurementErrors, RowFieldCountOfAShuffledFileShowsTheHeader) {
  EXPECT_EQ(parse_columns_error("time,x,y,z,q1\n1,2,3,4\n"),
            "cal.csv:2: expected 5 fields (as in the header: time,x,y,z,q1), got 4");
}

TEST(MeasurementErrors, BadNumberInAShuffledFileNamesItsColumn) {
  EXPECT_EQ(parse_columns_error("z[mm],time,x,y,q1\n1,2,3,abc,4\n"),
            "cal.csv:2: column 'y': expected a number, got 'abc'");
}

// ---------------------------------------------------------------- unit names

TEST(MeasurementUnits, OptionValues) {
  EXPECT_EQ(parse_length_unit("mm"), LengthUnit::mm);
  EXPECT_EQ(parse_length_unit("IN"), LengthUnit::in);
  EXPECT_EQ(parse_length_unit("cm"), std::nullopt);
  EXPECT_EQ(parse_angle_unit("Deg"), AngleUnit::deg);
  EXPECT_EQ(parse_angle_unit("grad"), std::nullopt);
  EXPECT_EQ(si_factor(LengthUnit::in), 0.0254);
  EXPECT_EQ(si_factor(AngleUnit::deg) * 180, std::numbers::pi);
}

}  // namespace
}  // namespace poecal
