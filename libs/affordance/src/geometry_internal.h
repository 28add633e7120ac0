// Helpers shared by the affordance sources (not public API).
#pragma once

#include <vector>

#include "manava/affordance/hand_model.h"

namespace manava::affordance {

/// Whether any box of `a` (placed at X_OA · X_GB) touches any box of `b` (at X_OB · X_GB) — FCL.
bool boxesOverlap(const std::vector<HandBox>& a, const Pose& X_OA, const std::vector<HandBox>& b, const Pose& X_OB);

}  // namespace manava::affordance
