// Scene files (YAML, SI units, degrees): see docs/scene-format.md for every key.
#pragma once

#include <filesystem>
#include <string>

#include "manava/world/scene.h"

namespace manava::world {

/// Largest workspace grid accepted (cells); beyond it the grids of the perspective layer would not
/// fit comfortably in memory (one byte-sized label per cell per state, tens of states).
inline constexpr std::size_t kMaxWorkspaceCells = 32'000'000;

/// Loads a scene file. File paths inside (meshes, URDFs) are relative to the file's folder.
/// @throws InputError listing every problem found (file, line, key, expected, got).
Scene loadScene(const std::filesystem::path& file);

/// Parses scene YAML text; `name` stands for the file in messages.
Scene parseScene(const std::string& yaml_text, const std::string& name, const std::filesystem::path& base_dir);

/// The bundled default scene (two humans and a PR2 at a table), data/scenes/table-two-humans-pr2.yaml.
std::filesystem::path defaultScenePath();

}  // namespace manava::world
