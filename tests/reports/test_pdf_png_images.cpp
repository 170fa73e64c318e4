// A render's PNG data goes into the PDF as it is: the image stream holds the
// PNG's IDAT bytes, no placeholder is left, the cross-reference table still
// points at every object, and the text still reads (pdftotext).
#include "pdf_png_images.hpp"
#include "pdf_text.hpp"
#include "result_fixture.hpp"

#include "poecal/image/png.hpp"
#include "poecal/reports/report.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>

namespace poecal::reports {
namespace {

constexpr ReportOptions kPdfAt72Dpi{.dpi = 72, .png = false, .svg = false};

/// A 96 x 72 render-like image: a colour ramp, opaque.
image::Image colour_ramp() {
  image::Image im(96, 72);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      im.pixels[static_cast<std::size_t>(y * im.width + x)] = 0xff000000u | (static_cast<std::uint32_t>(x * 2) << 16) |
                                                              (static_cast<std::uint32_t>(y * 3) << 8) | 0x40;
  return im;
}

ReportImage ramp_render(const std::string& png) {
  ReportImage r;
  r.title = "Overlay";
  r.caption = "A ramp.";
  r.png.assign(png.begin(), png.end());
  return r;
}

/// Each entry of the table points at "k 0 obj".
bool xref_finds_every_object(const std::string& pdf) {
  const std::size_t startxref = pdf.rfind("startxref\n");
  const std::size_t xref = std::stoul(pdf.substr(startxref + 10));
  if (pdf.compare(xref, 7, "xref\n0 ") != 0) return false;
  const std::size_t count = std::stoul(pdf.substr(xref + 7));
  const std::size_t entries = pdf.find('\n', xref + 7) + 1;
  for (std::size_t k = 1; k < count; ++k) {
    const std::size_t at = std::stoul(pdf.substr(entries + 20 * k, 10));
    if (pdf.compare(at, fmt::format("{} 0 obj", k).size(), fmt::format("{} 0 obj", k)) != 0) return false;
  }
  return true;
}

TEST(PdfPngImages, TheRendersIdatBytesAreItsImageStream) {
  const std::string png = image::encode_png(colour_ramp());
  const std::optional<PngImageData> data = image::png_rgb_data(std::vector<unsigned char>(png.begin(), png.end()));
  ASSERT_TRUE(data);
  EXPECT_EQ(data->width, 96);
  EXPECT_EQ(data->height, 72);
  const std::string pdf = make_report(test::fixture(), {ramp_render(png)}, kPdfAt72Dpi).front().content;
  EXPECT_NE(pdf.find(data->idat), std::string::npos);
  EXPECT_NE(pdf.find("/Width 96\n   /Height 72\n   /DecodeParms << /Predictor 15 /Colors 3 /BitsPerComponent 8 "
                     "/Columns 96 >>"),
            std::string::npos);
  EXPECT_EQ(pdf.find(fmt::format("/Width {}\n   /Height {}\n", kPlaceholderWidth, kPlaceholderHeight)),
            std::string::npos);
  EXPECT_TRUE(xref_finds_every_object(pdf));
  EXPECT_TRUE(test::contains(test::pdf_text(pdf), "A ramp."));
}

// An RGBA PNG is not of the kind: cairo embeds its pixels itself.
TEST(PdfPngImages, OtherPngsAreLeftToCairo) {
  image::Image im = colour_ramp();
  im.pixels[0] = 0x80402010u;  // one see-through pixel: RGBA
  const std::string png = image::encode_png(im);
  EXPECT_FALSE(image::png_rgb_data(std::vector<unsigned char>(png.begin(), png.end())));
  const std::string pdf = make_report(test::fixture(), {ramp_render(png)}, kPdfAt72Dpi).front().content;
  EXPECT_EQ(pdf.find("/DecodeParms"), std::string::npos);
  EXPECT_NE(pdf.find("/Width 96\n   /Height 72\n"), std::string::npos);
  EXPECT_TRUE(xref_finds_every_object(pdf));
}

}  // namespace
}  // namespace poecal::reports
