#include "pdf_png_images.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstring>
#include <stdexcept>

namespace poecal::reports {

namespace {

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

// A placeholder's two pixels: index, 0x5a, 0xa5 and 0x3c, index, 0xc3.
constexpr unsigned char kMarkA = 0x5a, kMarkB = 0xa5, kMarkC = 0x3c, kMarkD = 0xc3;

[[noreturn]] void unexpected(std::string_view what) {
  throw std::runtime_error(fmt::format("report: the PDF is not as expected ({})", what));
}

long number_at(std::string_view text, std::size_t at, std::size_t* end = nullptr) {
  while (at < text.size() && text[at] == ' ') ++at;
  long value = 0;
  const auto [p, ec] = std::from_chars(text.data() + at, text.data() + text.size(), value);
  if (ec != std::errc()) unexpected("a number");
  if (end) *end = static_cast<std::size_t>(p - text.data());
  return value;
}

/// The index a placeholder's stream names, if it is one.
std::optional<int> placeholder_index(std::string_view deflated) {
  std::array<unsigned char, 3 * kPlaceholderWidth * kPlaceholderHeight + 1> rgb{};
  uLongf size = rgb.size();
  if (uncompress(rgb.data(), &size, reinterpret_cast<const Bytef*>(deflated.data()), deflated.size()) != Z_OK ||
      size != rgb.size() - 1)
    return std::nullopt;
  if (rgb[1] != kMarkA || rgb[2] != kMarkB || rgb[3] != kMarkC || rgb[5] != kMarkD || rgb[0] != rgb[4])
    return std::nullopt;
  return rgb[0];
}

struct Edit {
  std::size_t at, length;  // the bytes replaced
  std::string text;
};

}  // namespace

std::optional<PngImageData> png_image_data(const std::vector<unsigned char>& png) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png.size() < 33 || !std::equal(std::begin(kSignature), std::end(kSignature), png.begin())) return std::nullopt;
  PngImageData d;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t length = be32(&png[at]);
    if (length > png.size() - at - 12) return std::nullopt;
    const std::string_view type(reinterpret_cast<const char*>(&png[at + 4]), 4);
    const unsigned char* data = &png[at + 8];
    if (type == "IHDR") {
      // 8 bits, RGB, deflate, adaptive filters, not interlaced
      if (length != 13 || data[8] != 8 || data[9] != 2 || data[10] != 0 || data[11] != 0 || data[12] != 0)
        return std::nullopt;
      d.width = static_cast<int>(be32(data));
      d.height = static_cast<int>(be32(data + 4));
    } else if (type == "IDAT") {
      d.idat.append(reinterpret_cast<const char*>(data), length);
    } else if (type == "IEND") {
      break;
    }
    at += 12 + length;
  }
  if (d.width <= 0 || d.height <= 0 || d.idat.empty()) return std::nullopt;
  return d;
}

cairo_surface_t* placeholder_surface(int index) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, kPlaceholderWidth, kPlaceholderHeight);
  cairo_surface_flush(s);
  auto* pixels = reinterpret_cast<std::uint32_t*>(cairo_image_surface_get_data(s));
  const auto i = static_cast<std::uint32_t>(index & 0xff);
  pixels[0] = 0xff000000u | (i << 16) | (std::uint32_t{kMarkA} << 8) | kMarkB;
  pixels[1] = 0xff000000u | (std::uint32_t{kMarkC} << 16) | (i << 8) | kMarkD;
  cairo_surface_mark_dirty(s);
  return s;
}

std::string with_png_images(std::string pdf, const std::vector<const PngImageData*>& images, int* replaced) {
  if (replaced) *replaced = 0;
  const std::string_view text(pdf);
  // the cross-reference table: "xref\n0 N\n", then N entries of 20 bytes
  const std::size_t startxref = text.rfind("startxref\n");
  if (startxref == std::string_view::npos) unexpected("no startxref");
  const auto xref = static_cast<std::size_t>(number_at(text, startxref + 10));
  if (text.substr(xref, 7) != "xref\n0 ") unexpected("the xref table");
  std::size_t entries_at = 0;
  const long count = number_at(text, xref + 7, &entries_at);
  ++entries_at;  // the newline
  if (count < 1 || entries_at + 20 * static_cast<std::size_t>(count) > startxref) unexpected("the xref entries");
  std::vector<std::size_t> offsets(static_cast<std::size_t>(count));
  for (long k = 1; k < count; ++k)
    offsets[static_cast<std::size_t>(k)] =
        static_cast<std::size_t>(number_at(text, entries_at + 20 * static_cast<std::size_t>(k)));

  std::vector<Edit> edits;
  const std::string placeholder_size =
      fmt::format("   /Width {}\n   /Height {}\n", kPlaceholderWidth, kPlaceholderHeight);
  for (long k = 1; k < count; ++k) {
    const std::size_t at = offsets[static_cast<std::size_t>(k)];
    const std::size_t stream = text.find(">>\nstream\n", at);
    if (stream == std::string_view::npos) continue;
    const std::string_view dict = text.substr(at, stream - at);
    if (dict.find("endobj") != std::string_view::npos || dict.find("/Subtype /Image") == std::string_view::npos ||
        dict.find("/Filter /FlateDecode") == std::string_view::npos ||
        dict.find("/DecodeParms") != std::string_view::npos)
      continue;
    const std::size_t size_at = dict.find(placeholder_size), length_at = dict.find("/Length ");
    if (size_at == std::string_view::npos || length_at == std::string_view::npos) continue;
    const std::size_t data = stream + 10, end = text.find("\nendstream", data);
    if (end == std::string_view::npos) unexpected("a stream without its end");
    const std::optional<int> index = placeholder_index(text.substr(data, end - data));
    if (!index || *index >= static_cast<int>(images.size()) || !images[static_cast<std::size_t>(*index)]) continue;
    const PngImageData& image = *images[static_cast<std::size_t>(*index)];
    // the stream's length: a number, or "M 0 R", an object holding it
    std::size_t after = 0;
    const long length = number_at(text, at + length_at + 8, &after);
    const std::string new_length = std::to_string(image.idat.size());
    if (text.substr(after, 6) == " 0 R\n ") {
      if (length <= 0 || length >= count) unexpected("a length object");
      const std::size_t object = offsets[static_cast<std::size_t>(length)];
      const std::string head = fmt::format("{} 0 obj\n", length);
      if (text.substr(object, head.size()) != head) unexpected("a length object");
      std::size_t value_end = 0;
      const std::size_t value_at = object + head.size();
      number_at(text, value_at, &value_end);
      edits.push_back({value_at, value_end - value_at, "   " + new_length});
    } else {
      edits.push_back({at + length_at + 8, after - (at + length_at + 8), new_length});
    }
    edits.push_back({at + size_at, placeholder_size.size(),
                     fmt::format("   /Width {}\n   /Height {}\n   /DecodeParms << /Predictor 15 /Colors 3 "
                                 "/BitsPerComponent 8 /Columns {} >>\n",
                                 image.width, image.height, image.width)});
    edits.push_back({data, end - data, image.idat});
    if (replaced) ++*replaced;
  }
  if (edits.empty()) return pdf;

  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.at < b.at; });
  std::string out;
  out.reserve(pdf.size());
  std::size_t copied = 0;
  std::vector<std::pair<std::size_t, long>> shifts;  // from this old offset on, moved by
  long shift = 0;
  for (const Edit& e : edits) {
    if (e.at < copied) unexpected("overlapping edits");
    out.append(text.substr(copied, e.at - copied));
    out.append(e.text);
    copied = e.at + e.length;
    shift += static_cast<long>(e.text.size()) - static_cast<long>(e.length);
    shifts.emplace_back(copied, shift);
  }
  const auto moved = [&](std::size_t old) {
    long by = 0;
    for (const auto& [from, s] : shifts)
      if (old >= from) by = s;
    return static_cast<std::size_t>(static_cast<long>(old) + by);
  };
  // everything up to the table, then the table and startxref with the new offsets
  out.append(text.substr(copied, entries_at - copied));
  for (long k = 0; k < count; ++k) {
    const std::size_t entry = entries_at + 20 * static_cast<std::size_t>(k);
    if (k == 0) {
      out.append(text.substr(entry, 20));
      continue;
    }
    out.append(fmt::format("{:010d}", moved(offsets[static_cast<std::size_t>(k)])));
    out.append(text.substr(entry + 10, 10));
  }
  const std::size_t table_end = entries_at + 20 * static_cast<std::size_t>(count);
  out.append(text.substr(table_end, startxref + 10 - table_end));
  out.append(fmt::format("{}\n%%EOF\n", moved(xref)));
  return out;
}

}  // namespace poecal::reports
