// Scene YAML through the strict loader (file paths inside resolve under data/, so built-in robots
// and bundled meshes can be reached).
#include "fuzz_common.h"
#include "manava/core/file_io.h"
#include "manava/world/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  manava::fuzz::expectOnlyInputErrors(
      [&] { manava::world::parseScene(text, "fuzz.yaml", manava::dataDir() / "scenes"); });
  return 0;
}
