// Pedestrian tracks CSV (frame,time_s,ped_id,x_m,y_m).
#include "fuzz_common.h"
#include "manava/navigation/people.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = manava::fuzz::writeScratch("tracks.csv", std::string(reinterpret_cast<const char*>(data), size));
  manava::fuzz::expectOnlyInputErrors([&] { manava::navigation::loadTracksCsv(path); });
  return 0;
}
