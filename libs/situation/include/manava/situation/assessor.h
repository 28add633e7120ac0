// Situation assessment over time: a scene (optionally replayed from a world-state stream), the
// perspective engine kept up to date incrementally, the registered detectors, and each agent's own
// beliefs (theory of mind) with their divergences from the robot's facts.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "manava/situation/detector.h"
#include "manava/situation/fact_store.h"
#include "manava/situation/situation_params.h"
#include "manava/world/scene.h"
#include "manava/world/world_stream.h"

namespace manava::perspective {
class PerspectiveEngine;
}

namespace manava::situation {

class SceneGeometry;

struct AssessorOptions {
  bool perspective = true;    ///< run a PerspectiveEngine (ability facts, beliefs from what agents see)
  bool from_scratch = false;  ///< reference mode: computeAll and every detector on every frame
};

/// What one frame cost and did.
struct FrameStats {
  double t = 0.0;
  int changed_entities = 0;
  int groups_recomputed = 0;  ///< fact groups the detectors recomputed
  int fact_changes = 0;
  double perspective_ms = 0.0, facts_ms = 0.0, total_ms = 0.0;  ///< wall clock
  double cpu_ms = 0.0;              ///< this thread's CPU time for the frame (what one dedicated core would take)
  double perspective_cpu_ms = 0.0;  ///< of cpu_ms: applying the frame and the perspective update
  double facts_cpu_ms = 0.0;        ///< of cpu_ms: the situation side (detectors, beliefs)
};

/// A false belief: what `agent` believes about `subject` (the belief predicates) differs from the
/// robot's facts. `fact` is the first believed fact; believed/actual list every fact of the subject.
struct Divergence {
  std::string agent, subject, fact;
  std::vector<std::string> believed, actual;
  double last_seen = 0.0;
};

class SituationAssessor {
 public:
  /// The scene must outlive the assessor; the assessor moves it as frames arrive.
  SituationAssessor(world::Scene& scene, const SituationParams& params = defaultSituationParams(),
                    AssessorOptions options = {});
  ~SituationAssessor();
  SituationAssessor(const SituationAssessor&) = delete;
  SituationAssessor& operator=(const SituationAssessor&) = delete;

  /// Facts of the scene as it is, at time t (called once, before any frame).
  FrameStats start(double t);
  /// Applies one frame (its time must not be before the last), then updates facts and beliefs.
  /// @throws InputError for unknown entities or joints (validate the stream first to avoid it).
  FrameStats step(const world::WorldFrame& frame, const std::string& stream_name);

  const FactStore& store() const { return store_; }
  const world::Scene& scene() const { return scene_; }
  const SituationParams& params() const { return params_; }
  const perspective::PerspectiveEngine* engine() const { return engine_.get(); }
  /// Agents that hold beliefs (every human).
  std::vector<std::string> believers() const;
  std::vector<Divergence> divergences() const;
  double time() const { return t_; }

 private:
  FrameStats assess(double t, bool full, const std::vector<char>& changed, bool perspective_updated);
  void updateBeliefs(double t);
  std::vector<std::string> perceivedBy(std::size_t agent) const;
  /// Does the agent see (No_Effort) at least absence_view_fraction of the cells of `box`?
  bool placeInView(std::size_t agent, const Aabb& box) const;

  world::Scene& scene_;
  SituationParams params_;
  AssessorOptions options_;
  std::unique_ptr<perspective::PerspectiveEngine> engine_;
  std::unique_ptr<SceneGeometry> geometry_;
  std::vector<std::pair<std::string, std::unique_ptr<Detector>>> detectors_;
  FactStore store_;
  std::vector<std::uint64_t> revisions_;
  std::vector<Eigen::VectorXd> last_q_;
  std::vector<Pose> last_base_;
  std::vector<std::vector<std::string>> touched_before_;  ///< per agent: what its hands touched last frame
  std::vector<std::vector<Aabb>> seen_box_;  ///< per agent, per entity: where it last perceived it (empty: nowhere)
  double t_ = 0.0;
  bool started_ = false;
};

}  // namespace manava::situation
