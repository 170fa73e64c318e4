// The CPU compositor against hand-computed pixels: no GL involved.
#include "composite.hpp"

#include <gtest/gtest.h>

namespace poecal::render {
namespace {

constexpr int kWidth = 70, kHeight = 40;  // 3 x 2 tiles, the last ones partial
constexpr DepthRange kRange{0.5, 10.0};

/// The window depth of a distance along the view axis (GL's perspective).
float window_depth(double distance) {
  const auto [n, f] = kRange;
  return static_cast<float>((f / (f - n)) * (1 - n / distance));
}

LayerPixels layer(const Rect& marked) {
  LayerPixels l;
  l.tiles.reset(kWidth, kHeight);
  l.tiles.mark(marked);
  l.rgba.reserve(4 * kWidth * kHeight);
  l.depth.reserve(kWidth * kHeight);
  std::fill_n(l.rgba.data(), 4 * kWidth * kHeight, std::uint8_t{0});
  std::fill_n(l.depth.data(), kWidth * kHeight, 1.0f);
  return l;
}

std::vector<LayerPixels> layers_marked(std::initializer_list<Rect> marked) {
  std::vector<LayerPixels> layers;
  for (const Rect& r : marked) layers.push_back(layer(r));
  return layers;
}

void put(LayerPixels& l, int x, int y, std::array<std::uint8_t, 4> rgba, float depth) {
  const std::size_t i = static_cast<std::size_t>(y * kWidth + x);
  std::copy(rgba.begin(), rgba.end(), l.rgba.data() + 4 * i);
  l.depth.data()[i] = depth;
}

TEST(TileMask, RectanglesCoverTheMarkedTilesClippedToTheFrame) {
  TileMask m;
  m.reset(kWidth, kHeight);
  m.mark({33, 5, 40, 6});    // tile (1, 0)
  m.mark({65, 35, 90, 50});  // tile (2, 1), partly outside
  m.mark({40, 33, 41, 34});  // tile (1, 1)
  const std::vector<Rect> r = m.rectangles();
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ((std::array{r[0].x0, r[0].y0, r[0].x1, r[0].y1}), (std::array{32, 0, 64, 32}));
  EXPECT_EQ((std::array{r[1].x0, r[1].y0, r[1].x1, r[1].y1}), (std::array{32, 32, 70, 40}));
  EXPECT_FALSE(m.marked(0, 0));
  EXPECT_TRUE(m.marked(2, 1));
}

TEST(TileMask, EqualRunsOfConsecutiveRowsMerge) {
  TileMask m;
  m.reset(kWidth, kHeight);
  m.mark({0, 0, 10, 40});
  const std::vector<Rect> r = m.rectangles();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ((std::array{r[0].x0, r[0].y0, r[0].x1, r[0].y1}), (std::array{0, 0, 32, 40}));
}

TEST(Composite, NearestLayerFirstOverTheBackground) {
  std::vector<LayerPixels> layers = layers_marked({{0, 0, kWidth, kHeight}, {0, 0, kWidth, kHeight}});
  // half-transparent red behind half-transparent blue (premultiplied)
  put(layers[0], 3, 2, {128, 0, 0, 128}, window_depth(3.0));
  put(layers[1], 3, 2, {0, 0, 128, 128}, window_depth(2.9));
  const Image image = composite_layers(layers, kWidth, kHeight, kRange, Background::white);
  // blue + (1 - 0.502) red + (1 - 0.751) white, in 8 bits
  const double a_blue = 128 / 255.0, red = (1 - a_blue) * 128 / 255.0, a = a_blue + (1 - a_blue) * a_blue;
  const std::uint32_t white = static_cast<std::uint32_t>((1 - a) * 255 + 0.5);
  const std::uint32_t expected = (255u << 24) | ((static_cast<std::uint32_t>(red * 255 + 0.5) + white) << 16) |
                                 (white << 8) | (128 + white);
  EXPECT_EQ(image.at(3, kHeight - 1 - 2), expected);  // the image's rows are top down
  EXPECT_EQ(image.at(0, 0), 0xffffffffu);
}

TEST(Composite, ALaterLayerIsInFrontOfAnEarlierOneItCoincidesWith) {
  std::vector<LayerPixels> layers = layers_marked({{0, 0, 32, 32}, {0, 0, 32, 32}});
  put(layers[0], 1, 1, {0, 255, 0, 255}, window_depth(2.0));
  put(layers[1], 1, 1, {255, 0, 0, 255}, window_depth(2.0 * (1 + 0.5 * kCoincidentDepth)));
  put(layers[0], 2, 1, {0, 255, 0, 255}, window_depth(2.0));
  put(layers[1], 2, 1, {255, 0, 0, 255}, window_depth(2.0 * (1 + 2 * kCoincidentDepth)));
  const Image image = composite_layers(layers, kWidth, kHeight, kRange, Background::transparent);
  EXPECT_EQ(image.at(1, kHeight - 2), 0xffff0000u);
  EXPECT_EQ(image.at(2, kHeight - 2), 0xff00ff00u);
}

// Where one opaque surface is the only one, the pixel is its colour exactly;
// a see-through one alone still blends with the background.
TEST(Composite, ALoneOpaqueSurfaceKeepsItsColour) {
  std::vector<LayerPixels> layers = layers_marked({{0, 0, 32, 32}, {0, 0, 32, 32}});
  put(layers[1], 4, 3, {10, 200, 31, 255}, window_depth(2.0));
  put(layers[0], 5, 3, {0, 0, 100, 100}, window_depth(2.0));
  const Image image = composite_layers(layers, kWidth, kHeight, kRange, Background::white);
  EXPECT_EQ(image.at(4, kHeight - 1 - 3), 0xff0ac81fu);
  const std::uint32_t white = static_cast<std::uint32_t>((1 - 100 / 255.0) * 255 + 0.5);  // 155
  EXPECT_EQ(image.at(5, kHeight - 1 - 3), (255u << 24) | (white << 16) | (white << 8) | (100 + white));
}

// A lone surface takes a shortcut past the blend; it must round as the blend
// does: c + (1 - alpha) * 255 over white, c and alpha over nothing.
TEST(Composite, ALoneSurfaceOfAnyCoverageRoundsAsTheBlend) {
  for (const Background background : {Background::white, Background::transparent}) {
    std::vector<LayerPixels> layers = layers_marked({{0, 0, kWidth, kHeight}});
    std::vector<std::array<int, 3>> placed;  // x, y, alpha; colour alpha / 3 in every channel
    for (int alpha = 1, i = 0; alpha <= 255; ++alpha, ++i) {
      const int x = i % kWidth, y = i / kWidth;
      const auto c = static_cast<std::uint8_t>(alpha / 3);
      put(layers[0], x, y, {c, c, c, static_cast<std::uint8_t>(alpha)}, window_depth(2.0));
      placed.push_back({x, y, alpha});
    }
    const Image image = composite_layers(layers, kWidth, kHeight, kRange, background);
    for (const auto& [x, y, alpha] : placed) {
      const double c = alpha / 3 / 255.0, a = alpha / 255.0;
      const bool white = background == Background::white;
      const auto v = static_cast<std::uint32_t>((white ? c + (1 - a) : c) * 255 + 0.5);
      const auto out_alpha = white ? 255u : static_cast<std::uint32_t>(alpha);
      EXPECT_EQ(image.at(x, kHeight - 1 - y), (out_alpha << 24) | (v << 16) | (v << 8) | v) << "alpha " << alpha;
    }
  }
}

TEST(Composite, PixelsOutsideALayersMarkedTilesAreIgnored) {
  std::vector<LayerPixels> layers = layers_marked({{40, 0, 70, 32}});
  put(layers[0], 1, 1, {0, 0, 255, 255}, window_depth(1.0));
  const Image image = composite_layers(layers, kWidth, kHeight, kRange, Background::transparent);
  EXPECT_EQ(image.at(1, kHeight - 2), 0u);
}

}  // namespace
}  // namespace poecal::render
