// Small scenes built in code for the world tests.
#pragma once

#include <string>

#include "manava/world/scene_loader.h"
#include "manava_build_paths.h"  // MANAVA_DATA_DIR and friends (generated)

namespace manava::world::testing {

/// Parses YAML text as a scene; failures throw InputError with "test.yaml" as the file.
inline Scene sceneFromText(const std::string& yaml) { return parseScene(yaml, "test.yaml", MANAVA_DATA_DIR "/scenes"); }

/// A 1 m cube at the origin, a 0.2 m sphere at x = 3, a 0.4 x 0.4 x 0.4 box at x = 1.5, a cylinder up high.
inline Scene rayScene() {
  return sceneFromText(R"(
name: rays
workspace: {min: [-2, -2, -1], max: [4, 2, 3], cell: 0.1}
objects:
  - {id: cube, type: furniture, shape: {box: [1, 1, 1]}, pose: {xyz: [0, 0, 0]}}
  - {id: small_box, type: object, shape: {box: [0.4, 0.4, 0.4]}, pose: {xyz: [1.5, 0, 0]}}
  - {id: ball, type: object, shape: {sphere: {radius: 0.2}}, pose: {xyz: [3, 0, 0]}}
  - {id: pole, type: object, shape: {cylinder: {radius: 0.1, height: 1.0}}, pose: {xyz: [0, 0, 2]}}
)");
}

}  // namespace manava::world::testing
