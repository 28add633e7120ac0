// Helpers shared by the affordance sources (not public API).
#pragma once

#include <array>
#include <vector>

#include "manava/affordance/hand_model.h"

namespace manava::affordance {

/// Whether any box of `a` (placed at X_OA · X_GB) touches any box of `b` (at X_OB · X_GB) — FCL.
bool boxesOverlap(const std::vector<HandBox>& a, const Pose& X_OA, const std::vector<HandBox>& b, const Pose& X_OB);

}  // namespace manava::affordance

#include "manava/core/bitset.h"

namespace manava::affordance {

/// Every cell whose centre lies within `radius` (m) of the centre of a cell of `m` — the same set
/// as perspective::growBySphere — by an exact separable squared Euclidean distance transform
/// (Felzenszwalb & Huttenlocher 2012): O(cells), independent of the radius.
Bitset dilateBySphere(const Bitset& m, const std::array<int, 3>& dims, double cell, double radius);

}  // namespace manava::affordance
