#include "poecal/reports/dependency_versions.hpp"

#include <cairo.h>
#include <pango/pango.h>

namespace poecal::reports {

std::vector<std::pair<std::string, std::string>> dependency_versions() {
  return {{"cairo", cairo_version_string()}, {"pango", pango_version_string()}};
}

}  // namespace poecal::reports
