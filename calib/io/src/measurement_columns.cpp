#include "measurement_columns.hpp"

#include "csv_lines.hpp"

#include "poecal/core/error.hpp"

#include <fmt/format.h>

#include <array>
#include <cassert>

namespace poecal::detail {

namespace {

constexpr std::array<std::string_view, 7> kPoseColumns{"x", "y", "z", "qw", "qx", "qy", "qz"};
constexpr std::array<std::string_view, 9> kSmr3Columns{"t1x", "t1y", "t1z", "t2x", "t2y", "t2z", "t3x", "t3y", "t3z"};
constexpr std::array<std::string_view, 3> kPointColumns{"x", "y", "z"};

struct KindColumns {
  MeasurementKind kind;
  std::span<const std::string_view> columns;
};

constexpr std::array<KindColumns, 3> kKinds{{
    {MeasurementKind::pose, kPoseColumns},
    {MeasurementKind::smr3, kSmr3Columns},
    {MeasurementKind::point, kPointColumns},
}};

const KindColumns& kind_columns(MeasurementKind kind) {
  for (const KindColumns& k : kKinds)
    if (k.kind == kind) return k;
  assert(false && "unknown MeasurementKind");
  return kKinds.front();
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

}  // namespace

std::string join(std::span<const std::string_view> names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ',';
    out += n;
  }
  return out;
}

std::string joint_columns_text(std::size_t dof) { return dof == 1 ? "q1" : fmt::format("q1..q{}", dof); }

std::string accepted_column_groups() {
  return fmt::format("{} (pose), {} (smr3), {} (point) or p1x,p1y,p1z,...,pkx,pky,pkz (points, k >= {})",
                     join(kPoseColumns), join(kSmr3Columns), join(kPointColumns), kMinBodyPoints);
}

std::span<const std::string_view> data_columns(MeasurementKind kind, std::size_t points_per_pose) {
  return kind == MeasurementKind::points ? points_columns(points_per_pose) : kind_columns(kind).columns;
}

namespace {

bool looks_like_joint_column(std::string_view name) {
  if (name.size() < 2 || ascii_lower(name[0]) != 'q') return false;
  for (char c : name.substr(1))
    if (c < '0' || c > '9') return false;
  return true;
}

}  // namespace

std::size_t leading_joint_columns(std::span<const std::string_view> names, std::string_view source, std::size_t line,
                                  bool joints_optional) {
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
    throw_input_error(source, line, "", "header: expected the joint columns q1..qn first, got '{}'", names.front());
  return dof;
}

namespace {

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
                        "header: points columns must be p1x,p1y,p1z,...,p{}z in order: expected '{}' as column {}", k,
                        expected[i], dof + i + 1);
  return expected;
}

}  // namespace

Layout parse_header(std::span<const std::string_view> names, std::string_view source, std::size_t line,
                    bool joints_optional) {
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
  throw_input_error(source, line, "", "header: after the joint columns {} expected one of {}; got '{}'",
                    joint_columns_text(dof), accepted_column_groups(), join(rest));
}

}  // namespace poecal::detail
