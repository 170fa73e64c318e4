// The calibration report: an A4 PDF of eight pages and one figure file per
// page that has data (figures/NAME.png, and .svg on request).
#pragma once

#include "poecal/image/image.hpp"
#include "poecal/record/result_record.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace poecal::reports {

/// A render made elsewhere (the render step), received as PNG bytes so that
/// reports never depends on the renderer. The first image is the summary's
/// overlay; the caption should state the magnification factor.
struct ReportImage {
  std::string title, caption;
  std::vector<unsigned char> png;
  std::vector<record::ColorKey> legend;  // drawn as swatches under the image
  /// The pixels, when the caller has them (cairo's ARGB32: premultiplied
  /// 0xAARRGGBB, top row first): an opaque image is then drawn from them,
  /// to the same result as from `png`, without decoding it.
  image::Pixels argb;
  int width = 0, height = 0;
};

struct ReportOptions {
  int dpi = 150;  // PNG resolution: 150, or 300 for print
  bool png = true;
  bool svg = false;
};

/// One output file: `name` is relative to the output folder ("report.pdf",
/// "figures/convergence.png"); `content` holds its bytes.
struct ReportFile {
  std::string name;
  std::string content;
};

/// Draws the report; the same inputs give the same bytes. Throws
/// std::runtime_error when cairo fails.
std::vector<ReportFile> make_report(const record::ResultRecord& result, const std::vector<ReportImage>& images,
                                    const ReportOptions& options = {});

/// Number of PDF pages make_report writes (always the same, so that pages
/// keep their numbers; a page without data shows a note), and one more, the
/// last, for a calibration with compliance.
constexpr int kReportPageCount = 8;

}  // namespace poecal::reports
