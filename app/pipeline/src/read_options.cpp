#include "poecal/pipeline/read_options.hpp"

namespace poecal::pipeline {

ReadOptions read_options_for(ReadOptions options, const Model& model) {
  options.joint_types.clear();
  for (const Joint& j : model.joints) options.joint_types.push_back(j.type);
  return options;
}

void warn_all(const ReadNotes& notes, const Log& log) {
  for (const std::string& w : notes.warnings) log.warn(w);
}

}  // namespace poecal::pipeline
