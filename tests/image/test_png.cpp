// PNG files of images: round trips, the colour type chosen by opacity, the
// same bytes for the same pixels, rgb24 views, messages naming the file, and
// the difference of two images.
#include "poecal/image/image_compare.hpp"
#include "poecal/image/image_error.hpp"
#include "poecal/image/png.hpp"
#include "poecal/image/png_data.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace poecal::image {
namespace {

using ::testing::HasSubstr;

/// A gradient with every alpha the test asks for (premultiplied).
Image gradient(int w, int h, bool opaque) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint32_t a = opaque ? 255 : static_cast<std::uint32_t>((x * 255) / (w - 1));
      const auto c = [a](std::uint32_t v) { return (v * a + 127) / 255; };
      image.at(x, y) = a << 24 | c(5 * x % 256) << 16 | c(7 * y % 256) << 8 | c((x + y) % 256);
    }
  return image;
}

/// The PNG's colour type byte: 2 RGB, 6 RGBA.
int colour_type(const std::string& png) { return static_cast<unsigned char>(png.at(25)); }

TEST(Png, OpaqueImagesRoundTripExactlyAsRgb) {
  const Image image = gradient(37, 23, true);
  const std::string png = encode_png(image);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(colour_type(png), 2);
  const Image back = decode_png(png);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.pixels, image.pixels);
  EXPECT_EQ(image_difference(back, image), 0.0);
}

TEST(Png, TransparentImagesKeepTheirAlpha) {
  const Image image = gradient(40, 10, false);
  const std::string png = encode_png(image);
  EXPECT_EQ(colour_type(png), 6);
  const Image back = decode_png(png);
  for (int x = 0; x < image.width; ++x) EXPECT_EQ(back.at(x, 3) >> 24, image.at(x, 3) >> 24) << x;
  // premultiplied channels come back within a step of rounding
  EXPECT_LT(image_difference(back, image), 1.0 / 255);
  EXPECT_FALSE(image.opaque());
}

TEST(Png, SamePixelsGiveTheSameBytes) {
  EXPECT_EQ(encode_png(gradient(64, 48, true)), encode_png(gradient(64, 48, true)));
  EXPECT_NE(encode_png(gradient(64, 48, true), {.compression_level = 1}),
            encode_png(gradient(64, 48, true), {.compression_level = 9}));
}

TEST(Png, Rgb24ViewsIgnoreTheUnusedByte) {
  Image image = gradient(16, 8, true);
  const std::string opaque = encode_png(image);
  for (std::uint32_t& p : image.pixels) p &= 0x00ffffffu;  // cairo leaves it undefined
  ImageView view = ImageView::of(image);
  view.format = ImageView::Format::rgb24;
  EXPECT_EQ(encode_png(view), opaque);
}

TEST(Png, UnreadableFilesAreErrorsNamingThem) {
  try {
    decode_png("not a png", "figure.png");
    FAIL() << "no ImageError";
  } catch (const ImageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("figure.png: cannot read the PNG"));
  }
  const std::filesystem::path missing = std::filesystem::temp_directory_path() / "poecal-no-such-file.png";
  EXPECT_THROW(read_png(missing), ImageError);
}

TEST(Png, ReadsAFileItWrote) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "poecal-image-test.png";
  const Image image = gradient(20, 20, true);
  const std::string png = encode_png(image);
  std::ofstream(file, std::ios::binary).write(png.data(), static_cast<std::streamsize>(png.size()));
  EXPECT_EQ(read_png(file).pixels, image.pixels);
  std::filesystem::remove(file);
}

TEST(ImageDifference, IsZeroForEqualAndGrowsWithTheChange) {
  const Image a = gradient(10, 10, true);
  Image b = a;
  EXPECT_EQ(image_difference(a, b), 0.0);
  b.at(3, 3) ^= 0x00ff0000u;  // one pixel's red channel changed completely
  EXPECT_GT(image_difference(a, b), 0.0);
  EXPECT_LE(image_difference(a, b), 1.0 / 100);
  EXPECT_EQ(image_difference(a, Image(10, 9)), 1.0);  // other sizes
}

TEST(Image, ColorDividesTheAlphaOut) {
  Image image(1, 1);
  image.at(0, 0) = 0x80402010u;  // alpha 128, premultiplied
  const Rgba8 c = image.color(0, 0);
  EXPECT_EQ(c.a, 128);
  EXPECT_EQ(c.r, 128);
  EXPECT_EQ(c.g, 64);
  EXPECT_EQ(c.b, 32);
}

// tEXt chunks before the pixels: keyword, a zero byte, the text; the pixels
// and the determinism stay
TEST(Png, TextChunksCarryTheirKeywordAndText) {
  const Image image = gradient(8, 4, true);
  const std::string png = encode_png(image, {.text = {{"Title", "A figure"}, {"Description", "What it shows"}}});
  EXPECT_NE(png.find(std::string("tEXtTitle\0A figure", 18)), std::string::npos);
  EXPECT_NE(png.find(std::string("tEXtDescription\0What it shows", 29)), std::string::npos);
  EXPECT_LT(png.find("tEXt"), png.find("IDAT"));
  EXPECT_EQ(png, encode_png(image, {.text = {{"Title", "A figure"}, {"Description", "What it shows"}}}));
  EXPECT_EQ(decode_png(png).pixels, image.pixels);
  EXPECT_EQ(encode_png(image).find("tEXt"), std::string::npos);
}

// The IDAT data of an RGB PNG inflate to its filtered rows: one filter byte
// and three bytes a pixel per row, the rows' values as written.
TEST(PngData, AnRgbPngsIdatInflatesToItsFilteredRows) {
  const Image image = gradient(37, 23, true);
  const std::string png = encode_png(image);
  const std::optional<PngRgbData> d =
      png_rgb_data(std::span(reinterpret_cast<const unsigned char*>(png.data()), png.size()));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->width, 37);
  EXPECT_EQ(d->height, 23);
  const std::size_t rows = 23 * (1 + 3 * 37);
  const std::optional<std::string> raw = inflate_at_most(d->idat, rows);
  ASSERT_TRUE(raw);
  ASSERT_EQ(raw->size(), rows);
  // the first row has no row above it: UP leaves it as it is
  const Rgba8 first = image.color(0, 0);
  EXPECT_EQ(static_cast<unsigned char>((*raw)[1]), first.r);
  EXPECT_EQ(static_cast<unsigned char>((*raw)[2]), first.g);
  EXPECT_EQ(inflate_at_most(d->idat, rows - 1), std::nullopt);  // longer than allowed
  EXPECT_EQ(inflate_at_most("not zlib", 100), std::nullopt);
}

TEST(PngData, OnlyRgbPngsHaveIt) {
  const std::string rgba = encode_png(gradient(8, 8, false));
  EXPECT_FALSE(png_rgb_data(std::span(reinterpret_cast<const unsigned char*>(rgba.data()), rgba.size())));
  const std::string text = "not a PNG at all, but long enough to be read as one";
  EXPECT_FALSE(png_rgb_data(std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size())));
}

}  // namespace
}  // namespace poecal::image
