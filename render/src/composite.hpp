// Compositing the resolved robot layers into one image on the CPU. A robot
// covers a fraction of its bounding box, so each layer records the tiles its
// meshes can touch, and only those are resolved, read back and blended; a
// full-screen shader pass pays texture fetches and a sorting network on every
// pixel, which llvmpipe made a quarter of the frame time.
#pragma once

#include "poecal/render/renderer.hpp"

#include <cstdint>
#include <future>
#include <span>
#include <utility>
#include <vector>

namespace poecal::render {

/// At most this many layers (robots plus one for triads and markers).
inline constexpr int kMaxLayers = 8;

/// A pixel rectangle [x0, x1) x [y0, y1), y up as in GL.
struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

/// The smallest rectangle holding all of them.
Rect bounding(std::span<const Rect> rectangles);

/// Which square tiles of a frame a layer covers.
class TileMask {
 public:
  static constexpr int kTile = 32;  // pixels

  void reset(int width, int height);
  void mark(const Rect& pixels);
  bool marked(int tx, int ty) const { return marked_[static_cast<std::size_t>(ty * tiles_x_ + tx)] != 0; }
  bool any() const;
  int tiles_x() const { return tiles_x_; }
  int tiles_y() const { return tiles_y_; }
  /// The marked pixels as a few rectangles: runs of tiles in a row, rows
  /// with the same runs merged, clipped to the frame.
  std::vector<Rect> rectangles() const;

 private:
  int width_ = 0, height_ = 0, tiles_x_ = 0, tiles_y_ = 0;
  std::vector<std::uint8_t> marked_;
};

/// Frame-sized storage that is not zeroed, in huge pages where the kernel has
/// them (image/large_allocation.hpp): a layer is written and read only in its
/// marked tiles.
class LargeBuffer {
 public:
  LargeBuffer() = default;
  LargeBuffer(LargeBuffer&& o) noexcept : data_(std::exchange(o.data_, nullptr)), bytes_(std::exchange(o.bytes_, 0)) {}
  LargeBuffer& operator=(LargeBuffer&& o) noexcept;
  ~LargeBuffer();
  void reserve(std::size_t bytes);
  void* data() { return data_; }
  const void* data() const { return data_; }

 private:
  void* data_ = nullptr;
  std::size_t bytes_ = 0;
};

template <class T>
class UninitializedBuffer {
 public:
  void reserve(std::size_t n) { storage_.reserve(n * sizeof(T)); }
  T* data() { return static_cast<T*>(storage_.data()); }
  const T* data() const { return static_cast<const T*>(storage_.data()); }

 private:
  LargeBuffer storage_;
};

/// One resolved layer: premultiplied RGBA and window depth of frame rows
/// from `row0` on (a band of the frame, or all of it), rows bottom up as
/// glReadPixels gives them, valid in the marked tiles of those rows. The
/// mask covers the whole frame.
struct LayerPixels {
  TileMask tiles;
  int row0 = 0;
  UninitializedBuffer<std::uint8_t> rgba;
  UninitializedBuffer<float> depth;
};

/// The camera's clipping distances, to turn window depth into distance.
struct DepthRange {
  double near = 0, far = 1;
};

/// Surfaces closer than this fraction of their distance count as one: the
/// actual and the calibrated robot often coincide, and the sign of their
/// tiny depth differences would otherwise stripe them pixel by pixel.
inline constexpr double kCoincidentDepth = 3e-3;

/// A frame of the background alone.
Image background_image(int width, int height, Background background);
void fill_background(Image& image, Background background);

/// Per pixel of frame rows [y0, y1) (whole tile rows, y up), the layers sorted
/// by distance, nearest first, a later layer in front of an earlier one that
/// it coincides with; blended front to back over the background, into `image`
/// (a background_image). The layers hold those rows.
void composite_rows(std::span<const LayerPixels> layers, int y0, int y1, DepthRange range, Background background,
                    Image& image);

/// `rows(lo, hi)` for the lower and the upper half of the tile rows of
/// [y0, y1), on two threads: for passes that write only their own rows.
template <class Rows>
void in_two_halves(int y0, int y1, const Rows& rows) {
  const int tile_rows = (y1 - y0 + TileMask::kTile - 1) / TileMask::kTile;
  if (tile_rows < 2) return rows(y0, y1);
  const int middle = y0 + tile_rows / 2 * TileMask::kTile;
  std::future<void> upper = std::async(std::launch::async, [&] { rows(middle, y1); });
  rows(y0, middle);
  upper.get();
}

/// composite_rows, the lower and the upper half of the tile rows on two
/// threads (they write different rows of `image`).
void composite_rows_in_two(std::span<const LayerPixels> layers, int y0, int y1, DepthRange range, Background background,
                           Image& image);

/// composite_rows over the whole frame.
Image composite_layers(std::span<const LayerPixels> layers, int width, int height, DepthRange range,
                       Background background);

}  // namespace poecal::render
