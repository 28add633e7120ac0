// Facts of situation assessment (thesis §5.4, Eqs 3.13–3.24): who believes what about whom, since
// when. A fact is ⟨subject, predicate, target, part⟩ owned by a point of view (the robot's ground
// truth or one agent's belief) with a value, a confidence and the interval it held over.
#pragma once

#include <limits>
#include <string>
#include <variant>
#include <vector>

namespace manava::situation {

/// Owner of the robot's own (ground-truth) facts; every other owner is an agent's name.
inline constexpr const char* kRobotOwner = "robot";

/// bool, enum string ("lyingInside", "Head_Effort", "moving") or number.
using FactValue = std::variant<bool, std::string, double>;
std::string valueText(const FactValue& v);

/// What a fact is about. `target` is empty for unary facts (isFloating); `part` names a body part
/// or hand of the subject or target agent when the predicate needs one ("right_hand", "head").
struct FactKey {
  std::string owner = kRobotOwner;
  std::string subject;
  std::string predicate;
  std::string target;
  std::string part;
  auto operator<=>(const FactKey&) const = default;
  /// "isOn(grey_tape, table)", "hasMotionStatus(human1.head)".
  std::string text() const;
};

inline constexpr double kOpen = std::numeric_limits<double>::infinity();

/// One held (or formerly held) fact. `until` is kOpen while it still holds.
struct Fact {
  FactKey key;
  FactValue value = true;
  double confidence = 1.0;
  double since = 0.0;
  double until = kOpen;
  std::vector<std::string> details;  ///< e.g. enabling actions of an ability fact
  /// Beliefs only: the subject is out of the owner's perception; last_seen is when it was perceived.
  bool stale = false;
  double last_seen = 0.0;
  bool holds() const { return until == kOpen; }
  bool holdsAt(double t) const { return since <= t && t < until; }
};

/// A value change of one fact at time t (absent old or new = the fact appeared or disappeared).
struct Change {
  FactKey key;
  bool had_old = false, has_new = false;
  FactValue old_value, new_value;
  double t = 0.0;
};

/// Discrete happenings: an entity entering/leaving the workspace, an object or agent starting or
/// stopping to move.
struct Event {
  enum class Kind { kAppear, kDisappear, kStartMoving, kStopMoving };
  Kind kind = Kind::kAppear;
  std::string subject;
  std::string part;  ///< body part for agents ("whole_body"), empty for objects
  double t = 0.0;
};
const char* eventKindName(Event::Kind k);

/// A fact body as a detector states it; the store fills owner, since and until.
struct Assertion {
  Assertion() = default;
  Assertion(std::string subject_, std::string predicate_, std::string target_, std::string part_, FactValue value_,
            double confidence_ = 1.0, std::vector<std::string> details_ = {})
      : subject(std::move(subject_)),
        predicate(std::move(predicate_)),
        target(std::move(target_)),
        part(std::move(part_)),
        value(std::move(value_)),
        confidence(confidence_),
        details(std::move(details_)) {}
  std::string subject, predicate, target, part;
  FactValue value = true;
  double confidence = 1.0;
  std::vector<std::string> details;
};

}  // namespace manava::situation
