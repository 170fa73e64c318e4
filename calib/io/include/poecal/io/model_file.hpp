// JSON model files (docs/model-files.md): `convention: dh | mdh | poe`.
#pragma once

#include "poecal/core/model.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace poecal {

/// The "schema" of a model file; files without one are read as this version.
inline constexpr std::string_view kModelSchema = "poecal.model/1";

/// Reads a model file. Every defect is an InputError naming the file and the
/// JSON path of the field ("robot.json: joints[2].axis: ...").
Model load_model_file(const std::string& path);
Model parse_model_json(std::string_view text, const std::string& source);

/// The model as a JSON model file: the DH table it was made from when it has
/// one, else its POE description. `parse_model_json` reads it back exactly.
std::string model_to_json(const Model& model);

/// The model with each mesh path that is relative to the working directory
/// made relative to the folder of `file`, where a model file written there
/// reads it from (load_model_file): write models through this.
Model with_meshes_relative_to(Model model, const std::filesystem::path& file);

/// A built-in robot name or a model file path.
Model load_robot(const std::string& name_or_path);

}  // namespace poecal
