#include "composite.hpp"

#include "poecal/image/large_allocation.hpp"

#include <algorithm>
#include <array>

namespace poecal::render {

LargeBuffer& LargeBuffer::operator=(LargeBuffer&& o) noexcept {
  if (this != &o) {
    image::free_large(data_, bytes_);
    data_ = std::exchange(o.data_, nullptr);
    bytes_ = std::exchange(o.bytes_, 0);
  }
  return *this;
}

LargeBuffer::~LargeBuffer() { image::free_large(data_, bytes_); }

void LargeBuffer::reserve(std::size_t bytes) {
  if (bytes <= bytes_) return;
  void* p = image::allocate_large(bytes);
  image::free_large(data_, bytes_);
  data_ = p;
  bytes_ = bytes;
}

void TileMask::reset(int width, int height) {
  width_ = width;
  height_ = height;
  tiles_x_ = (width + kTile - 1) / kTile;
  tiles_y_ = (height + kTile - 1) / kTile;
  marked_.assign(static_cast<std::size_t>(tiles_x_ * tiles_y_), 0);
}

void TileMask::mark(const Rect& r) {
  const int x0 = std::max(r.x0, 0), y0 = std::max(r.y0, 0);
  const int x1 = std::min(r.x1, width_), y1 = std::min(r.y1, height_);
  if (x1 <= x0 || y1 <= y0) return;
  for (int ty = y0 / kTile; ty <= (y1 - 1) / kTile; ++ty)
    for (int tx = x0 / kTile; tx <= (x1 - 1) / kTile; ++tx) marked_[static_cast<std::size_t>(ty * tiles_x_ + tx)] = 1;
}

bool TileMask::any() const {
  return std::any_of(marked_.begin(), marked_.end(), [](std::uint8_t m) { return m != 0; });
}

std::vector<Rect> TileMask::rectangles() const {
  std::vector<Rect> done, open;  // open: the previous row's runs, still growing
  for (int ty = 0; ty <= tiles_y_; ++ty) {
    std::vector<Rect> row;
    for (int tx = 0; ty < tiles_y_ && tx < tiles_x_;) {
      if (!marked(tx, ty)) {
        ++tx;
        continue;
      }
      const int start = tx;
      while (tx < tiles_x_ && marked(tx, ty)) ++tx;
      row.push_back({start * kTile, ty * kTile, std::min(tx * kTile, width_), std::min((ty + 1) * kTile, height_)});
    }
    const bool same = row.size() == open.size() &&
                      std::equal(row.begin(), row.end(), open.begin(),
                                 [](const Rect& a, const Rect& b) { return a.x0 == b.x0 && a.x1 == b.x1; });
    if (same) {
      for (std::size_t i = 0; i < row.size(); ++i) open[i].y1 = row[i].y1;
    } else {
      done.insert(done.end(), open.begin(), open.end());
      open = std::move(row);
    }
  }
  return done;
}

Rect bounding(std::span<const Rect> rectangles) {
  if (rectangles.empty()) return {};
  Rect b = rectangles.front();
  for (const Rect& r : rectangles)
    b = {std::min(b.x0, r.x0), std::min(b.y0, r.y0), std::max(b.x1, r.x1), std::max(b.y1, r.y1)};
  return b;
}

namespace {

struct Fragment {
  double distance;
  const std::uint8_t* rgba;
};

/// Window depth in [0, 1] to the distance along the view axis.
struct Linearize {
  double a, b;  // distance = a / (b - depth)
  explicit Linearize(const DepthRange& r) : a(r.near * r.far / (r.far - r.near)), b(r.far / (r.far - r.near)) {}
  double operator()(float depth) const { return a / (b - static_cast<double>(depth)); }
};

std::uint32_t to_argb(const std::array<float, 4>& c) {
  // as GL stores a float in an 8-bit unorm channel: nearest
  const auto channel = [](float v) { return static_cast<std::uint32_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return (channel(c[3]) << 24) | (channel(c[0]) << 16) | (channel(c[1]) << 8) | channel(c[2]);
}

/// One premultiplied colour over a white or a black background, exactly as
/// the blend of composite_tile rounds it (8-bit premultiplied: c <= alpha).
std::uint32_t over_background(const std::uint8_t* c, bool white) {
  if (!white) return (std::uint32_t{c[3]} << 24) | (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | c[2];
  const std::uint32_t rest = 255u - c[3];
  const auto channel = [rest](std::uint8_t v) { return std::min(255u, v + rest); };
  return 0xff000000u | (channel(c[0]) << 16) | (channel(c[1]) << 8) | channel(c[2]);
}

/// The pixels of `tile` (one tile, or a row of it), blending the given layers.
void composite_tile(std::span<const LayerPixels* const> layers, const Rect& tile, const Linearize& distance, float bg,
                    Image& image) {
  const bool white = bg > 0.5f;
  const int width = image.width, height = image.height;
  std::array<Fragment, kMaxLayers> fragments{};
  for (int y = tile.y0; y < tile.y1; ++y) {
    std::uint32_t* row = image.pixels.data() +
                         static_cast<std::size_t>(height - 1 - y) * static_cast<std::size_t>(width);
    for (int x = tile.x0; x < tile.x1; ++x) {
      std::size_t n = 0;
      std::array<const float*, kMaxLayers> depths{};  // of the present layers, in their order
      for (const LayerPixels* layer : layers) {
        const std::size_t i = static_cast<std::size_t>(y - layer->row0) * static_cast<std::size_t>(width) +
                              static_cast<std::size_t>(x);
        const std::uint8_t* rgba = layer->rgba.data() + 4 * i;
        if (rgba[3] == 0) continue;
        depths[n] = layer->depth.data() + i;
        fragments[n++].rgba = rgba;
      }
      if (n == 0) continue;
      if (const std::uint8_t* c = fragments[0].rgba; n == 1) {
        // one surface (the floor alone, mostly): what the blend below rounds to
        row[x] = over_background(c, white);
        continue;
      }
      // nearest first (insertion, in place): coincident surfaces keep the layers' order
      for (std::size_t k = 0; n > 1 && k < n; ++k) {
        const Fragment f{distance(*depths[k]), fragments[k].rgba};
        std::size_t j = k;
        for (; j > 0 && fragments[j - 1].distance * (1 + kCoincidentDepth) > f.distance; --j)
          fragments[j] = fragments[j - 1];
        fragments[j] = f;
      }
      std::array<float, 4> acc{0, 0, 0, 0};
      for (std::size_t k = 0; k < n; ++k) {
        const float t = (1.0f - acc[3]) / 255.0f;
        for (std::size_t ch = 0; ch < 4; ++ch) acc[ch] += t * static_cast<float>(fragments[k].rgba[ch]);
      }
      const float t = 1.0f - acc[3];
      row[x] = to_argb({acc[0] + t * bg, acc[1] + t * bg, acc[2] + t * bg, acc[3] + t * bg});
    }
  }
}

}  // namespace

void fill_background(Image& image, Background background) {
  const float bg = background == Background::white ? 1.0f : 0.0f;
  std::fill(image.pixels.begin(), image.pixels.end(), to_argb({bg, bg, bg, bg}));
}

Image background_image(int width, int height, Background background) {
  Image image(width, height);
  fill_background(image, background);
  return image;
}

void composite_rows(std::span<const LayerPixels> layers, int y0, int y1, DepthRange range, Background background,
                    Image& image) {
  if (layers.empty()) return;
  const Linearize distance(range);
  const float bg = background == Background::white ? 1.0f : 0.0f;
  const TileMask& grid = layers.front().tiles;
  // Row by row through a row of tiles, not tile by tile, so that the layers
  // are read in the order they lie in memory.
  struct Present {
    std::array<const LayerPixels*, kMaxLayers> layers{};
    std::size_t n = 0;
  };
  std::vector<Present> row_of_tiles(static_cast<std::size_t>(grid.tiles_x()));
  for (int ty = y0 / TileMask::kTile; ty < std::min(grid.tiles_y(), (y1 + TileMask::kTile - 1) / TileMask::kTile);
       ++ty) {
    for (int tx = 0; tx < grid.tiles_x(); ++tx) {
      Present& p = row_of_tiles[static_cast<std::size_t>(tx)];
      p.n = 0;
      for (const LayerPixels& layer : layers)
        if (p.n < p.layers.size() && layer.tiles.marked(tx, ty)) p.layers[p.n++] = &layer;
    }
    const int row_end = std::min((ty + 1) * TileMask::kTile, std::min(y1, image.height));
    for (int y = ty * TileMask::kTile; y < row_end; ++y)
      for (int tx = 0; tx < grid.tiles_x(); ++tx) {
        const Present& p = row_of_tiles[static_cast<std::size_t>(tx)];
        if (p.n == 0) continue;
        const Rect span{tx * TileMask::kTile, y, std::min((tx + 1) * TileMask::kTile, image.width), y + 1};
        composite_tile({p.layers.data(), p.n}, span, distance, bg, image);
      }
  }
}

void composite_rows_in_two(std::span<const LayerPixels> layers, int y0, int y1, DepthRange range, Background background,
                           Image& image) {
  in_two_halves(y0, y1, [&](int lo, int hi) { composite_rows(layers, lo, hi, range, background, image); });
}

Image composite_layers(std::span<const LayerPixels> layers, int width, int height, DepthRange range,
                       Background background) {
  Image image = background_image(width, height, background);
  composite_rows(layers, 0, height, range, background, image);
  return image;
}

}  // namespace poecal::render
