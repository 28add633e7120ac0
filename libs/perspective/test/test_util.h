// Helpers of the perspective tests: scenes from YAML text or data/scenes.
#pragma once

#include <string>

#include "manava/world/scene_loader.h"

namespace manava::perspective::test {

inline world::Scene sceneFromText(const std::string& yaml) {
  return world::parseScene(yaml, "test.yaml", world::defaultScenePath().parent_path());
}
inline world::Scene dataScene(const std::string& file) {
  return world::loadScene(world::defaultScenePath().parent_path() / file);
}

}  // namespace manava::perspective::test
