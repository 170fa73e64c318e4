// Page 8: the views the render step wrote, each with its title, a legend of
// its colours and its caption (which states the magnification). The first
// view (the overlay) spans the column; each other one takes half of it, its
// legend and caption beside it.
#include "figures.hpp"
#include "plots.hpp"
#include "theme.hpp"

#include <cmath>

namespace poecal::reports {

namespace {

constexpr double kGap = 12;
constexpr double kTitleRoom = 15;
constexpr double kLegendRoom = 14;
constexpr double kCaptionRoom = 34;
constexpr double kAspect = 0.75;  // the renders' 1280 x 960

double wide_height() { return kTitleRoom + theme::kFigureWidth * kAspect + kLegendRoom + kCaptionRoom; }
double half_width() { return (theme::kFigureWidth - kGap) / 2; }
double half_height() { return kTitleRoom + half_width() * kAspect; }

/// The image at `width` from the top left of `cell`, then legend and caption
/// below it (`beside` false) or to its right.
void draw_render(Canvas& canvas, const Rect& cell, double width, bool beside, const ReportPicture& render) {
  const ReportImage& image = *render.image;
  canvas.text({cell.x, cell.y}, image.title, {.size = theme::kPanelTitleFont, .bold = true});
  const Rect used = canvas.image({cell.x, cell.y + kTitleRoom, width, width * kAspect}, render.pixels);
  const Point text = beside ? Point{used.right() + kGap, used.y} : Point{cell.x, used.bottom() + 3};
  draw_color_keys(canvas, text, image.legend);
  canvas.text({text.x, text.y + kLegendRoom}, image.caption,
              {.size = theme::kCaptionFont, .color = theme::kMuted, .wrap_width = cell.right() - text.x});
}

}  // namespace

Figure renders_figure(const std::vector<ReportPicture>& images) {
  constexpr double kNoteHeight = 200;
  const double others = images.size() > 1 ? static_cast<double>(images.size() - 1) : 0;
  const double height = images.empty() ? kNoteHeight : wide_height() + others * (kGap + half_height());
  // write_file false: the render step writes these images itself.
  Figure f{"renders", "Renders", "", height, {}, false};
  f.caption = "Offscreen renders of the nominal, actual and calibrated robot at the same joint values. "
              "Deviations from the nominal robot are magnified by the factor given with each view.";
  f.draw = [&images](Canvas& canvas) {
    if (images.empty()) {
      draw_note(canvas, {0, 0, theme::kFigureWidth, kNoteHeight},
                "No renders: they appear here when the render step supplies them.");
      return;
    }
    draw_render(canvas, {0, 0, theme::kFigureWidth, wide_height()}, theme::kFigureWidth, false, images.front());
    for (std::size_t i = 1; i < images.size(); ++i) {
      const double top = wide_height() + kGap + static_cast<double>(i - 1) * (half_height() + kGap);
      draw_render(canvas, {0, top, theme::kFigureWidth, half_height()}, half_width(), true, images[i]);
    }
  };
  return f;
}

}  // namespace poecal::reports
