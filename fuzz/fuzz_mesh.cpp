// A mesh file through the scene loader: the first byte picks the format ('o' OBJ, 's' STL, 'p' PLY,
// 'f' OFF, others by their value), the rest is the file; the scene places it, scaled, in the
// default workspace.
#include "fuzz_common.h"
#include "manava/world/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kExt[] = {"obj", "stl", "ply", "off"};
  const char* ext = kExt[data[0] % 4];
  if (data[0] == 'o') ext = "obj";
  if (data[0] == 's') ext = "stl";
  if (data[0] == 'p') ext = "ply";
  if (data[0] == 'f') ext = "off";
  const std::string name = std::string("mesh.") + ext;
  manava::fuzz::writeScratch(name, std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  const std::string scene = "name: fuzz\nobjects:\n  - {id: m, type: object, shape: {mesh: {file: " + name +
                            ", scale: 0.5}}, pose: {xyz: [0, 0, 0.5]}}\n";
  manava::fuzz::expectOnlyInputErrors(
      [&] { manava::world::parseScene(scene, "fuzz.yaml", manava::fuzz::scratchDir()); });
  return 0;
}
