// The effort hierarchy of Mightability Analysis (thesis §4.4, Fig. 4.5(a)) and the catalogue of
// virtual states (Fig. 4.7), both loaded as data from data/perspective/efforts.yaml.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "manava/core/error.h"

namespace manava::perspective {

/// The two abilities of visuo-spatial perspective taking (§4.3).
enum class Ability : std::uint8_t { kSee = 0, kReach = 1 };
const char* abilityName(Ability a);

/// Effort levels 0..5 in the order of Fig. 4.5(a); the names differ per ability (Head / Arm …).
enum class Effort : std::uint8_t {
  kNone = 0,            ///< No_Effort
  kLimb = 1,            ///< Head (see) / Arm (reach)
  kLimbTorso = 2,       ///< Head_Torso / Arm_Torso
  kWholeBody = 3,       ///< Whole_Body (posture change, e.g. stand up)
  kDisplacement = 4,    ///< Displacement (move to another place; computed on demand)
  kNoPossibleKnown = 5  ///< No_Possible_Known
};
inline constexpr int kEffortLevels = 6;
/// The maintained levels are 0..3 (§4.5.1.1: maps are kept up to Whole_Body).
inline constexpr int kMapLevels = 4;

/// How a virtual state moves the head.
/// kUp tilts the head up to the neck-tilt limit, looking straight ahead (Eq. 4.5 Tilt_Head).
enum class HeadAction : std::uint8_t { kCurrent, kStraight, kLeft, kRight, kUp };
/// How a virtual state turns the torso (until collision or the waist-yaw limit).
enum class TorsoTurn : std::uint8_t { kCurrent, kLeft, kRight };

/// One entry of the virtual-state catalogue: a Fig. 4.7 code and how to build it.
struct StateSpec {
  std::string code;  ///< "C", "T_H_L", "S_T_T_L_L" …
  Ability ability = Ability::kSee;
  Effort level = Effort::kNone;
  std::vector<std::string> actions;  ///< enabling actions in order, e.g. {"stand_up", "lean_forward"}
  bool standing = false;             ///< virtually stand up first (agents that can stand)
  HeadAction head = HeadAction::kCurrent;
  TorsoTurn torso = TorsoTurn::kCurrent;
  bool lean = false;  ///< lean forward in steps until upper-torso collision or limit
};

/// The hierarchy: level names per ability and the state catalogue.
struct EffortHierarchy {
  std::array<std::array<std::string, kEffortLevels>, 2> names;  ///< [ability][level]
  std::vector<StateSpec> states;

  const std::string& name(Ability a, Effort e) const { return names[static_cast<int>(a)][static_cast<int>(e)]; }
  /// Level of a JSON spelling for `a`. @returns false when `text` is not one of the names.
  bool parse(Ability a, const std::string& text, Effort& out) const;
};

/// Loads a hierarchy file. @throws InputError (file, line, key, expected, got) for bad content.
EffortHierarchy loadEffortHierarchy(const std::filesystem::path& file);
/// data/perspective/efforts.yaml, loaded once and cached.
const EffortHierarchy& defaultEffortHierarchy();

/// Per-agent caps: the highest effort the agent is willing to put (scene `max_effort`).
struct EffortCapLevels {
  Effort see = Effort::kDisplacement;
  Effort reach = Effort::kDisplacement;
  Effort of(Ability a) const { return a == Ability::kSee ? see : reach; }
};

/// Parses the raw scene strings (empty = no cap, i.e. Displacement).
/// @throws InputError at `where` with key `<agent>.max_effort.see|reach` for an unknown name.
EffortCapLevels parseEffortCaps(const EffortHierarchy& h, const std::string& agent, const std::string& see,
                                const std::string& reach, const SourceLocation& where);

}  // namespace manava::perspective
