// Bounds on what one input may ask for (docs/cli.md, "Inputs"): sizes beyond them are typing or
// unit errors, and they keep every grid, sampler and parser's work bounded.
#pragma once

#include <cstddef>

namespace manava::world {

/// Largest coordinate (m) any scene geometry may have, in its own frame or placed in the world:
/// scenes are rooms, and a vertex or size beyond a kilometre is a unit or typing error.
inline constexpr double kMaxCoordinate_m = 1000.0;
/// Most triangles of one mesh file.
inline constexpr std::size_t kMaxMeshTriangles = 2'000'000;
/// Accepted workspace cell sizes (m): a millimetre to ten metres.
inline constexpr double kMinCell_m = 1e-3;
inline constexpr double kMaxCell_m = 10.0;
/// Most objects and agents of one scene file (each costs a grid layer and per-state maps).
inline constexpr std::size_t kMaxSceneObjects = 10'000;
inline constexpr std::size_t kMaxSceneAgents = 64;
/// Most links (and joints) of one URDF: humanoids have about a hundred.
inline constexpr std::size_t kMaxUrdfLinks = 5000;

}  // namespace manava::world
