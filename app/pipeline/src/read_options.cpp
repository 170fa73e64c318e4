#include "poecal/pipeline/read_options.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/measurement_csv.hpp"

namespace poecal::pipeline {

ReadOptions read_options_for(ReadOptions options, const Model& model) {
  options.joint_types.clear();
  for (const Joint& j : model.joints) options.joint_types.push_back(j.type);
  return options;
}

Eigen::MatrixXd read_model_joints(const std::string& path, const ReadOptions& options, const Model& model,
                                  const Log& log) {
  ReadNotes notes;
  Eigen::MatrixXd q = read_joints(path, read_options_for(options, model), &notes);
  warn_all(notes, log);
  if (q.rows() != model.dof())
    throw_input_error(path, notes.header_line, "", "header: expected {} joint columns q1..q{} for robot '{}', found {}",
                      model.dof(), model.dof(), model.name, q.rows());
  return q;
}

void warn_all(const ReadNotes& notes, const Log& log) {
  for (const std::string& w : notes.warnings) log.warn(w);
}

}  // namespace poecal::pipeline
