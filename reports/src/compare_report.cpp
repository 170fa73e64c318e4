#include "poecal/reports/compare_report.hpp"

#include "compare_data.hpp"
#include "compare_figures.hpp"
#include "surfaces.hpp"
#include "theme.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace poecal::reports {

namespace {

std::string page_header(const CompareData& c) {
  return fmt::format("poecal method comparison \u00b7 {} \u00b7 {} data \u00b7 {} trials", c.robot, c.kind, c.trials);
}

}  // namespace

std::vector<ReportFile> make_compare_report(const record::CompareRecord& compare, const record::RunLog& run_log,
                                            const ReportOptions& options) {
  if (options.dpi <= 0 || options.dpi > 1200) throw std::invalid_argument(fmt::format("report: dpi {}", options.dpi));
  const CompareData c = compare_data(compare, run_log);
  const std::vector<Figure> figures = compare_figures(c);
  std::vector<ReportFile> files;
  PdfDocument pdf(theme::kPage);
  const int pages = static_cast<int>(figures.size());
  for (int i = 0; i < pages; ++i)
    pdf.add_page([&](Canvas& canvas) {
      draw_figure_page(canvas, page_header(c), figures[static_cast<std::size_t>(i)], i + 1, pages);
    });
  files.push_back({"compare.pdf", pdf.finish()});
  add_figure_files(files, figures, options);
  return files;
}

}  // namespace poecal::reports
