#include "poecal/reports/report.hpp"

#include "figures.hpp"
#include "surfaces.hpp"
#include "theme.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace poecal::reports {

namespace {

std::string page_header(const ResultData& r) {
  return fmt::format("poecal calibration report \u00b7 {} \u00b7 method {}", r.robot.name, r.method);
}

}  // namespace

std::vector<ReportFile> make_report(const ResultData& r, const std::vector<ReportImage>& images,
                                    const ReportOptions& options) {
  if (options.dpi <= 0 || options.dpi > 1200) throw std::invalid_argument(fmt::format("report: dpi {}", options.dpi));
  const std::vector<Figure> figures = report_figures(r, images);
  std::vector<ReportFile> files;

  PdfDocument pdf(theme::kPage);
  for (std::size_t i = 0; i < figures.size(); ++i)
    pdf.add_page([&](Canvas& canvas) {
      draw_figure_page(canvas, page_header(r), figures[i], static_cast<int>(i) + 1, kReportPageCount);
    });
  files.push_back({"report.pdf", pdf.finish()});

  add_figure_files(files, figures, options);
  return files;
}

}  // namespace poecal::reports
