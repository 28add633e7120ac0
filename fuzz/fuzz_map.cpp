// A ROS map: its YAML and its PGM image, separated by a line "---PGM---"; the image part is
// written to map.pgm beside the YAML, which the seed corpus names in `image:`.
#include "fuzz_common.h"
#include "manava/navigation/grid_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Named parts, not a structured binding: clang 14 cannot capture those in lambdas.
  const auto parts = manava::fuzz::splitInput(std::string(reinterpret_cast<const char*>(data), size), "\n---PGM---\n");
  const std::string& yaml = parts.first;
  const std::string& pgm = parts.second;
  manava::fuzz::writeScratch("map.pgm", pgm);
  const auto path = manava::fuzz::writeScratch("map.yaml", yaml);
  manava::fuzz::expectOnlyInputErrors([&] { manava::navigation::loadRosMap(path); });
  manava::fuzz::expectOnlyInputErrors([&] { manava::navigation::parsePgm(pgm, "fuzz.pgm"); });
  return 0;
}
