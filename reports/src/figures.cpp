#include "figures.hpp"

#include "theme.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace poecal::reports {

std::vector<ReportPicture> pictures_of(const std::vector<ReportImage>& images) {
  std::vector<ReportPicture> pictures;
  for (const ReportImage& image : images) pictures.push_back({&image, Picture(image)});
  return pictures;
}

std::vector<ReportPicture> pdf_pictures_of(const std::vector<ReportImage>& images,
                                           const std::vector<std::optional<PngImageData>>& pngs) {
  std::vector<ReportPicture> pictures;
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (i < pngs.size() && pngs[i])
      pictures.push_back({&images[i], Picture(images[i], static_cast<int>(i), pngs[i]->width, pngs[i]->height)});
    else pictures.push_back({&images[i], Picture(images[i])});
  }
  return pictures;
}

std::vector<Figure> report_figures(const ResultRecord& r, const std::vector<ReportPicture>& renders) {
  std::vector<Figure> figures{summary_figure(r, renders), convergence_figure(r),   per_pose_figure(r, false),
                              per_pose_figure(r, true),   distributions_figure(r), parameters_figure(r),
                              identifiability_figure(r),  renders_figure(renders)};
  if (r.compliance) figures.push_back(compliance_figure(r));
  return figures;
}

void draw_figure_page(Canvas& canvas, const std::string& header, const Figure& f, int number, int pages) {
  using namespace theme;
  constexpr double kHeaderY = 34, kTitleY = 56, kFigureY = 92;
  canvas.text({kMargin, kHeaderY}, header, {.size = 7.5, .color = kMuted});
  canvas.line({kMargin, kHeaderY + 12}, {kPage.w - kMargin, kHeaderY + 12}, {kGrid, 0.6, {}});
  canvas.text({kMargin, kTitleY}, fmt::format("{}. {}", number, f.title), {.size = 15, .bold = true});

  canvas.save();
  cairo_translate(canvas.cr(), kMargin, kFigureY);
  f.draw(canvas);
  canvas.restore();

  if (!f.caption.empty())
    canvas.text({kMargin, kFigureY + f.height + 12}, fmt::format("<b>Figure {}.</b> {}", number, f.caption),
                {.size = kCaptionFont, .color = kText, .wrap_width = kFigureWidth, .markup = true});
  canvas.text({kPage.w / 2, kPage.h - 30}, fmt::format("{} / {}", number, pages),
              {.size = 7.5, .color = kMuted, .h = Align::center});
}

void add_figure_files(std::vector<ReportFile>& files, const std::vector<Figure>& figures,
                      const ReportOptions& options) {
  for (const Figure& f : figures) {
    if (!f.write_file) continue;
    const Size size{theme::kFigureWidth, f.height};
    if (options.png) files.push_back({"figures/" + f.name + ".png", render_png(size, options.dpi, f.draw)});
    if (options.svg) files.push_back({"figures/" + f.name + ".svg", render_svg(size, f.draw)});
  }
}

std::vector<double> scaled(const std::vector<double>& values, double factor) {
  std::vector<double> out(values.size());
  std::transform(values.begin(), values.end(), out.begin(), [factor](double v) { return v * factor; });
  return out;
}

Rect panel_rect(double top, double height) { return {0, top, theme::kFigureWidth, height}; }

void draw_panel_title(Canvas& canvas, const Rect& panel, const std::string& text) {
  const TextStyle style{.size = theme::kPanelTitleFont, .bold = true, .color = theme::kText};
  canvas.text({panel.x + 50, panel.y + 3}, text, style);
}

double draw_key_values(Canvas& canvas, const std::vector<std::pair<std::string, std::string>>& rows) {
  const TextStyle key{.size = theme::kBodyFont, .color = theme::kMuted};
  const TextStyle value{.size = theme::kBodyFont, .color = theme::kText, .wrap_width = theme::kFigureWidth - 110};
  double y = 0;
  for (const auto& [k, v] : rows) {
    canvas.text({0, y}, k, key);
    y += std::max(canvas.text({110, y}, v, value).h, 11.0) + 3;
  }
  return y;
}

std::vector<Tick> integer_ticks(int first, int last, int offset_label) {
  const int span = std::max(1, last - first);
  int step = 1;
  for (int s : {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000}) {
    step = s;
    if (span / s <= 10) break;
  }
  std::vector<Tick> ticks;
  for (int i = first; i <= last; ++i)
    if ((i + offset_label) % step == 0 || step == 1) ticks.push_back({double(i), fmt::format("{}", i + offset_label)});
  return ticks;
}

}  // namespace poecal::reports
