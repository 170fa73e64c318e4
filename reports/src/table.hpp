// Tables in the style of a paper (booktabs): rules above, below the header
// and at the bottom, no vertical lines; numbers right-aligned.
#pragma once

#include "canvas.hpp"

#include <string>
#include <vector>

namespace poecal::reports {

struct TableColumn {
  std::string header;
  double width = 50;  // points
  Align align = Align::end;
};

/// A header over several columns ("position (mm)" over mean, max, rms).
struct TableSpan {
  int first = 0, count = 1;
  std::string text;
};

struct Table {
  std::vector<TableColumn> columns;
  std::vector<TableSpan> spans;
  std::vector<std::vector<std::string>> rows;  // plain text, one cell per column
  std::vector<std::size_t> rules_after;        // thin rules after these row indices
  double font_size = 8.5;
};

/// Draws the table with its top left at `origin`; returns its height.
double draw_table(Canvas& canvas, Point origin, const Table& table);

/// Total width of the table's columns.
double table_width(const Table& table);

}  // namespace poecal::reports
