// The report's figures, one per page: what each shows is in its page_*.cpp.
// A figure draws in points into [0, theme::kFigureWidth] x [0, height]; the
// PDF places it on an A4 page under a title, a PNG or SVG holds it alone.
#pragma once

#include "canvas.hpp"
#include "pdf_png_images.hpp"
#include "scale.hpp"
#include "surfaces.hpp"

#include "poecal/reports/report.hpp"
#include "record_types.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace poecal::reports {

struct Figure {
  std::string name;     // file stem in figures/
  std::string title;    // page heading
  std::string caption;  // below the figure on the page (pango markup)
  double height = 0;
  DrawFunction draw;
  bool write_file = true;  // false: only on the page (no data, or the renders themselves)
};

/// A render as the pages show it: its words, and its pixels decoded once.
struct ReportPicture {
  const ReportImage* image;
  Picture pixels;
};

/// Each image's picture, decoded when first painted.
std::vector<ReportPicture> pictures_of(const std::vector<ReportImage>& images);
/// For the PDF: image i drawn as placeholder i where pngs[i] has data for it
/// (pdf_png_images.hpp), else as by pictures_of.
std::vector<ReportPicture> pdf_pictures_of(const std::vector<ReportImage>& images,
                                           const std::vector<std::optional<PngImageData>>& pngs);

Figure summary_figure(const ResultRecord& r, const std::vector<ReportPicture>& renders);
Figure convergence_figure(const ResultRecord& r);
Figure per_pose_figure(const ResultRecord& r, bool verification);
Figure distributions_figure(const ResultRecord& r);
Figure parameters_figure(const ResultRecord& r);
Figure identifiability_figure(const ResultRecord& r);
Figure renders_figure(const std::vector<ReportPicture>& renders);
Figure compliance_figure(const ResultRecord& r);  // with r.compliance

/// A report page: running header, numbered title, the figure, its caption
/// ("Figure N."), the page number "N / pages".
void draw_figure_page(Canvas& canvas, const std::string& header, const Figure& figure, int number, int pages);

/// figures/NAME.png (and .svg) of each figure that has a file.
void add_figure_files(std::vector<ReportFile>& files, const std::vector<Figure>& figures, const ReportOptions& options);

/// The eight pages in order.
std::vector<Figure> report_figures(const ResultRecord& r, const std::vector<ReportPicture>& renders);

// Shared by the pages.

inline constexpr double kToMilli = 1e3;  // m -> mm, rad -> mrad

std::vector<double> scaled(const std::vector<double>& values, double factor);
/// A panel `height` tall at `top`, as wide as the figure.
Rect panel_rect(double top, double height);
/// "(a) Position error" above a panel's plot.
void draw_panel_title(Canvas& canvas, const Rect& panel, const std::string& text);
/// "Robot   kr500" rows: keys in grey, values wrapped beside them; returns the height used.
double draw_key_values(Canvas& canvas, const std::vector<std::pair<std::string, std::string>>& rows);
/// Integer ticks for iteration numbers or indices first..last, thinned to ~10.
std::vector<Tick> integer_ticks(int first, int last, int offset_label = 0);

}  // namespace poecal::reports
