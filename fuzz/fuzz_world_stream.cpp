// World-state streams (JSON Lines), parsed and applied to the bundled default scene.
#include "fuzz_common.h"
#include "manava/world/scene_loader.h"
#include "manava/world/world_stream.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const manava::world::Scene base = manava::world::loadScene(manava::world::defaultScenePath());
  const std::string text(reinterpret_cast<const char*>(data), size);
  manava::fuzz::expectOnlyInputErrors([&] {
    manava::world::Scene scene = base;
    for (const auto& frame : manava::world::parseWorldStream(text, "fuzz.jsonl"))
      manava::world::applyFrame(scene, frame, "fuzz.jsonl");
  });
  return 0;
}
