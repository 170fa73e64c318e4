// Measurement files: the rows under the header (measurement_columns.hpp),
// read into a MeasurementSet, and the files written back.
#include "poecal/io/measurement_csv.hpp"

#include "csv_lines.hpp"
#include "measurement_columns.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/model.hpp"
#include "poecal/io/numbers.hpp"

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

using detail::accepted_column_groups;
using detail::join;
using detail::Layout;
using detail::LineReader;
using detail::split_fields;

/// One data row split into fields, with what its messages need.
struct Row {
  const Layout& layout;
  std::span<const std::string_view> fields;
  std::string_view source;
  std::size_t line;

  template <typename... Args>
  [[noreturn]] void fail(std::size_t field, fmt::format_string<Args...> format, Args&&... args) const {
    throw_input_error(source, line, layout.column_name(field), format, std::forward<Args>(args)...);
  }

  void check_field_count() const {
    const std::size_t expected = layout.field_count();
    if (fields.size() == expected) return;
    if (fields.size() > expected) check_no_decimal_comma(expected);
    throw_input_error(source, line, "", "expected {} fields ({}), got {}", expected, layout.describe(), fields.size());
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
  double number(std::size_t field) const {
    const ParsedNumber n = parse_number(fields[field]);
    if (!n) fail(field, "{}", number_error_text(n.error, fields[field]));
    return n.value;
  }

  /// Joint j (0-based) in SI.
  double joint(std::size_t j) const { return number(layout.joint_field[j]) * layout.joint_factor[j]; }

  /// Data column i of the kind's columns, in SI.
  double data(std::size_t i) const { return number(layout.data_field[i]) * layout.data_factor[i]; }

  Vec3 point(std::size_t first) const {
    // Separate statements: the first bad column is the one reported.
    const double x = data(first);
    const double y = data(first + 1);
    const double z = data(first + 2);
    return {x, y, z};
  }

  SE3 pose() const {
    SE3 g;
    g.p = point(0);
    const double w = data(3), x = data(4), y = data(5), z = data(6);
    const double norm = std::sqrt(w * w + x * x + y * y + z * z);
    if (!(std::abs(norm - 1) <= kQuaternionNormTolerance))
      fail(layout.data_field[3], "expected a unit quaternion (qw,qx,qy,qz), got norm {:.6g} (tolerance {})", norm,
           kQuaternionNormTolerance);
    g.R = rotation_from_quaternion(w, x, y, z);
    return g;
  }
};

/// Appends one row's joints (to `joints`, pose-major) and measurement to `set`.
void append_row(const Row& row, MeasurementSet& set, std::vector<double>& joints) {
  for (std::size_t j = 0; j < row.layout.dof; ++j) joints.push_back(row.joint(j));
  switch (row.layout.kind) {
    case MeasurementKind::pose: set.poses.push_back(row.pose()); break;
    case MeasurementKind::smr3: {
      const Vec3 t1 = row.point(0), t2 = row.point(3), t3 = row.point(6);
      const SmrPoints t{t1, t2, t3};
      set.poses.push_back(smr_frame(t, row.source, row.line));
      set.smr.push_back(t);
      break;
    }
    case MeasurementKind::point: set.poses.push_back({Mat3::Identity(), row.point(0)}); break;
    case MeasurementKind::points: {
      const std::size_t first = set.points.size();
      for (std::size_t i = 0; i < set.points_per_pose; ++i) set.points.push_back(row.point(3 * i));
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
    case MeasurementKind::point: append_point(row, set.poses[k].p); break;
    case MeasurementKind::points:
      for (const Vec3& p : set.body_points(k)) append_point(row, p);
      break;
  }
}

}  // namespace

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

/// The header of a file: its first line that is not blank or a comment.
Layout read_header(LineReader& reader, std::vector<std::string_view>& fields, std::string& unquoted,
                   const std::string& source, detail::HeaderMode mode, const ReadOptions& options, ReadNotes& notes) {
  std::string_view line;
  if (!reader.next_content(line)) {
    if (mode == detail::HeaderMode::joints)
      throw_input_error(source, 0, "", "empty file: expected a header row of the joint columns q1..qn");
    throw_input_error(source, 0, "", "empty file: expected a header row of the joint columns q1..qn and {}",
                      accepted_column_groups());
  }
  split_fields(line, fields, unquoted, source, reader.line_number());
  notes.header_line = reader.line_number();
  return detail::parse_header(fields, source, reader.line_number(), mode, options, notes);
}

MeasurementSet parse_rows(std::istream& in, const std::string& source, detail::HeaderMode mode,
                          const ReadOptions& options, ReadNotes* notes) {
  LineReader reader(in, source);
  std::vector<std::string_view> fields;
  std::string unquoted;
  ReadNotes ignored;
  const Layout layout = read_header(reader, fields, unquoted, source, mode, options, notes ? *notes : ignored);
  const std::size_t header_line = reader.line_number();

  MeasurementSet set;
  set.source = source;
  set.kind = layout.kind;
  if (layout.kind == MeasurementKind::points) set.points_per_pose = layout.data_columns.size() / 3;
  set.header_line = header_line;
  std::vector<double> joints;  // pose-major, so it maps onto the dof x m matrix
  std::string_view line;
  while (reader.next_content(line)) {
    split_fields(line, fields, unquoted, source, reader.line_number());
    const Row row{layout, fields, source, reader.line_number()};
    row.check_field_count();
    append_row(row, set, joints);
  }
  if (set.size() == 0) throw_input_error(source, 0, "", "no data rows after the header on line {}", header_line);
  set.joints = Eigen::Map<const Eigen::MatrixXd>(joints.data(), static_cast<Eigen::Index>(layout.dof),
                                                 static_cast<Eigen::Index>(set.size()));
  return set;
}

}  // namespace

MeasurementSet parse_measurements(std::istream& in, const std::string& source, const ReadOptions& options,
                                  ReadNotes* notes) {
  return parse_rows(in, source, detail::HeaderMode::measurements, options, notes);
}

MeasurementSet parse_targets(std::istream& in, const std::string& source, const ReadOptions& options,
                             ReadNotes* notes) {
  MeasurementSet set = parse_rows(in, source, detail::HeaderMode::targets, options, notes);
  if (set.kind != MeasurementKind::pose)
    throw_input_error(source, set.header_line, "",
                      "header: targets are tool poses: expected the columns {}, got {} data",
                      join(detail::data_columns(MeasurementKind::pose)), kind_name(set.kind));
  return set;
}

Eigen::MatrixXd parse_joints(std::istream& in, const std::string& source, const ReadOptions& options,
                             ReadNotes* notes) {
  LineReader reader(in, source);
  std::vector<std::string_view> fields;
  std::string unquoted;
  ReadNotes ignored;
  const Layout layout =
      read_header(reader, fields, unquoted, source, detail::HeaderMode::joints, options, notes ? *notes : ignored);
  const std::size_t header_line = reader.line_number();
  std::vector<double> joints;  // pose-major
  std::string_view line;
  while (reader.next_content(line)) {
    split_fields(line, fields, unquoted, source, reader.line_number());
    if (fields.size() != layout.field_count())
      throw_input_error(source, reader.line_number(), "", "expected {} fields as in the header, got {}",
                        layout.field_count(), fields.size());
    const Row row{layout, fields, source, reader.line_number()};
    for (std::size_t j = 0; j < layout.dof; ++j) joints.push_back(row.joint(j));
  }
  if (joints.empty()) throw_input_error(source, 0, "", "no data rows after the header on line {}", header_line);
  const auto dof = static_cast<Eigen::Index>(layout.dof);
  return Eigen::Map<const Eigen::MatrixXd>(joints.data(), dof, static_cast<Eigen::Index>(joints.size()) / dof);
}

Eigen::MatrixXd read_joints(const std::string& path, const ReadOptions& options, ReadNotes* notes) {
  std::ifstream in = open_measurement_file(path);
  return parse_joints(in, path, options, notes);
}

void write_joints(std::ostream& out, const Eigen::MatrixXd& joints) {
  fmt::memory_buffer row;
  for (Eigen::Index j = 0; j < joints.rows(); ++j)
    fmt::format_to(std::back_inserter(row), "{}q{}", j ? "," : "", j + 1);
  row.push_back('\n');
  out.write(row.data(), static_cast<std::streamsize>(row.size()));
  for (Eigen::Index k = 0; k < joints.cols(); ++k) {
    row.clear();  // append_number separates from what the row holds
    for (Eigen::Index j = 0; j < joints.rows(); ++j) append_number(row, joints(j, k));
    row.push_back('\n');
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
}

MeasurementSet read_measurements(const std::string& path, const ReadOptions& options, ReadNotes* notes) {
  std::ifstream in = open_measurement_file(path);
  return parse_measurements(in, path, options, notes);
}

MeasurementSet read_targets(const std::string& path, const ReadOptions& options, ReadNotes* notes) {
  std::ifstream in = open_measurement_file(path);
  return parse_targets(in, path, options, notes);
}

void write_measurements(std::ostream& out, const MeasurementSet& set) {
  assert(set.joints.cols() == static_cast<Eigen::Index>(set.size()));
  assert(set.kind != MeasurementKind::smr3 || set.smr.size() == set.size());
  assert(set.kind != MeasurementKind::points || set.points.size() == set.size() * set.points_per_pose);
  fmt::memory_buffer row;
  for (Eigen::Index j = 0; j < set.joints.rows(); ++j) fmt::format_to(std::back_inserter(row), "q{},", j + 1);
  fmt::format_to(std::back_inserter(row), "{}\n", join(detail::data_columns(set.kind, set.points_per_pose)));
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

}  // namespace poecal
