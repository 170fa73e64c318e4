#include "outline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace poecal::render {

namespace {

constexpr float kAbsent = std::numeric_limits<float>::infinity();

}  // namespace

void OutlineBuffer::reset(int width, int height) {
  width_ = width;
  height_ = height;
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  distance_.assign(n, kAbsent);
  front_.assign(n, 0);
}

void OutlineBuffer::record_rows(std::span<const LayerPixels> layers, std::size_t outlined, int y0, int y1,
                                DepthRange range) {
  const LayerPixels& own = layers[outlined];
  const double a = range.near * range.far / (range.far - range.near), b = range.far / (range.far - range.near);
  const auto distance_of = [&](float depth) { return a / (b - static_cast<double>(depth)); };
  const auto w = static_cast<std::size_t>(width_);
  for (int y = y0; y < std::min(y1, height_); ++y) {
    const int ty = y / TileMask::kTile;
    for (int x = 0; x < width_; ++x) {
      const int tx = x / TileMask::kTile;
      if (!own.tiles.marked(tx, ty)) continue;
      const std::size_t i = static_cast<std::size_t>(y - own.row0) * w + static_cast<std::size_t>(x);
      const float depth = own.depth.data()[i];
      if (own.rgba.data()[4 * i + 3] == 0 || depth >= 1.0f) continue;
      const double d = distance_of(depth);
      bool front = true;
      for (std::size_t l = 0; l < layers.size() && front; ++l) {
        const LayerPixels& other = layers[l];
        if (l == outlined || !other.tiles.marked(tx, ty)) continue;
        const std::size_t j = static_cast<std::size_t>(y - other.row0) * w + static_cast<std::size_t>(x);
        const float od = other.depth.data()[j];
        if (other.rgba.data()[4 * j + 3] == 0 || od >= 1.0f) continue;
        // as the compositor orders them: coincident surfaces are one
        front = distance_of(od) * (1 + kCoincidentDepth) >= d;
      }
      const std::size_t k = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x);
      distance_[k] = static_cast<float>(d);
      front_[k] = front ? 1 : 0;
    }
  }
}

void OutlineBuffer::draw_rows(const TileMask& tiles, int radius, std::uint32_t argb, int y0, int y1,
                              Image& image) const {
  const auto w = static_cast<std::size_t>(width_);
  const auto far_from = [&](std::size_t k, float d) {
    return distance_[k] > d * static_cast<float>(1 + kOutlineDepthStep);
  };
  for (int y = std::max(y0, 0); y < std::min(y1, height_); ++y) {
    for (int x = 0; x < width_; ++x) {
      if (!tiles.marked(x / TileMask::kTile, y / TileMask::kTile)) continue;
      const std::size_t k = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x);
      if (!front_[k]) continue;
      const float d = distance_[k];
      bool edge = false;
      for (int s = 1; s <= radius && !edge; ++s) {
        // beyond the frame counts as empty: a robot cut by the border is outlined there
        edge = x - s < 0 || x + s >= width_ || y - s < 0 || y + s >= height_ ||
               far_from(k - static_cast<std::size_t>(s), d) || far_from(k + static_cast<std::size_t>(s), d) ||
               far_from(k - static_cast<std::size_t>(s) * w, d) || far_from(k + static_cast<std::size_t>(s) * w, d);
      }
      if (edge) image.pixels[static_cast<std::size_t>(height_ - 1 - y) * w + static_cast<std::size_t>(x)] = argb;
    }
  }
}

namespace {

std::uint32_t opaque_argb(const Rgb& c) {
  const auto channel = [](double v) { return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  return 0xff000000u | (channel(c.r) << 16) | (channel(c.g) << 8) | channel(c.b);
}

}  // namespace

void FrameOutlines::reset(const std::vector<std::optional<Rgb>>& outlines, int width, int height) {
  width_ = width;
  height_ = height;
  outlined_.clear();
  for (std::size_t l = 0; l < outlines.size(); ++l)
    if (outlines[l]) outlined_.push_back({l + 1, opaque_argb(*outlines[l])});
  if (buffers_.size() < outlined_.size()) buffers_.resize(outlined_.size());
  for (std::size_t o = 0; o < outlined_.size(); ++o) buffers_[o].reset(width, height);
}

void FrameOutlines::record_rows(std::span<const LayerPixels> layers, int y0, int y1, DepthRange range) {
  in_two_halves(y0, y1, [&](int lo, int hi) {
    for (std::size_t o = 0; o < outlined_.size(); ++o)
      buffers_[o].record_rows(layers, outlined_[o].layer, lo, hi, range);
  });
}

void FrameOutlines::draw(std::span<const LayerPixels> layers, Image& image) const {
  const int radius = outline_radius(width_, height_);
  in_two_halves(0, height_, [&](int lo, int hi) {
    for (std::size_t o = 0; o < outlined_.size(); ++o)
      buffers_[o].draw_rows(layers[outlined_[o].layer].tiles, radius, outlined_[o].argb, lo, hi, image);
  });
}

int outline_radius(int width, int height) {
  return std::max(1, static_cast<int>(std::lround(std::min(width, height * 4 / 3) / 640.0)));
}

}  // namespace poecal::render
