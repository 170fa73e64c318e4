#include "pdf_png_images.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string_view>

namespace poecal::reports {

namespace {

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
  const std::optional<std::string> rgb = image::inflate_at_most(deflated, 3 * kPlaceholderWidth * kPlaceholderHeight);
  if (!rgb || rgb->size() != 6) return std::nullopt;
  const auto* p = reinterpret_cast<const unsigned char*>(rgb->data());
  if (p[1] != kMarkA || p[2] != kMarkB || p[3] != kMarkC || p[5] != kMarkD || p[0] != p[4]) return std::nullopt;
  return p[0];
}

/// The cross-reference table: "xref\n0 N\n", then N entries of 20 bytes.
struct Xref {
  std::size_t at = 0, entries = 0, startxref = 0;
  std::vector<std::size_t> offsets;  // of objects 0 .. N-1
};

Xref read_xref(std::string_view text) {
  Xref x;
  x.startxref = text.rfind("startxref\n");
  if (x.startxref == std::string_view::npos) unexpected("no startxref");
  x.at = static_cast<std::size_t>(number_at(text, x.startxref + 10));
  if (text.substr(x.at, 7) != "xref\n0 ") unexpected("the xref table");
  const long count = number_at(text, x.at + 7, &x.entries);
  ++x.entries;  // the newline
  if (count < 1 || x.entries + 20 * static_cast<std::size_t>(count) > x.startxref) unexpected("the xref entries");
  x.offsets.resize(static_cast<std::size_t>(count));
  for (std::size_t k = 1; k < x.offsets.size(); ++k)
    x.offsets[k] = static_cast<std::size_t>(number_at(text, x.entries + 20 * k));
  return x;
}

struct Edit {
  std::size_t at, length;  // the bytes replaced
  std::string text;
};

/// The edits that put `image` in place of the placeholder object at `at`
/// (its stream from `data` to `end`): its length, size and parameters, data.
void replace_placeholder(std::string_view text, const Xref& xref, std::size_t at, std::size_t data, std::size_t end,
                         const PngImageData& image, std::vector<Edit>& edits) {
  const std::string_view dict = text.substr(at, data - at);
  const std::string size = fmt::format("   /Width {}\n   /Height {}\n", kPlaceholderWidth, kPlaceholderHeight);
  const std::size_t size_at = dict.find(size), length_at = dict.find("/Length ");
  if (size_at == std::string_view::npos || length_at == std::string_view::npos) unexpected("a placeholder");
  // the stream's length: a number, or "M 0 R", an object holding it
  std::size_t after = 0;
  const long length = number_at(text, at + length_at + 8, &after);
  const std::string new_length = std::to_string(image.idat.size());
  if (text.substr(after, 5) == " 0 R\n") {
    if (length <= 0 || static_cast<std::size_t>(length) >= xref.offsets.size()) unexpected("a length object");
    const std::size_t object = xref.offsets[static_cast<std::size_t>(length)];
    const std::string head = fmt::format("{} 0 obj\n", length);
    if (text.substr(object, head.size()) != head) unexpected("a length object");
    std::size_t value_end = 0;
    number_at(text, object + head.size(), &value_end);
    edits.push_back({object + head.size(), value_end - (object + head.size()), "   " + new_length});
  } else {
    edits.push_back({at + length_at + 8, after - (at + length_at + 8), new_length});
  }
  edits.push_back({at + size_at, size.size(),
                   fmt::format("   /Width {0}\n   /Height {1}\n   /DecodeParms << /Predictor 15 /Colors 3 "
                               "/BitsPerComponent 8 /Columns {0} >>\n",
                               image.width, image.height)});
  edits.push_back({data, end - data, image.idat});
}

/// `text` with the edits made and the table's offsets moved with them.
std::string apply(std::string_view text, const Xref& xref, std::vector<Edit> edits) {
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.at < b.at; });
  std::string out;
  out.reserve(text.size());
  std::vector<std::pair<std::size_t, long>> shifts;  // from this old offset on, moved by
  std::size_t copied = 0;
  long shift = 0;
  for (const Edit& e : edits) {
    if (e.at < copied) unexpected("overlapping edits");
    out.append(text.substr(copied, e.at - copied)).append(e.text);
    copied = e.at + e.length;
    shift += static_cast<long>(e.text.size()) - static_cast<long>(e.length);
    shifts.emplace_back(copied, shift);
  }
  const auto moved = [&](std::size_t old) {
    long by = 0;
    for (const auto& [from, s] : shifts)
      if (old >= from) by = s;
    return static_cast<long>(old) + by;
  };
  out.append(text.substr(copied, xref.entries + 20 - copied));  // through object 0's entry
  for (std::size_t k = 1; k < xref.offsets.size(); ++k)
    out.append(fmt::format("{:010d}", moved(xref.offsets[k]))).append(text.substr(xref.entries + 20 * k + 10, 10));
  const std::size_t table_end = xref.entries + 20 * xref.offsets.size();
  out.append(text.substr(table_end, xref.startxref + 10 - table_end));
  out.append(fmt::format("{}\n%%EOF\n", moved(xref.at)));
  return out;
}

}  // namespace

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
  const Xref xref = read_xref(text);
  const std::string size = fmt::format("   /Width {}\n   /Height {}\n", kPlaceholderWidth, kPlaceholderHeight);
  std::vector<Edit> edits;
  for (std::size_t k = 1; k < xref.offsets.size(); ++k) {
    const std::size_t at = xref.offsets[k], stream = text.find(">>\nstream\n", at);
    if (stream == std::string_view::npos) continue;
    const std::string_view dict = text.substr(at, stream - at);
    if (dict.find("endobj") != std::string_view::npos || dict.find("/Subtype /Image") == std::string_view::npos ||
        dict.find("/Filter /FlateDecode") == std::string_view::npos || dict.find(size) == std::string_view::npos)
      continue;
    const std::size_t data = stream + 10, end = text.find("\nendstream", data);
    if (end == std::string_view::npos) unexpected("a stream without its end");
    const std::optional<int> index = placeholder_index(text.substr(data, end - data));
    if (!index || *index >= static_cast<int>(images.size()) || !images[static_cast<std::size_t>(*index)]) continue;
    replace_placeholder(text, xref, at, data, end, *images[static_cast<std::size_t>(*index)], edits);
    if (replaced) ++*replaced;
  }
  return edits.empty() ? pdf : apply(text, xref, std::move(edits));
}

}  // namespace poecal::reports
