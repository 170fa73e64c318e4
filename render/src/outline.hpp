// The silhouette outline of one robot (the actual one of an overlay): where
// the calibrated robot coincides with it and is drawn in front, the outline
// still shows where the actual robot is. Depth-aware edge detection on the
// robot's own resolved layer: a pixel of the robot whose neighbour within the
// line width is not the robot, or is much farther, lies on its silhouette.
#pragma once

#include "composite.hpp"
#include "poecal/image/large_allocation.hpp"
#include "poecal/render/colors.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace poecal::render {

/// A frame's distances of the outlined layer (infinite where it is absent)
/// and whether it is in front there (no other layer nearer than coincident),
/// gathered band by band, since the edge test needs the rows around a band.
class OutlineBuffer {
 public:
  void reset(int width, int height);
  /// Rows [y0, y1) (y up) of layer `outlined` among `layers`.
  void record_rows(std::span<const LayerPixels> layers, std::size_t outlined, int y0, int y1, DepthRange range);
  /// Paints the silhouette pixels of rows [y0, y1) (y up) that are in front,
  /// `radius` pixels wide, in `argb` (opaque) over `image`, within the
  /// outlined layer's tiles; every row must be recorded.
  void draw_rows(const TileMask& tiles, int radius, std::uint32_t argb, int y0, int y1, Image& image) const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<float, image::LargeAllocator<float>> distance_;
  std::vector<std::uint8_t, image::LargeAllocator<std::uint8_t>> front_;
};

/// The outlines of one frame: a buffer for each outlined robot layer of a
/// draw list (layer l of the list is layers[l + 1] of the frame: the floor's
/// is first), recorded and drawn a half of the rows on each of two threads.
class FrameOutlines {
 public:
  /// outlines[l]: the colour of list layer l's outline, if it has one.
  void reset(const std::vector<std::optional<Rgb>>& outlines, int width, int height);
  void record_rows(std::span<const LayerPixels> layers, int y0, int y1, DepthRange range);
  /// Paints every recorded outline over `image`.
  void draw(std::span<const LayerPixels> layers, Image& image) const;

 private:
  struct Outlined {
    std::size_t layer;  // of the frame
    std::uint32_t argb;
  };
  std::vector<Outlined> outlined_;
  std::vector<OutlineBuffer> buffers_;  // kept: their memory is reused
  int width_ = 0, height_ = 0;
};

/// Neighbours this fraction of a pixel's distance farther count as another
/// surface (an arm in front of the body), as an empty neighbour does.
inline constexpr double kOutlineDepthStep = 0.03;

/// The outline's width for a frame: 2 pixels at 1280 wide, at least 1.
int outline_radius(int width, int height);

}  // namespace poecal::render
