// Page 8: the views the render step wrote, each with its title and caption
// (which states the magnification of the deviations).
#include "figures.hpp"
#include "plots.hpp"
#include "theme.hpp"

#include <cmath>

namespace poecal::reports {

namespace {

constexpr double kHeight = 640;
constexpr double kGap = 12;
constexpr double kCaptionRoom = 34;

void draw_render(Canvas& canvas, const Rect& cell, const ReportImage& image) {
  canvas.text({cell.x, cell.y}, image.title, {.size = theme::kPanelTitleFont, .bold = true});
  const Rect box{cell.x, cell.y + 15, cell.w, cell.h - 15 - kCaptionRoom};
  const Rect used = canvas.image(box, image.png);
  canvas.text({cell.x, used.bottom() + 4}, image.caption,
              {.size = theme::kCaptionFont, .color = theme::kMuted, .wrap_width = cell.w});
}

}  // namespace

Figure renders_figure(const std::vector<ReportImage>& images) {
  constexpr double kNoteHeight = 200;
  // write_file false: the render step writes these images itself.
  Figure f{"renders", "Renders", "", images.empty() ? kNoteHeight : kHeight, {}, false};
  f.caption = "Offscreen renders of the nominal, actual and calibrated robot at the same joint values. "
              "Deviations from the nominal robot are magnified by the factor given with each view.";
  f.draw = [&images](Canvas& canvas) {
    if (images.empty()) {
      draw_note(canvas, {0, 0, theme::kFigureWidth, kNoteHeight},
                "No renders: they appear here when the render step supplies them.");
      return;
    }
    const int columns = images.size() == 1 ? 1 : 2;
    const int rows = static_cast<int>((images.size() + columns - 1) / static_cast<std::size_t>(columns));
    const double w = (theme::kFigureWidth - (columns - 1) * kGap) / columns;
    const double h = (kHeight - (rows - 1) * kGap) / rows;
    for (std::size_t i = 0; i < images.size(); ++i) {
      const int c = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
      draw_render(canvas, {c * (w + kGap), row * (h + kGap), w, h}, images[i]);
    }
  };
  return f;
}

}  // namespace poecal::reports
