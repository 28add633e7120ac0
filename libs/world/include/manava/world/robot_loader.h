// Robots from text rather than files: a URDF and its semantic YAML, uncached (fuzzing, tests,
// generated robots). loadRobotModel (agent_model.h) is the file-based, cached entry point.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "manava/world/agent_model.h"

namespace manava::world {

/// A robot from URDF text and its semantic YAML text; `urdf_source` names the URDF in messages
/// and meshes resolve under `mesh_base`. @throws InputError like loadRobotModel.
std::shared_ptr<const AgentModel> parseRobotModel(const std::string& urdf_xml, const std::string& semantic_yaml,
                                                  const std::string& urdf_source,
                                                  const std::filesystem::path& mesh_base);

}  // namespace manava::world
