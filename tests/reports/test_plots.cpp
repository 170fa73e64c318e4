// The plotting layer: scales and ticks, and data drawn where it belongs.
#include "axes.hpp"
#include "plots.hpp"
#include "png_support.hpp"
#include "scale.hpp"
#include "surfaces.hpp"
#include "theme.hpp"

#include "poecal/image/png.hpp"
#include "poecal/reports/report.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace poecal::reports {
namespace {

using test::DecodedPng;

std::uint32_t rgb_of(const Color& c) {
  const auto byte = [](double v) { return static_cast<std::uint32_t>(std::lround(v * 255)); };
  return byte(c.r) << 16 | byte(c.g) << 8 | byte(c.b);
}

std::vector<double> labelled_values(const std::vector<Tick>& ticks) {
  std::vector<double> v;
  for (const Tick& t : ticks)
    if (!t.label.empty()) v.push_back(t.value);
  return v;
}

TEST(Scale, NiceLinearTicksCoverTheDataOnRoundNumbers) {
  const Scale s = Scale::nice_linear(0, 7.47);
  EXPECT_EQ(s.lo(), 0);
  EXPECT_EQ(s.hi(), 8);
  EXPECT_EQ(labelled_values(s.ticks()), (std::vector<double>{0, 2, 4, 6, 8}));
  EXPECT_EQ(s.ticks()[1].label, "2");
  EXPECT_EQ(Scale::nice_linear(-2.7, 2.6).ticks().front().label, "\u22124");
  EXPECT_EQ(Scale::nice_linear(0, 0.37).ticks()[1].label, "0.1");
}

TEST(Scale, LogScalesSpanWholeDecades) {
  const Scale s = Scale::nice_log(0.012, 7.4);
  EXPECT_DOUBLE_EQ(s.lo(), 0.01);
  EXPECT_DOUBLE_EQ(s.hi(), 10);
  EXPECT_DOUBLE_EQ(s.fraction(0.1), 1.0 / 3);
  EXPECT_EQ(decade_label(-2), "0.01");
  EXPECT_EQ(decade_label(5), "10<sup>5</sup>");
  EXPECT_EQ(decade_label(-5), "10<sup>\u22125</sup>");
}

TEST(Scale, ErrorsSpanningTwoDecadesGetALogScale) {
  EXPECT_EQ(Scale::for_values({4.2, 0.04}).kind(), Scale::Kind::log);
  EXPECT_EQ(Scale::for_values({4.2, 1.0}).kind(), Scale::Kind::linear);
}

TEST(Scale, CategoryLabelsOfAThousandPosesNeverTouch) {
  constexpr double axis_width = 424, label_width = 20;
  const std::vector<double> labelled = labelled_values(category_ticks(1000, axis_width, label_width));
  ASSERT_GE(labelled.size(), 5u);
  for (std::size_t i = 1; i < labelled.size(); ++i)
    EXPECT_GE((labelled[i] - labelled[i - 1]) * axis_width / 1000, label_width) << "labels " << i - 1 << ", " << i;
  EXPECT_EQ(category_ticks(10, axis_width, label_width).size(), 10u);  // room for all
}

// At 72 dpi a point is a pixel: the plot rectangle below is 100 x 100 pixels.
constexpr int kDpi = 72;
const Rect kPlot{20, 10, 100, 100};

TEST(Plots, GroupedBarsStandOnTheirCategoryWithTheirHeight) {
  const std::string png = render_png({140, 130}, kDpi, [](Canvas& canvas) {
    const Axes axes(kPlot, {Scale::linear(-0.5, 1.5), "", std::vector<Tick>{}, false},
                    {Scale::linear(0, 10), "", std::vector<Tick>{}, false});
    draw_grouped_bars(canvas, axes, {{"before", theme::kBefore, {5, 10}}, {"after", theme::kAfter, {2.5, 0}}});
  });
  const DecodedPng image(png);
  // Category 0, series 0 spans x in [-0.4, 0] -> pixels [25, 45), height 5 -> top at y = 60.
  EXPECT_EQ(image.rgb(35, 80), rgb_of(theme::kBefore));
  EXPECT_EQ(image.rgb(26, 61), rgb_of(theme::kBefore));
  EXPECT_EQ(image.rgb(44, 108), rgb_of(theme::kBefore));
  EXPECT_EQ(image.rgb(35, 58), 0xFFFFFFu);
  EXPECT_EQ(image.rgb(23, 80), 0xFFFFFFu);
  // Its "after" neighbour: x in [0, 0.4] -> [45, 65), height 2.5 -> top at 85.
  EXPECT_EQ(image.rgb(46, 86), rgb_of(theme::kAfter));
  EXPECT_EQ(image.rgb(64, 108), rgb_of(theme::kAfter));
  EXPECT_EQ(image.rgb(55, 83), 0xFFFFFFu);
  // Category 1, "before" of 10 fills the plot height: x in [0.6, 1] -> [75, 95).
  EXPECT_EQ(image.rgb(76, 11), rgb_of(theme::kBefore));
  EXPECT_EQ(image.rgb(94, 108), rgb_of(theme::kBefore));
  EXPECT_EQ(image.rgb(110, 100), 0xFFFFFFu);  // a zero bar draws nothing
}

TEST(Plots, MarkersSitOnTheirDataPoints) {
  const std::vector<double> x{0, 1, 2}, y{1, 10, 100};
  const std::string png = render_png({140, 130}, kDpi, [&](Canvas& canvas) {
    const Axes axes(kPlot, {Scale::linear(0, 2), "", std::vector<Tick>{}, false},
                    {Scale::log(1, 100), "", std::vector<Tick>{}, false});
    draw_line_series(canvas, axes, {x, y, {theme::kAfter, 1, {}}, Marker::square, 6});
  });
  const DecodedPng image(png);
  // (1, 10) is the middle of the plot on a log axis: (70, 60).
  EXPECT_EQ(image.rgb(70, 60), rgb_of(theme::kAfter));
  EXPECT_EQ(image.rgb(20, 110), rgb_of(theme::kAfter));
  EXPECT_EQ(image.rgb(120, 10), rgb_of(theme::kAfter));
  EXPECT_EQ(image.rgb(70, 68), 0xFFFFFFu);  // below the marker, off the line
}

TEST(Plots, PngSizeFollowsTheResolution) {
  const auto draw = [](Canvas& canvas) { canvas.fill_rect({0, 0, 10, 10}, theme::kAfter); };
  const DecodedPng at150(render_png({72, 36}, 150, draw)), at300(render_png({72, 36}, 300, draw));
  EXPECT_EQ(at150.width(), 150);
  EXPECT_EQ(at150.height(), 75);
  EXPECT_EQ(at300.width(), 300);
  EXPECT_EQ(at300.height(), 150);
}

TEST(Plots, ADrawingErrorBecomesAnException) {
  EXPECT_THROW(render_png({72, 36}, 72,
                          [](Canvas& canvas) {
                            canvas.line({0, 0}, {1, 1}, {{}, 1, {-1.0}});
                          }),
               std::runtime_error);  // a negative dash puts cairo in an error state
}

// the renders come with their pixels: drawn from them, a figure is the one
// drawn from their PNG
TEST(Plots, APictureFromOpaquePixelsDrawsAsFromItsPng) {
  constexpr int kW = 40, kH = 30;
  ReportImage image;
  image.width = kW;
  image.height = kH;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      image.argb.push_back(0xff000000u | static_cast<std::uint32_t>(6 * x) << 16 |
                           static_cast<std::uint32_t>(8 * y) << 8 | 0x40u);
  image::Image pixels(kW, kH);
  pixels.pixels = image.argb;
  const std::string png = image::encode_png(pixels);
  image.png.assign(png.begin(), png.end());
  ReportImage png_only = image;
  png_only.argb.clear();
  const auto figure = [](const ReportImage& i) {
    const Picture picture(i);
    return render_png({72, 54}, 150, [&](Canvas& canvas) { canvas.image({4, 4, 64, 46}, picture); });
  };
  const std::string from_pixels = figure(image), from_png = figure(png_only);
  EXPECT_EQ(from_pixels, from_png);
  EXPECT_GT(test::DecodedPng(from_pixels).ink(), 0.5);
}

TEST(Plots, APictureOfBytesThatAreNotAPngIsAnError) {
  ReportImage bytes;
  bytes.png = {1, 2, 3};
  const Picture picture(bytes);
  EXPECT_THROW(render_png({72, 36}, 72,
                          [&](Canvas& canvas) {
                            canvas.image({0, 0, 10, 10}, picture);
                          }),
               std::runtime_error);
}

}  // namespace
}  // namespace poecal::reports
