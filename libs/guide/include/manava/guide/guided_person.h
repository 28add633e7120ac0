// The simulated guided person (spec ch06 §12, §14 guide scenarios): scripted and stochastic
// behaviours relative to the robot — follows, accompanies beside, switches side, speeds up /
// slows, stops, leaves toward another place, rejoins from behind, disappears behind a corner,
// leaves for good — as a navigation::PersonBehaviour. Places to go are chosen on the map at the
// moment of leaving (a point of interest to the side, a spot hidden from the robot, a far exit),
// so the behaviours work on any map. Deterministic for a seed.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "manava/core/random.h"
#include "manava/navigation/grid_search.h"
#include "manava/navigation/simulator.h"

namespace manava::guide {

/// One phase of a behaviour program.
struct PersonPhase {
  enum class Mode {
    kKeepOffset,  ///< walk to keep `offset` in the robot's frame (x ahead, y left), blended in over blend_s
    kGoto,        ///< walk (A* on the true map) to a place chosen when the phase starts
    kDwell,       ///< stand still
    kExit,        ///< leave the scene for good (becomes inactive)
  } mode = Mode::kKeepOffset;
  enum class Place { kPointOfInterest, kHidden, kFar } place = Place::kPointOfInterest;
  std::string name;
  Vec2 offset = Vec2(-1.3, 0.0);
  double blend_s = 0.0;
  double duration_s = 1e9;  ///< kGoto ends on arrival
  double speed_mps = 1.3;   ///< speed cap
  bool committed = true;    ///< ground truth: still committed to the guiding (for metrics)
};

/// Ground-truth timeline entry.
struct PhaseRecord {
  double t_s = 0.0;
  std::string name;
  bool committed = true;
  Vec2 target_M = Vec2::Zero();  ///< kGoto: the chosen place
};

/// The scripted behaviour names, in the benchmark's order.
const std::vector<std::string>& behaviourNames();
/// Whether a behaviour contains a leave-taking (leave, disappear, leave_for_good, random may).
bool isLeaveTaking(const std::string& name);

class GuidedPerson : public navigation::PersonBehaviour {
 public:
  /// `name` is one of behaviourNames(); `stochastic` draws durations, offsets and speeds from
  /// `seed` (the scripted values otherwise). @throws InputError for an unknown name.
  GuidedPerson(const std::string& name, std::uint64_t seed, bool stochastic);
  /// A custom program (tests).
  GuidedPerson(std::vector<PersonPhase> program, std::uint64_t seed);

  void step(const navigation::WorldView& view, navigation::PersonState& self, Rng& rng) override;
  bool active(double t_s) const override;

  /// Where the person starts for a robot at `robot` heading `theta` (behind it, or ahead for
  /// rejoin_behind).
  navigation::PersonState initialState(const Vec2& robot_M, double theta_rad) const;

  const std::vector<PhaseRecord>& timeline() const { return timeline_; }
  const std::string& name() const { return name_; }

 private:
  void startPhase(const navigation::WorldView& view, const navigation::PersonState& self);
  std::optional<Vec2> choosePlace(const navigation::WorldView& view, const navigation::PersonState& self,
                                  PersonPhase::Place place);
  bool walkPath(const navigation::WorldView& view, navigation::PersonState& self, double speed);
  void moveToward(const navigation::WorldView& view, navigation::PersonState& self, const Vec2& desired_v);
  /// Standing (< 0.2 m/s) in a keep-offset phase: turn toward the guide while it stands, else toward
  /// its direction of travel (0.15 rad per cycle).
  void faceGuideWhenStanding(const navigation::WorldView& view, navigation::PersonState& self) const;

  std::string name_;
  std::vector<PersonPhase> program_;
  Rng rng_;
  std::size_t phase_ = 0;
  bool started_ = false;
  double phase_start_ = 0.0;
  Vec2 blend_from_ = Vec2(-1.3, 0.0);
  Vec2 current_offset_ = Vec2(-1.3, 0.0);
  std::vector<Vec2> path_;
  std::size_t path_next_ = 0;
  double exit_at_ = 1e18;
  bool start_ahead_ = false;
  std::vector<PhaseRecord> timeline_;
  std::unique_ptr<navigation::GridSearch> search_;
};

}  // namespace manava::guide
