#include "poecal/estimate/identification.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <set>

namespace poecal {

std::string unidentifiable_hint(const MinimalModel& model, const UnidentifiableCombination& combination) {
  std::set<int> joints;
  bool tool = false;
  for (const auto& [k, weight] : combination.terms) {
    const int joint = model.parameters()[static_cast<std::size_t>(k)].joint;
    if (joint == model.dof()) tool = true;
    else joints.insert(joint + 1);
  }
  std::string hint;
  if (!joints.empty())
    hint = fmt::format("move joint{} {} over a wider range, independently of the others", joints.size() > 1 ? "s" : "",
                       fmt::join(joints, ", "));
  if (tool)
    hint +=
        fmt::format("{}vary the tool orientation more (the wrist joints), or measure a tool point off the last axis",
                    hint.empty() ? "" : "; ");
  return hint;
}

}  // namespace poecal
