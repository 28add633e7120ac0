// Parameter validation and map growth (thesis §5.2.4.1).
#include <cmath>

#include "manava/perspective/map_algebra.h"
#include "manava/perspective/perspective_params.h"

namespace manava::perspective {

std::vector<std::string> PerspectiveParams::validate() const { return params::validate(*this); }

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
