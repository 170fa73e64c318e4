#include "measurement_columns.hpp"

#include "column_units.hpp"
#include "csv_lines.hpp"

#include "poecal/core/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <map>
#include <optional>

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

std::string Layout::describe() const {
  if (canonical) {
    if (dof == 0) return join(data_columns);  // targets without seed joints
    if (kind == MeasurementKind::points) {
      const std::size_t k = data_columns.size() / 3;
      return fmt::format("{},p1x,p1y,p1z,...,p{}x,p{}y,p{}z: {} points", joint_columns_text(dof), k, k, k, k);
    }
    return fmt::format("{},{}", joint_columns_text(dof), join(data_columns));
  }
  std::string out = "as in the header: ";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? "," : "") + names[i];
  return out;
}

namespace {

/// What one header name is, without its unit suffix.
struct Column {
  enum class Role { joint, data, other } role = Role::other;
  std::size_t joint = 0;  // 0-based, for joints
  std::string name;       // lower case for joints and data, else as written
  SuffixedName suffixed;
};

/// The index n of "qn" (n >= 1 written without a leading zero), else nullopt.
std::optional<std::size_t> joint_number(std::string_view name) {
  if (name.size() < 2 || name.size() > 4 || ascii_lower(name[0]) != 'q' || name[1] == '0') return std::nullopt;
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(name.data() + 1, name.data() + name.size(), n);
  if (ec != std::errc() || end != name.data() + name.size()) return std::nullopt;
  return n;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = ascii_lower(c);
  return out;
}

/// "p12x" -> 12, else 0.
std::size_t point_number(std::string_view name) {
  if (name.size() < 3 || name[0] != 'p' || name[1] == '0') return 0;
  const char axis = name.back();
  if (axis != 'x' && axis != 'y' && axis != 'z') return 0;
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(name.data() + 1, name.data() + name.size() - 1, n);
  return ec == std::errc() && end == name.data() + name.size() - 1 ? n : 0;
}

bool is_data_name(std::string_view lower_name) {
  for (const KindColumns& k : kKinds)
    if (std::ranges::find(k.columns, lower_name) != k.columns.end()) return true;
  return point_number(lower_name) != 0;
}

Column classify(std::string_view header_name, HeaderMode mode, std::string_view source, std::size_t line) {
  Column c;
  c.suffixed = split_unit_suffix(header_name, source, line);
  const std::string name = lower(c.suffixed.name);
  if (const std::optional<std::size_t> n = joint_number(name)) {
    c.role = Column::Role::joint;
    c.joint = *n - 1;
    c.name = name;
  } else if (mode != HeaderMode::joints && is_data_name(name)) {
    c.role = Column::Role::data;
    c.name = name;
  } else {
    c.name = std::string(c.suffixed.name);
  }
  return c;
}

/// Duplicate names are an error: which of two columns holds the value?
void check_unique(std::span<const Column> columns, std::string_view source, std::size_t line) {
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::string key = lower(columns[i].name);
    if (key.empty()) continue;  // unnamed columns (a trailing comma) are told apart by position
    const auto [it, inserted] = seen.emplace(key, i);
    if (!inserted)
      throw_input_error(source, line, columns[i].name, "header: duplicate column: columns {} and {} have the same name",
                        it->second + 1, i + 1);
  }
}

/// n of q1..qn; InputError naming the first missing one of a gap.
std::size_t joint_count(std::span<const Column> columns, std::string_view source, std::size_t line,
                        bool joints_optional) {
  std::vector<bool> present;
  for (const Column& c : columns)
    if (c.role == Column::Role::joint) {
      if (c.joint >= present.size()) present.resize(c.joint + 1);
      present[c.joint] = true;
    }
  const auto missing = std::ranges::find(present, false);
  if (missing != present.end())
    throw_input_error(source, line, fmt::format("q{}", missing - present.begin() + 1),
                      "header: joint column missing: the joint columns are q1..qn without gaps, and q{} is there",
                      present.size());
  if (present.empty() && !joints_optional)
    throw_input_error(source, line, "", "header: no joint columns: expected q1..qn (in any order), got '{}'", [&] {
      std::string names;
      for (const Column& c : columns) names += (names.empty() ? "" : ",") + c.name;
      return names;
    }());
  return present.size();
}

bool has(std::span<const Column> columns, std::string_view name) {
  return std::ranges::any_of(columns, [&](const Column& c) { return c.role == Column::Role::data && c.name == name; });
}

/// k of points data's p1..pk, 0 when no pNx column is there; InputError for a
/// missing coordinate or fewer than kMinBodyPoints points.
std::size_t points_count(std::span<const Column> columns, std::string_view source, std::size_t line) {
  std::size_t k = 0;
  for (const Column& c : columns)
    if (c.role == Column::Role::data) k = std::max(k, point_number(c.name));
  if (k == 0) return 0;
  if (3 * k > kMaxFields)
    throw_input_error(source, line, fmt::format("p{}x", k), "header: at most {} points", kMaxFields / 3);
  for (std::string_view name : points_columns(k))
    if (!has(columns, name))
      throw_input_error(source, line, name,
                        "header: points column missing: points data has p1x,p1y,p1z,...,p{}x,p{}y,p{}z, three columns "
                        "per point",
                        k, k, k);
  if (k < kMinBodyPoints)
    throw_input_error(source, line, fmt::format("p{}z", k),
                      "header: points data needs at least {} points of the rigid body (p1x..p{}z), got {}",
                      kMinBodyPoints, kMinBodyPoints, k);
  return k;
}

bool complete(std::span<const Column> columns, std::span<const std::string_view> group) {
  return std::ranges::all_of(group, [&](std::string_view n) { return has(columns, n); });
}

bool contains(std::span<const std::string_view> group, std::string_view name) {
  return std::ranges::find(group, name) != group.end();
}

/// The kind whose columns are all there. Of two complete kinds the one whose
/// columns include the other's wins (pose over point: x,y,z are a pose's
/// too); two unrelated complete kinds are an error, as is a data column of no
/// complete kind (a pose without qz must not be read as point data).
std::pair<MeasurementKind, std::span<const std::string_view>> choose_kind(std::span<const Column> columns,
                                                                          std::string_view source, std::size_t line) {
  std::vector<KindColumns> found;
  for (const KindColumns& k : kKinds)
    if (complete(columns, k.columns)) found.push_back(k);
  if (const std::size_t k = points_count(columns, source, line); k != 0)
    found.push_back({MeasurementKind::points, points_columns(k)});
  std::erase_if(found, [&](const KindColumns& a) {
    return std::ranges::any_of(found, [&](const KindColumns& b) {
      return b.columns.size() > a.columns.size() &&
             std::ranges::all_of(a.columns, [&](std::string_view n) { return contains(b.columns, n); });
    });
  });
  if (found.size() > 1)
    throw_input_error(source, line, "", "header: the columns of both {} and {} data are there; a file holds one kind",
                      kind_name(found[0].kind), kind_name(found[1].kind));
  if (found.empty()) {
    // Of the kinds with some columns there, the one missing fewest names what is missing.
    const KindColumns* best = nullptr;
    std::size_t best_missing = 0;
    for (const KindColumns& k : kKinds) {
      const auto missing =
          static_cast<std::size_t>(std::ranges::count_if(k.columns, [&](auto n) { return !has(columns, n); }));
      if (missing < k.columns.size() && (best == nullptr || missing < best_missing)) best = &k, best_missing = missing;
    }
    if (best == nullptr) {
      std::string rest;
      for (const Column& c : columns)
        if (c.role != Column::Role::joint) rest += (rest.empty() ? "" : ",") + c.name;
      throw_input_error(source, line, "", "header: besides the joint columns expected one of {}; got '{}'",
                        accepted_column_groups(), rest);
    }
    const auto missing = std::ranges::find_if(best->columns, [&](auto n) { return !has(columns, n); });
    throw_input_error(source, line, *missing, "header: column missing: {} data has the columns {}",
                      kind_name(best->kind), join(best->columns));
  }
  const KindColumns chosen = found.front();
  for (const Column& c : columns)
    if (c.role == Column::Role::data && !contains(chosen.columns, c.name))
      throw_input_error(source, line, c.name, "header: not a column of {} data ({}), which the header has",
                        kind_name(chosen.kind), join(chosen.columns));
  return {chosen.kind, chosen.columns};
}

bool is_quaternion(std::string_view name) { return name.size() == 2 && name[0] == 'q'; }

/// 'time', 'index'.
std::string quoted_list(std::span<const std::string> names) {
  std::string out;
  for (const std::string& n : names) out += fmt::format("{}'{}'", out.empty() ? "" : ", ", n);
  return out;
}

/// One warning naming every column that is not read, or with strict_columns an error.
void note_ignored(std::span<const std::string> ignored, std::string_view kind, const ReadOptions& options,
                  std::string_view source, std::size_t line, ReadNotes& notes) {
  if (options.strict_columns)
    throw_input_error(source, line, ignored.front(),
                      "header: not a joint or {} column, and --strict-columns makes other columns an error "
                      "(the header's others: {})",
                      kind, quoted_list(ignored));
  notes.warnings.push_back(fmt::format("{}:{}: ignored column{} {} (not a joint or {} column)", source, line,
                                       ignored.size() == 1 ? "" : "s", quoted_list(ignored), kind));
}

}  // namespace

Layout parse_header(std::span<const std::string_view> names, std::string_view source, std::size_t line, HeaderMode mode,
                    const ReadOptions& options, ReadNotes& notes) {
  for (std::string_view n : names)
    if (n.find(';') != std::string_view::npos)
      throw_input_error(source, line, "",
                        "header: columns must be separated by ',', found ';' in '{}' (a file "
                        "exported with a decimal comma?)",
                        n);
  std::vector<Column> columns;
  for (std::string_view n : names) columns.push_back(classify(n, mode, source, line));
  check_unique(columns, source, line);

  Layout layout;
  layout.dof = joint_count(columns, source, line, mode == HeaderMode::targets);
  if (mode != HeaderMode::joints) std::tie(layout.kind, layout.data_columns) = choose_kind(columns, source, line);
  layout.joint_field.resize(layout.dof);
  layout.joint_factor.resize(layout.dof);
  layout.data_field.resize(layout.data_columns.size());
  layout.data_factor.resize(layout.data_columns.size());

  std::vector<ColumnUnit> units;
  std::vector<std::string> ignored;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const Column& c = columns[i];
    layout.names.push_back(c.name);
    if (c.role == Column::Role::joint) {
      units.push_back(column_unit(c.name, c.suffixed, joint_quantity(c.joint, c.suffixed, options), options, source,
                                  line));
      layout.joint_field[c.joint] = i;
      layout.joint_factor[c.joint] = units.back().factor;
      layout.canonical = layout.canonical && c.joint == i;
    } else if (c.role == Column::Role::data) {
      const auto at =
          static_cast<std::size_t>(std::ranges::find(layout.data_columns, c.name) - layout.data_columns.begin());
      const ColumnQuantity q = is_quaternion(c.name) ? ColumnQuantity{Quantity::unitless, "a quaternion component"}
                                                     : ColumnQuantity{Quantity::length, "a position"};
      units.push_back(column_unit(c.name, c.suffixed, q, options, source, line));
      layout.data_field[at] = i;
      layout.data_factor[at] = units.back().factor;
      layout.canonical = layout.canonical && layout.dof + at == i;
    } else {
      ignored.push_back(c.name);
      layout.canonical = false;
    }
  }
  // A joints file (a plan, a compensation's output) may carry columns of its own.
  if (!ignored.empty() && mode != HeaderMode::joints)
    note_ignored(ignored, kind_name(layout.kind), options, source, line, notes);
  notes.units = summarise_units(units, options);
  return layout;
}

}  // namespace poecal::detail
