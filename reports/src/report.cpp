#include "poecal/reports/report.hpp"

#include "figures.hpp"
#include "surfaces.hpp"
#include "theme.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <future>
#include <stdexcept>

namespace poecal::reports {

namespace {

std::string page_header(const ResultRecord& r) {
  return fmt::format("poecal calibration report \u00b7 {} \u00b7 method {}", r.robot.name, r.method);
}

std::string draw_pdf(const ResultRecord& r, const std::vector<ReportPicture>& renders) {
  const std::vector<Figure> figures = report_figures(r, renders);
  PdfDocument pdf(theme::kPage);
  for (std::size_t i = 0; i < figures.size(); ++i)
    pdf.add_page([&](Canvas& canvas) {
      draw_figure_page(canvas, page_header(r), figures[i], static_cast<int>(i) + 1, static_cast<int>(figures.size()));
    });
  return pdf.finish();
}

/// The PNG data that each image's PDF stream can be: none where the PNG is
/// not of the kind, or not of the size of the pixels given beside it.
std::vector<std::optional<PngImageData>> pdf_png_data(const std::vector<ReportImage>& images) {
  constexpr std::size_t kPlaceholders = 256;
  std::vector<std::optional<PngImageData>> data;
  for (std::size_t i = 0; i < images.size(); ++i) {
    std::optional<PngImageData> d = i < kPlaceholders ? image::png_rgb_data(images[i].png) : std::nullopt;
    if (d && !images[i].argb.empty() && (d->width != images[i].width || d->height != images[i].height)) d.reset();
    data.push_back(std::move(d));
  }
  return data;
}

/// The PDF with the renders' PNG data as their images; if cairo wrote it
/// otherwise than expected, drawn again with cairo's own images.
std::string pdf_with_png_images(const ResultRecord& r, const std::vector<ReportImage>& images) {
  const std::vector<std::optional<PngImageData>> data = pdf_png_data(images);
  std::vector<const PngImageData*> given;
  for (const std::optional<PngImageData>& d : data) given.push_back(d ? &*d : nullptr);
  const auto without = static_cast<int>(std::count(given.begin(), given.end(), nullptr));
  if (without == static_cast<int>(given.size())) return draw_pdf(r, pictures_of(images));
  int replaced = 0;
  try {
    std::string pdf = with_png_images(draw_pdf(r, pdf_pictures_of(images, data)), given, &replaced);
    if (replaced == static_cast<int>(given.size()) - without) return pdf;
  } catch (const std::runtime_error&) {
  }
  return draw_pdf(r, pictures_of(images));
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

  std::vector<ReportFile> files{{"report.pdf", pdf_with_png_images(r, images)}};
  for (ReportFile& f : png_files.get()) files.push_back(std::move(f));
  if (options.svg) {
    // their own pictures too: the ids of images drawn while both threads ran would not be reproducible
    const std::vector<ReportPicture> svg_renders = pictures_of(images);
    add_figure_files(files, report_figures(r, svg_renders), {.dpi = options.dpi, .png = false, .svg = true});
  }
  return files;
}

}  // namespace poecal::reports
