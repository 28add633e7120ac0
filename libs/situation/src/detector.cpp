// The detector registry: the built-in detectors in run order. Adding a fact family is one line
// here plus its detector file (docs/ARCHITECTURE.md, "Where to add a fact").
#include "manava/situation/detector.h"

#include <algorithm>

#include "detectors/common.h"

namespace manava::situation {

bool FrameContext::anyChanged() const {
  return full || std::any_of(changed.begin(), changed.end(), [](char c) { return c != 0; });
}

const std::vector<DetectorSpec>& detectorRegistry() {
  static const std::vector<DetectorSpec> registry = [] {
    std::vector<DetectorSpec> r = {
        {"objectStates", 10, detail::makeObjectStates},          // isOn, isIn, isInHandOf, isFloating
        {"spatialRelations", 20, detail::makeSpatialRelations},  // isNextTo, isLeftOf … isFar
        {"motion", 25, detail::makeMotion},                      // hasMotionStatus, isMoving, events
        {"posture", 30, detail::makePosture},                    // hasPosture
        {"hands", 35, detail::makeHands},                        // hasHandMode, isHolding
        {"proxemics", 40, detail::makeProxemics},                // isInProxemicZoneOf
        {"attention", 45, detail::makeAttention},                // isLookingAt, isPointingAt
        {"abilities", 50, detail::makeAbilities},                // isVisibleBy, isReachableBy
    };
    std::stable_sort(r.begin(), r.end(),
                     [](const DetectorSpec& a, const DetectorSpec& b) { return a.order < b.order; });
    return r;
  }();
  return registry;
}

const DetectorSpec* findDetector(const std::string& name) {
  for (const DetectorSpec& d : detectorRegistry())
    if (d.name == name) return &d;
  return nullptr;
}

std::string detectorNames() {
  std::string s;
  for (const DetectorSpec& d : detectorRegistry()) s += (s.empty() ? "" : ", ") + d.name;
  return s;
}

}  // namespace manava::situation
