#include "poecal/reports/report.hpp"

#include "figures.hpp"
#include "surfaces.hpp"
#include "theme.hpp"

#include <fmt/format.h>

#include <future>
#include <stdexcept>

namespace poecal::reports {

namespace {

std::string page_header(const ResultRecord& r) {
  return fmt::format("poecal calibration report \u00b7 {} \u00b7 method {}", r.robot.name, r.method);
}

}  // namespace

std::vector<ReportFile> make_report(const ResultRecord& r, const std::vector<ReportImage>& images,
                                    const ReportOptions& options) {
  if (options.dpi <= 0 || options.dpi > 1200) throw std::invalid_argument(fmt::format("report: dpi {}", options.dpi));
  // The PNG figure files take as long as the PDF: they are drawn on another
  // thread, which has pictures of its own. The SVG files come after both,
  // because cairo numbers the ids in them with counters that are global to
  // the process.
  std::future<std::vector<ReportFile>> png_files = std::async(std::launch::async, [&] {
    const std::vector<ReportPicture> renders = pictures_of(images);
    std::vector<ReportFile> files;
    add_figure_files(files, report_figures(r, renders), {.dpi = options.dpi, .png = options.png, .svg = false});
    return files;
  });

  const std::vector<ReportPicture> renders = pictures_of(images);
  const std::vector<Figure> figures = report_figures(r, renders);
  PdfDocument pdf(theme::kPage);
  for (std::size_t i = 0; i < figures.size(); ++i)
    pdf.add_page([&](Canvas& canvas) {
      draw_figure_page(canvas, page_header(r), figures[i], static_cast<int>(i) + 1, static_cast<int>(figures.size()));
    });
  std::vector<ReportFile> files{{"report.pdf", pdf.finish()}};
  for (ReportFile& f : png_files.get()) files.push_back(std::move(f));
  if (options.svg) {
    // their own pictures too: the ids of images drawn while both threads ran would not be reproducible
    const std::vector<ReportPicture> svg_renders = pictures_of(images);
    add_figure_files(files, report_figures(r, svg_renders), {.dpi = options.dpi, .png = false, .svg = true});
  }
  return files;
}

}  // namespace poecal::reports
