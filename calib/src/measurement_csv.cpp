// Measurement files: CSV with one header row that names the joint columns
// q1..qn and the kind of data (DESIGN.md, Measurement files).
#include "poecal/calib/measurement.hpp"

#include "poecal/calib/error.hpp"
#include "poecal/calib/model.hpp"
#include "poecal/calib/numbers.hpp"

#include <fmt/format.h>

#include <array>
#include <cassert>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>
#include <iterator>
#include <ostream>
#include <span>
#include <system_error>

namespace poecal {
namespace {

/// Lines are read into a buffer of this size, so a hostile file (one huge line)
/// cannot exhaust memory; real rows are a few hundred characters.
constexpr std::size_t kMaxLineLength = 64 * 1024;

/// A row holds q1..qn and at most a few dozen marker coordinates; a row with
/// more fields than this is not a measurement file (or a hostile one).
constexpr std::size_t kMaxFields = 256;

/// Points data: at least the three points that give the body's frame.
constexpr std::size_t kMinBodyPoints = 3;

/// A quaternion further than this from unit norm is a data error (wrong column,
/// truncated digits), not rounding, so it is rejected rather than normalised.
constexpr double kQuaternionNormTolerance = 1e-3;

/// SMR points closer than this are one point measured twice: laser trackers
/// resolve about 1e-5 m.
constexpr double kSmrMinDistance = 1e-6;

/// Below this sine of the angle between T1T3 and T1T2 the normal z of the SMR
/// plane, and so the frame's orientation, is dominated by measurement noise.
constexpr double kSmrMinSine = 1e-3;

constexpr std::string_view kBom = "\xEF\xBB\xBF";
constexpr std::string_view kBlank = " \t\r\v\f";

constexpr std::array<std::string_view, 7> kPoseColumns{"x", "y", "z", "qw", "qx", "qy", "qz"};
constexpr std::array<std::string_view, 9> kSmr3Columns{"t1x", "t1y", "t1z", "t2x", "t2y",
                                                       "t2z", "t3x", "t3y", "t3z"};
constexpr std::array<std::string_view, 3> kPointColumns{"x", "y", "z"};

struct KindColumns {
  MeasurementKind kind;
  std::string_view name;
  std::span<const std::string_view> columns;
};

constexpr std::array<KindColumns, 3> kKinds{{
    {MeasurementKind::pose, "pose", kPoseColumns},
    {MeasurementKind::smr3, "smr3", kSmr3Columns},
    {MeasurementKind::point, "point", kPointColumns},
}};

const KindColumns& kind_columns(MeasurementKind kind) {
  for (const KindColumns& k : kKinds)
    if (k.kind == kind) return k;
  assert(false && "unknown MeasurementKind");
  return kKinds.front();
}

std::string_view trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(kBlank);
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(kBlank) - first + 1);
}

/// Fills `fields` (reused across rows) with the trimmed comma-separated fields.
void split_fields(std::string_view line, std::vector<std::string_view>& fields, std::string_view source,
                  std::size_t line_number) {
  fields.clear();
  for (;;) {
    if (fields.size() == kMaxFields)
      throw_input_error(source, line_number, "", "more than {} fields; a measurement row has q1..qn and its data",
                        kMaxFields);
    const std::size_t comma = line.find(',');
    fields.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return;
    line.remove_prefix(comma + 1);
  }
}

char ascii_lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

/// Header names are matched case-insensitively: spreadsheets and tracker
/// software write "X" or "QW" as often as "x" or "qw".
bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (ascii_lower(a[i]) != ascii_lower(b[i])) return false;
  return true;
}

std::string join(std::span<const std::string_view> names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ',';
    out += n;
  }
  return out;
}

std::string joint_columns_text(std::size_t dof) {
  return dof == 1 ? "q1" : fmt::format("q1..q{}", dof);
}

/// "x,y,z,qw,qx,qy,qz (pose), t1x,...,t3z (smr3), x,y,z (point) or p1x,...", for messages.
std::string accepted_column_groups() {
  return fmt::format("{} (pose), {} (smr3), {} (point) or p1x,p1y,p1z,...,pkx,pky,pkz (points, k >= {})",
                     join(kPoseColumns), join(kSmr3Columns), join(kPointColumns), kMinBodyPoints);
}

/// p1x,p1y,p1z,...,pkx,pky,pkz: the columns of points data, named once for
/// every k a row can hold.
std::span<const std::string_view> points_columns(std::size_t k) {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (std::size_t i = 1; 3 * i <= kMaxFields; ++i)
      for (const char axis : {'x', 'y', 'z'}) n.push_back(fmt::format("p{}{}", i, axis));
    return n;
  }();
  static const std::vector<std::string_view> views(names.begin(), names.end());
  assert(3 * k <= views.size());
  return std::span<const std::string_view>(views).first(3 * k);
}

std::span<const std::string_view> data_columns(MeasurementKind kind, std::size_t points_per_pose) {
  return kind == MeasurementKind::points ? points_columns(points_per_pose) : kind_columns(kind).columns;
}

/// Physical lines of a stream, numbered from 1. istream::getline into a fixed
/// buffer stops at kMaxLineLength instead of growing a string without bound.
class LineReader {
 public:
  LineReader(std::istream& in, std::string_view source)
      : in_(in), source_(source), buffer_(kMaxLineLength + 1) {}

  /// The next line that is neither blank nor a '#' comment, trimmed, without the
  /// BOM and the line ending; false at the end of the input. The view is valid
  /// until the next call.
  bool next_content(std::string_view& line) {
    while (next_physical(line)) {
      line = trim(line);
      if (!line.empty() && line.front() != '#') return true;
    }
    return false;
  }

  std::size_t line_number() const { return line_number_; }

 private:
  bool next_physical(std::string_view& line) {
    in_.getline(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    const auto extracted = static_cast<std::size_t>(in_.gcount());
    if (in_.bad()) throw_input_error(source_, line_number_ + 1, "", "read error");
    if (in_.fail()) {
      if (extracted == 0) return false;  // end of input
      throw_input_error(source_, line_number_ + 1, "",
                        "line longer than {} characters; a measurement row is much shorter",
                        kMaxLineLength);
    }
    ++line_number_;
    // Without eof the '\n' was extracted too, but not stored.
    line = {buffer_.data(), in_.eof() ? extracted : extracted - 1};
    if (line_number_ == 1 && line.starts_with(kBom)) line.remove_prefix(kBom.size());
    return true;
  }

  std::istream& in_;
  std::string_view source_;
  std::vector<char> buffer_;
  std::size_t line_number_ = 0;
};

/// The columns of a file as its header names them.
struct Layout {
  MeasurementKind kind;
  std::size_t dof;
  std::span<const std::string_view> data_columns;

  std::size_t field_count() const { return dof + data_columns.size(); }

  /// Built only for messages, so rows need no per-field strings.
  std::string column_name(std::size_t i) const {
    return i < dof ? fmt::format("q{}", i + 1) : std::string(data_columns[i - dof]);
  }

  std::string describe() const {
    if (dof == 0) return join(data_columns);  // targets without seed joints
    if (kind == MeasurementKind::points) {
      const std::size_t k = data_columns.size() / 3;
      return fmt::format("{},p1x,p1y,p1z,...,p{}x,p{}y,p{}z: {} points", joint_columns_text(dof), k, k, k, k);
    }
    return fmt::format("{},{}", joint_columns_text(dof), join(data_columns));
  }
};

bool looks_like_joint_column(std::string_view name) {
  if (name.size() < 2 || ascii_lower(name[0]) != 'q') return false;
  for (char c : name.substr(1))
    if (c < '0' || c > '9') return false;
  return true;
}

/// The number of leading columns q1, q2, ..., qn; throws unless n >= 1 and they
/// come in order.
std::size_t leading_joint_columns(std::span<const std::string_view> names, std::string_view source,
                                  std::size_t line, bool joints_optional) {
  std::size_t dof = 0;
  while (dof < names.size() && looks_like_joint_column(names[dof])) {
    const std::string expected = fmt::format("q{}", dof + 1);
    if (!iequals(names[dof], expected)) {
      if (dof == 0) break;
      throw_input_error(source, line, "",
                        "header: joint columns must be q1..qn in order: expected '{}' after "
                        "'q{}', got '{}'",
                        expected, dof, names[dof]);
    }
    ++dof;
  }
  if (dof == 0 && !joints_optional)
    throw_input_error(source, line, "", "header: expected the joint columns q1..qn first, got '{}'",
                      names.front());
  return dof;
}

bool names_match(std::span<const std::string_view> names, std::span<const std::string_view> group) {
  if (names.size() != group.size()) return false;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!iequals(names[i], group[i])) return false;
  return true;
}

/// The columns of points data: p1x,p1y,p1z,...,pkx,pky,pkz in order, k >= 3.
std::span<const std::string_view> points_header(std::span<const std::string_view> rest, std::string_view source,
                                                std::size_t line, std::size_t dof) {
  if (rest.size() % 3 != 0)
    throw_input_error(source, line, std::string(rest.back()),
                      "header: points data has three columns per point (pNx,pNy,pNz); after {} there are {} "
                      "columns, not a multiple of 3",
                      joint_columns_text(dof), rest.size());
  const std::size_t k = rest.size() / 3;
  if (k < kMinBodyPoints)
    throw_input_error(source, line, std::string(rest.back()),
                      "header: points data needs at least {} points of the rigid body (p1x..p{}z), got {}",
                      kMinBodyPoints, kMinBodyPoints, k);
  const auto expected = points_columns(k);
  for (std::size_t i = 0; i < rest.size(); ++i)
    if (!iequals(rest[i], expected[i]))
      throw_input_error(source, line, std::string(rest[i]),
                        "header: points columns must be p1x,p1y,p1z,...,p{}z in order: expected '{}' as column {}",
                        k, expected[i], dof + i + 1);
  return expected;
}

Layout parse_header(std::span<const std::string_view> names, std::string_view source,
                    std::size_t line, bool joints_optional) {
  for (std::string_view n : names)
    if (n.find(';') != std::string_view::npos)
      throw_input_error(source, line, "",
                        "header: columns must be separated by ',', found ';' in '{}' (a file "
                        "exported with a decimal comma?)",
                        n);
  const std::size_t dof = leading_joint_columns(names, source, line, joints_optional);
  const auto rest = names.subspan(dof);
  for (const KindColumns& k : kKinds)
    if (names_match(rest, k.columns)) return {k.kind, dof, k.columns};
  if (!rest.empty() && iequals(rest.front(), "p1x"))
    return {MeasurementKind::points, dof, points_header(rest, source, line, dof)};
  throw_input_error(source, line, "",
                    "header: after the joint columns {} expected one of {}; got '{}'",
                    joint_columns_text(dof), accepted_column_groups(), join(rest));
}

/// One data row split into fields, with what its messages need.
struct Row {
  const Layout& layout;
  std::span<const std::string_view> fields;
  std::string_view source;
  std::size_t line;

  template <typename... Args>
  [[noreturn]] void fail(std::size_t column, fmt::format_string<Args...> format,
                         Args&&... args) const {
    throw_input_error(source, line, layout.column_name(column), format,
                      std::forward<Args>(args)...);
  }

  void check_field_count() const {
    const std::size_t expected = layout.field_count();
    if (fields.size() == expected) return;
    if (fields.size() > expected) check_no_decimal_comma(expected);
    throw_input_error(source, line, "", "expected {} fields ({}), got {}", expected, layout.describe(),
                      fields.size());
  }

  /// A row split into too many fields by decimal commas ("0,25" for 0.25) is
  /// reported at the first such number, not as a bare field count.
  void check_no_decimal_comma(std::size_t expected) const {
    for (std::size_t i = 0; i + 1 < fields.size() && i < expected; ++i)
      if (looks_like_decimal_comma(fields[i], fields[i + 1]))
        fail(i, "expected {} fields ({}), got {}: '{},{}' looks like a number with a decimal comma; write {}.{}",
             expected, layout.describe(), fields.size(), fields[i], fields[i + 1], fields[i], fields[i + 1]);
  }

  /// A finite double, read by from_chars: locale independent, the whole field.
  double number(std::size_t column) const {
    const ParsedNumber n = parse_number(fields[column]);
    if (!n) fail(column, "{}", number_error_text(n.error, fields[column]));
    return n.value;
  }

  Vec3 point(std::size_t first) const {
    // Separate statements: the first bad column is the one reported.
    const double x = number(first);
    const double y = number(first + 1);
    const double z = number(first + 2);
    return {x, y, z};
  }

  SE3 pose(std::size_t first) const {
    SE3 g;
    g.p = point(first);
    const std::size_t qw = first + 3;
    const double w = number(qw), x = number(qw + 1), y = number(qw + 2), z = number(qw + 3);
    const double norm = std::sqrt(w * w + x * x + y * y + z * z);
    if (!(std::abs(norm - 1) <= kQuaternionNormTolerance))
      fail(qw, "expected a unit quaternion (qw,qx,qy,qz), got norm {:.6g} (tolerance {})", norm,
           kQuaternionNormTolerance);
    g.R = rotation_from_quaternion(w, x, y, z);
    return g;
  }
};

/// Appends one row's joints (to `joints`, pose-major) and measurement to `set`.
void append_row(const Row& row, MeasurementSet& set, std::vector<double>& joints) {
  const std::size_t dof = row.layout.dof;
  for (std::size_t j = 0; j < dof; ++j) joints.push_back(row.number(j));
  switch (row.layout.kind) {
    case MeasurementKind::pose:
      set.poses.push_back(row.pose(dof));
      break;
    case MeasurementKind::smr3: {
      const Vec3 t1 = row.point(dof), t2 = row.point(dof + 3), t3 = row.point(dof + 6);
      const SmrPoints t{t1, t2, t3};
      set.poses.push_back(smr_frame(t, row.source, row.line));
      set.smr.push_back(t);
      break;
    }
    case MeasurementKind::point:
      set.poses.push_back({Mat3::Identity(), row.point(dof)});
      break;
    case MeasurementKind::points: {
      const std::size_t first = set.points.size();
      for (std::size_t i = 0; i < set.points_per_pose; ++i) set.points.push_back(row.point(dof + 3 * i));
      const SmrPoints t{set.points[first], set.points[first + 1], set.points[first + 2]};
      set.poses.push_back(smr_frame(t, row.source, row.line));
      break;
    }
  }
  set.lines.push_back(row.line);
}

/// Shortest round-trip digits ("{}"): parse_measurements reads back the same double.
void append_number(fmt::memory_buffer& row, double value) {
  if (row.size() != 0) row.push_back(',');
  fmt::format_to(std::back_inserter(row), "{}", value);
}

void append_point(fmt::memory_buffer& row, const Vec3& p) {
  for (int i = 0; i < 3; ++i) append_number(row, p[i]);
}

void append_measurement(fmt::memory_buffer& row, const MeasurementSet& set, std::size_t k) {
  switch (set.kind) {
    case MeasurementKind::pose: {
      append_point(row, set.poses[k].p);
      const Vec4 q = quaternion_from_rotation(set.poses[k].R);
      for (int i = 0; i < 4; ++i) append_number(row, q[i]);
      break;
    }
    case MeasurementKind::smr3:
      for (const Vec3& t : set.smr[k]) append_point(row, t);
      break;
    case MeasurementKind::point:
      append_point(row, set.poses[k].p);
      break;
    case MeasurementKind::points:
      for (const Vec3& p : set.body_points(k)) append_point(row, p);
      break;
  }
}

void check_smr_points_apart(const SmrPoints& t, std::string_view source, std::size_t line) {
  for (std::size_t i = 0; i < 3; ++i)
    if (!t[i].allFinite())
      throw_input_error(source, line, "", "SMR point T{} is not finite", i + 1);
  constexpr std::array<std::array<std::size_t, 2>, 3> kPairs{{{0, 1}, {0, 2}, {1, 2}}};
  for (const auto& [i, j] : kPairs) {
    const double distance = (t[j] - t[i]).norm();
    if (distance < kSmrMinDistance)
      throw_input_error(
          source, line, "",
          "SMR points T{} and T{} coincide: expected at least {} m apart, got {:.3g} m", i + 1,
          j + 1, kSmrMinDistance, distance);
  }
}

}  // namespace

std::string_view kind_name(MeasurementKind kind) {
  return kind == MeasurementKind::points ? "points" : kind_columns(kind).name;
}

std::span<const Vec3> MeasurementSet::body_points(std::size_t k) const {
  if (kind == MeasurementKind::smr3) return smr[k];
  if (kind == MeasurementKind::points) return std::span<const Vec3>(points).subspan(k * points_per_pose, points_per_pose);
  return {};
}

std::size_t MeasurementSet::body_point_count() const {
  if (kind == MeasurementKind::smr3) return 3;
  return kind == MeasurementKind::points ? points_per_pose : 0;
}

SE3 smr_frame(const SmrPoints& t, std::string_view source, std::size_t line) {
  check_smr_points_apart(t, source, line);
  const Vec3 t13 = t[2] - t[0];
  const Vec3 t12 = t[1] - t[0];
  const Vec3 normal = t13.cross(t12);
  const double sine = normal.norm() / (t13.norm() * t12.norm());
  if (!(sine >= kSmrMinSine))  // also NaN, from overflowing coordinates
    throw_input_error(source, line, "",
                      "SMR points T1, T2, T3 are nearly collinear: expected the sine of the angle "
                      "between T1T3 and T1T2 to be at least {}, got {:.3g}",
                      kSmrMinSine, sine);
  const Vec3 x = t13.normalized();
  const Vec3 z = normal.normalized();
  SE3 g;
  g.R.col(0) = x;
  g.R.col(1) = z.cross(x);
  g.R.col(2) = z;
  g.p = t[0];
  return g;
}

namespace {

std::ifstream open_measurement_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw_input_error(path, 0, "", "cannot open measurement file '{}': it is a directory", path);
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw_input_error(path, 0, "", "cannot open measurement file '{}': {}", path,
                      error != 0 ? std::generic_category().message(error) : "unknown error");
  }
  return in;
}

MeasurementSet parse_rows(std::istream& in, const std::string& source, bool joints_optional) {
  LineReader reader(in, source);
  std::vector<std::string_view> fields;
  std::string_view line;
  if (!reader.next_content(line))
    throw_input_error(source, 0, "",
                      "empty file: expected a header row of the joint columns q1..qn followed by "
                      "{}",
                      accepted_column_groups());
  split_fields(line, fields, source, reader.line_number());
  const std::size_t header_line = reader.line_number();
  const Layout layout = parse_header(fields, source, header_line, joints_optional);

  MeasurementSet set;
  set.source = source;
  set.kind = layout.kind;
  if (layout.kind == MeasurementKind::points) set.points_per_pose = layout.data_columns.size() / 3;
  set.header_line = header_line;
  std::vector<double> joints;  // pose-major, so it maps onto the dof x m matrix
  while (reader.next_content(line)) {
    split_fields(line, fields, source, reader.line_number());
    const Row row{layout, fields, source, reader.line_number()};
    row.check_field_count();
    append_row(row, set, joints);
  }
  if (set.size() == 0)
    throw_input_error(source, 0, "", "no data rows after the header on line {}", header_line);
  set.joints = Eigen::Map<const Eigen::MatrixXd>(
      joints.data(), static_cast<Eigen::Index>(layout.dof), static_cast<Eigen::Index>(set.size()));
  return set;
}

}  // namespace

MeasurementSet parse_measurements(std::istream& in, const std::string& source) {
  return parse_rows(in, source, false);
}

MeasurementSet parse_targets(std::istream& in, const std::string& source) {
  MeasurementSet set = parse_rows(in, source, true);
  if (set.kind != MeasurementKind::pose)
    throw_input_error(source, set.header_line, "", "header: targets are tool poses: expected the columns {}, got {} data",
                      join(kind_columns(MeasurementKind::pose).columns), kind_name(set.kind));
  return set;
}

Eigen::MatrixXd parse_joints(std::istream& in, const std::string& source) {
  LineReader reader(in, source);
  std::vector<std::string_view> fields;
  std::string_view line;
  if (!reader.next_content(line))
    throw_input_error(source, 0, "", "empty file: expected a header row of the joint columns q1..qn");
  split_fields(line, fields, source, reader.line_number());
  const std::size_t header_line = reader.line_number();
  const std::size_t columns = fields.size();
  const Layout layout{MeasurementKind::pose, leading_joint_columns(fields, source, header_line, false), {}};
  std::vector<double> joints;  // pose-major
  while (reader.next_content(line)) {
    split_fields(line, fields, source, reader.line_number());
    if (fields.size() != columns)
      throw_input_error(source, reader.line_number(), "", "expected {} fields as in the header, got {}", columns,
                        fields.size());
    const Row row{layout, fields, source, reader.line_number()};
    for (std::size_t j = 0; j < layout.dof; ++j) joints.push_back(row.number(j));
  }
  if (joints.empty()) throw_input_error(source, 0, "", "no data rows after the header on line {}", header_line);
  const auto dof = static_cast<Eigen::Index>(layout.dof);
  return Eigen::Map<const Eigen::MatrixXd>(joints.data(), dof, static_cast<Eigen::Index>(joints.size()) / dof);
}

Eigen::MatrixXd read_joints(const std::string& path) {
  std::ifstream in = open_measurement_file(path);
  return parse_joints(in, path);
}

void write_joints(std::ostream& out, const Eigen::MatrixXd& joints) {
  fmt::memory_buffer row;
  for (Eigen::Index j = 0; j < joints.rows(); ++j) fmt::format_to(std::back_inserter(row), "{}q{}", j ? "," : "", j + 1);
  row.push_back('\n');
  out.write(row.data(), static_cast<std::streamsize>(row.size()));
  for (Eigen::Index k = 0; k < joints.cols(); ++k) {
    row.clear();  // append_number separates from what the row holds
    for (Eigen::Index j = 0; j < joints.rows(); ++j) append_number(row, joints(j, k));
    row.push_back('\n');
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
}

MeasurementSet read_measurements(const std::string& path) {
  std::ifstream in = open_measurement_file(path);
  return parse_measurements(in, path);
}

MeasurementSet read_targets(const std::string& path) {
  std::ifstream in = open_measurement_file(path);
  return parse_targets(in, path);
}

void write_measurements(std::ostream& out, const MeasurementSet& set) {
  assert(set.joints.cols() == static_cast<Eigen::Index>(set.size()));
  assert(set.kind != MeasurementKind::smr3 || set.smr.size() == set.size());
  assert(set.kind != MeasurementKind::points || set.points.size() == set.size() * set.points_per_pose);
  const Layout layout{set.kind, static_cast<std::size_t>(set.joints.rows()),
                      data_columns(set.kind, set.points_per_pose)};
  fmt::memory_buffer row;
  for (std::size_t i = 0; i < layout.field_count(); ++i) {
    if (i != 0) row.push_back(',');
    const std::string name = layout.column_name(i);
    row.append(name.data(), name.data() + name.size());
  }
  row.push_back('\n');
  out.write(row.data(), static_cast<std::streamsize>(row.size()));
  for (std::size_t k = 0; k < set.size(); ++k) {
    row.clear();
    for (Eigen::Index j = 0; j < set.joints.rows(); ++j)
      append_number(row, set.joints(j, static_cast<Eigen::Index>(k)));
    append_measurement(row, set, k);
    row.push_back('\n');
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
}

void check_joint_count(const MeasurementSet& set, const Model& model) {
  if (set.dof() == model.dof()) return;
  throw_input_error(set.source, set.header_line, "", "header: expected {} joint columns q1..q{} for robot '{}', found {}",
                    model.dof(), model.dof(), model.name, set.dof());
}

}  // namespace poecal
