// Parameter validation and map growth (thesis §5.2.4.1).
#include <cmath>

#include "manava/perspective/map_algebra.h"
#include "manava/perspective/perspective_params.h"

namespace manava::perspective {

std::vector<std::string> PerspectiveParams::validate() const {
  std::vector<std::string> bad;
  const auto pos = [&](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v)) bad.push_back(std::string(name) + " must be > 0");
  };
  pos(max_view_distance, "max_view_distance");
  pos(lean_step_rad, "lean_step_rad");
  pos(turn_step_rad, "turn_step_rad");
  pos(reach_scale, "reach_scale");
  pos(displacement_step, "displacement_step");
  pos(floor_cell, "floor_cell");
  pos(grid.sample_fraction, "grid.sample_fraction");
  if (!(see_light_threshold > 0 && see_light_threshold <= 1)) bad.push_back("see_light_threshold must be in (0, 1]");
  if (grid.sample_fraction > 1.0) bad.push_back("grid.sample_fraction must be <= 1 (thin objects would be lost)");
  return bad;
}

Bitset growBySphere(const Bitset& m, const WorkspaceGrid& g, double radius) {
  const int r = static_cast<int>(std::floor(radius / g.cell()));
  const auto d = g.dims();
  Bitset out = m;
  std::vector<std::array<int, 3>> offs;
  for (int z = -r; z <= r; ++z)
    for (int y = -r; y <= r; ++y)
      for (int x = -r; x <= r; ++x)
        if ((x * x + y * y + z * z) * g.cell() * g.cell() <= radius * radius + 1e-12) offs.push_back({x, y, z});
  m.forEach([&](std::size_t c) {
    const auto ijk = g.coords(c);
    for (const auto& o : offs) {
      const int x = ijk[0] + o[0], y = ijk[1] + o[1], z = ijk[2] + o[2];
      if (x >= 0 && y >= 0 && z >= 0 && x < d[0] && y < d[1] && z < d[2]) out.set(g.index(x, y, z));
    }
  });
  return out;
}

}  // namespace manava::perspective
