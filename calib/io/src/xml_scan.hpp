// Internal: where a URDF's elements and attributes stand in its text, so that
// an update can change a few attribute values and leave every other byte.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace poecal::detail {

struct XmlAttribute {
  std::string_view name;
  std::size_t value_begin = 0, value_end = 0;  // the value inside its quotes
};

struct XmlElement {
  std::string_view name;
  std::size_t begin = 0;    // its '<'
  std::size_t tag_end = 0;  // one past the start tag's '>'
  std::size_t end = 0;      // one past '/>' or the end tag's '>'
  int parent = -1;          // index into the scanned elements; -1 at the top
  std::vector<XmlAttribute> attributes;

  const XmlAttribute* attribute(std::string_view attribute_name) const;
};

/// Every element of the text in document order; comments, processing
/// instructions, DOCTYPE and CDATA are skipped. InputError at `source:line`
/// for text that is not well-formed.
std::vector<XmlElement> scan_xml(std::string_view text, const std::string& source);

/// An attribute's value with the five predefined entities decoded.
std::string attribute_value(std::string_view text, const XmlAttribute& attribute);

/// The first direct child of `parent` named `name`.
std::optional<std::size_t> child_element(const std::vector<XmlElement>& elements, std::size_t parent,
                                         std::string_view name);

}  // namespace poecal::detail
