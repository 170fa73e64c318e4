// Internal: urdfdom's parse of a URDF's text, with the errors it logs.
#pragma once

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>
#include <vector>

namespace poecal::detail {

struct ParsedUrdf {
  urdf::ModelInterfaceSharedPtr urdf;  ///< null when urdfdom refused the text
  std::vector<std::string> messages;   ///< urdfdom's errors, also those of a parse that went on
};

/// urdfdom hands some attribute text (a bad xyz, rpy, size or rgba) to
/// console_bridge as a format string, so a '%' there would be read as a
/// conversion. Such text is parsed with no log, and its messages come from a
/// second parse of a copy with every '%' doubled: that formats back to '%'
/// (names passed as arguments show '%%').
ParsedUrdf parse_with_messages(const std::string& xml);

/// The messages joined, or why there are none.
std::string messages_text(const std::vector<std::string>& messages);

}  // namespace poecal::detail
