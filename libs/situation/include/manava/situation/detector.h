// Detectors: one per family of facts, registered by name (docs/ARCHITECTURE.md "Where to add a
// fact"). Each frame a detector recomputes the fact groups whose inputs changed and hands them to
// the writer, which diffs them against the store.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "manava/situation/fact_store.h"
#include "manava/situation/situation_params.h"
#include "manava/world/scene.h"

namespace manava::perspective {
class PerspectiveEngine;
}

namespace manava::situation {

class SceneGeometry;

/// What a detector may read in one frame.
struct FrameContext {
  const world::Scene& scene;
  const perspective::PerspectiveEngine* engine;  ///< null when run without perspective
  const SituationParams& params;
  const SceneGeometry& geometry;
  const FactStore& facts;  ///< ground truth so far (detectors earlier in the order already ran)
  double t = 0.0;
  bool full = false;                 ///< first frame or from-scratch mode: recompute everything
  const std::vector<char>& changed;  ///< per entity: moved this frame (revision changed)
  bool perspective_updated = false;  ///< the engine's results may differ from the last frame
  bool anyChanged() const;
  bool isChanged(EntityId e) const { return full || changed[e.value()] != 0; }
};

/// Replaces robot-owned fact groups; counts what it recomputed (for the incrementality tests).
class FactWriter {
 public:
  FactWriter(FactStore& store, double t) : store_(store), t_(t) {}
  void replace(const std::string& predicate, const std::string& subject, const std::vector<Assertion>& facts) {
    ++groups_;
    changes_ += store_.replaceGroup(kRobotOwner, predicate, subject, facts, t_);
  }
  void event(Event e) { store_.addEvent(std::move(e)); }
  int groups() const { return groups_; }
  int changes() const { return changes_; }

 private:
  FactStore& store_;
  double t_;
  int groups_ = 0, changes_ = 0;
};

class Detector {
 public:
  virtual ~Detector() = default;
  /// Predicates this detector owns (docs/facts.md lists the rule of each).
  virtual std::vector<std::string> predicates() const = 0;
  virtual void run(const FrameContext& ctx, FactWriter& out) = 0;
};

struct DetectorSpec {
  std::string name;
  int order = 100;  ///< run order: object states (10) before hands (30) before beliefs' inputs
  std::function<std::unique_ptr<Detector>()> make;
};

/// Every registered detector in run order.
const std::vector<DetectorSpec>& detectorRegistry();
const DetectorSpec* findDetector(const std::string& name);
std::string detectorNames();  ///< "objectStates, motion, …" for messages

}  // namespace manava::situation
