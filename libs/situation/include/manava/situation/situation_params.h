// Thresholds and windows of situation assessment, with their sources (spec ch04-05 §2.8–2.10,
// ambiguities 23–28; original_code_parameters.md §13). Read strictly from data/situation/*.yaml.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace manava::situation {

/// Change thresholds of one tracked quantity (A21): a frame-to-frame change of the smoothed value
/// beyond `threshold` counts as a change.
struct MotionThresholds {
  double whole_body_position = 0.01;       ///< m per axis (original code, §13.2)
  double whole_body_orientation = 0.0175;  ///< rad (1°)
  double torso_orientation = 0.0175;       ///< rad (1°)
  double head_orientation = 0.0035;        ///< rad (0.2°)
  double hand_position = 0.005;            ///< m per axis (5 mm)
  double object_position = 0.01;           ///< m per axis (the "moved" trigger, §3)
  double object_orientation = 0.0175;      ///< rad (1°)
};

struct MotionParams {
  double t2 = 1.0;  ///< s of continuous non-change before NOT_MOVING (assurance window, §13.2: 1000 ms)
  double t3 = 1.0;  ///< s of continuous change before MOVING/TURNING (§13.2: 1000 ms)
  /// Frames averaged before the change test (noise filter): with n frames, a ±a jitter moves the
  /// mean by at most 2a/n between frames, so n = 3 keeps ±5 mm under the 5 mm hand threshold.
  int smoothing_frames = 3;
  MotionThresholds thresholds;
};

struct ObjectStateParams {
  double on_gap = 0.03;             ///< m: first collision moving down within this → lying on (MA: lowered 3 cm)
  double inside_tolerance = 0.005;  ///< m: hull vertices may stick out this much and still count as inside
  int sweep_samples = 5;            ///< vertical sweep rays per axis over the object's footprint
  double floor_height = 0.0;        ///< m: the floor (not an entity) supports what rests on it
  /// isNextTo (SPARK): z-ranges overlap and 2D centre distance < factor × the larger xy extent.
  double next_to_factor = 1.0;
};

struct DirectionParams {
  double front_deg = 67.5;                           ///< |azimuth| below → isInFrontOf (SPARK)
  double behind_deg = 112.5;                         ///< |azimuth| above → isBehind
  double side_min_deg = 22.5, side_max_deg = 157.5;  ///< isLeftOf / isRightOf band
  double near_distance = 1.0;                        ///< m: isNear below (agent base to object centre, xy)
  double far_distance = 5.0;                         ///< m: isFar above (SPARK far > 5 m)
};

struct AgentStateParams {
  double hand_contact_distance = 0.02;  ///< m (§5.4.1, "~2 cm")
  /// Sitting iff every hip and knee joint that the model's sitting posture bends is bent at least
  /// this fraction of its sitting value (0.5 of 90° = the original code's 45° knee test).
  double sitting_fraction = 0.5;
  double rest_arm_angle_deg = 25.0;      ///< shoulder→hand within this of the torso's −z → arm straight down
  double rest_arm_stretch = 0.9;         ///< and at least this fraction of the arm's stretched length
  double attention_foa_deg = 20.0;       ///< focus-of-attention cone, horizontal (human, 2012 code); vertical 0.75×
  double attention_range = 4.0;          ///< m
  double pointing_tolerance_deg = 20.0;  ///< original code, all agents
  double pointing_stretch = 0.9;         ///< the arm must be this stretched to point
  double intimate = 0.45, personal = 1.2, social = 3.6;  ///< proxemic zones (Hall), m between bases
};

struct SituationParams {
  MotionParams motion;
  ObjectStateParams objects;
  DirectionParams directions;
  AgentStateParams agents;
  /// Predicates copied into each agent's beliefs (theory of mind); location facts by default.
  std::vector<std::string> belief_predicates = {"isOn", "isIn", "isInHandOf", "isFloating"};
  /// Detectors to run, by registered name, in this order (empty = every registered one).
  std::vector<std::string> detectors;
};

/// Reads a params file; every key optional, unknown keys and out-of-range values are InputErrors.
SituationParams loadSituationParams(const std::filesystem::path& file);
/// data/situation/situation.yaml.
const SituationParams& defaultSituationParams();

}  // namespace manava::situation
