#include "poecal/reports/report.hpp"

#include "figures.hpp"
#include "surfaces.hpp"
#include "theme.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace poecal::reports {

namespace {

constexpr double kHeaderY = 34;
constexpr double kTitleY = 56;
constexpr double kFigureY = 92;

/// A page: running header, numbered title, the figure, its caption, a footer.
void draw_page(Canvas& canvas, const ResultData& r, const Figure& f, int number) {
  using namespace theme;
  const TextStyle header{.size = 7.5, .color = kMuted};
  canvas.text({kMargin, kHeaderY}, fmt::format("poecal calibration report \u00b7 {} \u00b7 method {}", r.robot.name, r.method),
              header);
  canvas.line({kMargin, kHeaderY + 12}, {kPage.w - kMargin, kHeaderY + 12}, {kGrid, 0.6, {}});
  canvas.text({kMargin, kTitleY}, fmt::format("{}. {}", number, f.title), {.size = 15, .bold = true});

  canvas.save();
  cairo_translate(canvas.cr(), kMargin, kFigureY);
  f.draw(canvas);
  canvas.restore();

  if (!f.caption.empty())
    canvas.text({kMargin, kFigureY + f.height + 12},
                fmt::format("<b>Figure {}.</b> {}", number, f.caption),
                {.size = kCaptionFont, .color = kText, .wrap_width = kFigureWidth, .markup = true});
  canvas.text({kPage.w / 2, kPage.h - 30}, fmt::format("{} / {}", number, kReportPageCount),
              {.size = 7.5, .color = kMuted, .h = Align::center});
}

}  // namespace

std::vector<ReportFile> make_report(const ResultData& r, const std::vector<ReportImage>& images,
                                    const ReportOptions& options) {
  if (options.dpi <= 0 || options.dpi > 1200) throw std::invalid_argument(fmt::format("report: dpi {}", options.dpi));
  const std::vector<Figure> figures = report_figures(r, images);
  std::vector<ReportFile> files;

  PdfDocument pdf(theme::kPage);
  for (std::size_t i = 0; i < figures.size(); ++i)
    pdf.add_page([&](Canvas& canvas) { draw_page(canvas, r, figures[i], static_cast<int>(i) + 1); });
  files.push_back({"report.pdf", pdf.finish()});

  for (const Figure& f : figures) {
    if (!f.write_file) continue;
    const Size size{theme::kFigureWidth, f.height};
    if (options.png) files.push_back({"figures/" + f.name + ".png", render_png(size, options.dpi, f.draw)});
    if (options.svg) files.push_back({"figures/" + f.name + ".svg", render_svg(size, f.draw)});
  }
  return files;
}

}  // namespace poecal::reports
