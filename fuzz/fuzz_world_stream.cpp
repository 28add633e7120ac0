// World-state streams (JSON Lines), parsed and applied to the bundled default scene.
#include "fuzz_common.h"
#include "manava/world/scene_loader.h"
#include "manava/world/world_stream.h"

namespace {

/// The default scene, loaded once. Loading it costs seconds under ASan: it is done in
/// LLVMFuzzerInitialize so that it does not count against the first input's timeout (under load,
/// the empty input used to "time out" on this load alone).
const manava::world::Scene& baseScene() {
  static const manava::world::Scene base = manava::world::loadScene(manava::world::defaultScenePath());
  return base;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  baseScene();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  manava::fuzz::expectOnlyInputErrors([&] {
    manava::world::Scene scene = baseScene();
    for (const auto& frame : manava::world::parseWorldStream(text, "fuzz.jsonl"))
      manava::world::applyFrame(scene, frame, "fuzz.jsonl");
  });
  return 0;
}
