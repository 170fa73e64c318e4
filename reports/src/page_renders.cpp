// Page 8: the views the render step wrote, each with its title, a legend of
// its colours and its caption (which states the magnification). The first
// view (the overlay) spans the column; each other one takes half of it, its
// legend and caption beside it. A wide figure (the error field's two panels)
// spans the column at the bottom, its caption below; with one, every view
// takes 42% of the column, its legend and caption beside it, so that the
// page still holds them all.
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

/// Beside a wide figure the views are smaller, so that the page holds them all.
double compact_width() { return 0.42 * theme::kFigureWidth; }
double compact_height() { return kTitleRoom + compact_width() * kAspect; }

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

constexpr double kWideAspect = 0.6;  // height over width below which a figure is wide

double aspect_of(const ReportPicture& render) {
  const int w = render.pixels.width();
  return w > 0 ? static_cast<double>(render.pixels.height()) / w : kAspect;
}

double panorama_height(double aspect) { return kTitleRoom + theme::kFigureWidth * aspect + 3 + kCaptionRoom; }

/// The wide figure spanning the column from `top`, its caption below.
void draw_panorama(Canvas& canvas, double top, double aspect, const ReportPicture& render) {
  const ReportImage& image = *render.image;
  canvas.text({0, top}, image.title, {.size = theme::kPanelTitleFont, .bold = true});
  const Rect used =
      canvas.image({0, top + kTitleRoom, theme::kFigureWidth, theme::kFigureWidth * aspect}, render.pixels);
  canvas.text({0, used.bottom() + 3}, image.caption,
              {.size = theme::kCaptionFont, .color = theme::kMuted, .wrap_width = theme::kFigureWidth});
}

struct Rows {
  std::vector<const ReportPicture*> views, wide;  // in their order
  std::vector<double> wide_aspects;
};

Rows rows_of(const std::vector<ReportPicture>& images) {
  Rows r;
  for (const ReportPicture& p : images) {
    const double aspect = aspect_of(p);
    if (aspect < kWideAspect) {
      r.wide.push_back(&p);
      r.wide_aspects.push_back(aspect);
    } else {
      r.views.push_back(&p);
    }
  }
  return r;
}

double rows_height(const Rows& r) {
  double h = 0;
  for (std::size_t i = 0; i < r.views.size(); ++i)
    h += (i == 0 && r.wide.empty() ? wide_height()
          : r.wide.empty()         ? half_height()
                                   : compact_height()) +
         (i > 0 ? kGap : 0);
  for (const double a : r.wide_aspects) h += (h > 0 ? kGap : 0) + panorama_height(a);
  return h;
}

void draw_rows(Canvas& canvas, const Rows& r) {
  double top = 0;
  for (std::size_t i = 0; i < r.views.size(); ++i) {
    if (i > 0) top += kGap;
    if (i == 0 && r.wide.empty()) {
      draw_render(canvas, {0, 0, theme::kFigureWidth, wide_height()}, theme::kFigureWidth, false, *r.views[i]);
      top += wide_height();
    } else if (r.wide.empty()) {
      draw_render(canvas, {0, top, theme::kFigureWidth, half_height()}, half_width(), true, *r.views[i]);
      top += half_height();
    } else {
      draw_render(canvas, {0, top, theme::kFigureWidth, compact_height()}, compact_width(), true, *r.views[i]);
      top += compact_height();
    }
  }
  for (std::size_t i = 0; i < r.wide.size(); ++i) {
    if (top > 0) top += kGap;
    draw_panorama(canvas, top, r.wide_aspects[i], *r.wide[i]);
    top += panorama_height(r.wide_aspects[i]);
  }
}

}  // namespace

Figure renders_figure(const std::vector<ReportPicture>& images) {
  constexpr double kNoteHeight = 200;
  const double height = images.empty() ? kNoteHeight : rows_height(rows_of(images));
  // write_file false: the render step writes these images itself.
  Figure f{"renders", "Renders", "", height, {}, false};
  f.caption = "Offscreen renders of the nominal, actual and calibrated robot at the same joint values. "
              "Deviations from the nominal robot are magnified by the factor given with each view. The error field "
              "colours each measured tool position by its position error, before and after calibration.";
  f.draw = [&images](Canvas& canvas) {
    if (images.empty()) {
      draw_note(canvas, {0, 0, theme::kFigureWidth, kNoteHeight},
                "No renders: they appear here when the render step supplies them.");
      return;
    }
    draw_rows(canvas, rows_of(images));
  };
  return f;
}

}  // namespace poecal::reports
