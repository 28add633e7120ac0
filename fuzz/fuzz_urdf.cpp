// A URDF and its semantic YAML (eye, fov, arms, postures), separated by a line "---SEMANTICS---".
#include "fuzz_common.h"
#include "manava/world/robot_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Named parts, not a structured binding: clang 14 cannot capture those in lambdas.
  const auto parts =
      manava::fuzz::splitInput(std::string(reinterpret_cast<const char*>(data), size), "\n---SEMANTICS---\n");
  const std::string& urdf = parts.first;
  const std::string& yaml = parts.second;
  manava::fuzz::expectOnlyInputErrors(
      [&] { manava::world::parseRobotModel(urdf, yaml, "fuzz.urdf", manava::fuzz::scratchDir()); });
  return 0;
}
