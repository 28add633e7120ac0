// Thresholds and windows of situation assessment, with their sources (spec ch04-05 §2.8–2.10,
// ambiguities 23–28; original_code_parameters.md §13). One field list per struct (core params.h)
// drives the strict reader of data/situation/*.yaml, the JSON echo and the range checks.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "manava/core/math.h"
#include "manava/core/params.h"

namespace manava::situation {

/// Change thresholds of one tracked quantity (A21): a frame-to-frame change of the smoothed value
/// beyond `threshold` counts as a change. Angles are radians here, degrees in files.
struct MotionThresholds {
  double whole_body_position = 0.01;             ///< m per axis (original code, §13.2)
  double whole_body_orientation = deg2rad(1.0);  ///< rad (1°)
  double torso_orientation = deg2rad(1.0);       ///< rad (1°)
  double head_orientation = deg2rad(0.2);        ///< rad (0.2°)
  double hand_position = 0.005;                  ///< m per axis (5 mm)
  double object_position = 0.01;                 ///< m per axis (the "moved" trigger, §3)
  double object_orientation = deg2rad(1.0);      ///< rad (1°)

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("whole_body_position", p.whole_body_position, params::between(0, 1));
    v("whole_body_orientation_deg", p.whole_body_orientation, params::degrees(params::between(0, 90)));
    v("torso_orientation_deg", p.torso_orientation, params::degrees(params::between(0, 90)));
    v("head_orientation_deg", p.head_orientation, params::degrees(params::between(0, 90)));
    v("hand_position", p.hand_position, params::between(0, 1));
    v("object_position", p.object_position, params::between(0, 1));
    v("object_orientation_deg", p.object_orientation, params::degrees(params::between(0, 90)));
  }
};

struct MotionParams {
  double t2 = 1.0;  ///< s of continuous non-change before NOT_MOVING (assurance window, §13.2: 1000 ms)
  double t3 = 1.0;  ///< s of continuous change before MOVING/TURNING (§13.2: 1000 ms)
  /// Frames averaged before the change test (noise filter): with n frames, a ±a jitter moves the
  /// mean by at most 2a/n between frames, so n = 3 keeps ±5 mm under the 5 mm hand threshold.
  int smoothing_frames = 3;
  MotionThresholds thresholds;

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("t2", p.t2, params::between(0, 60));
    v("t3", p.t3, params::between(0, 60));
    v("smoothing_frames", p.smoothing_frames, params::between(1, 50));
    v("thresholds", p.thresholds);
  }
};

struct ObjectStateParams {
  double on_gap = 0.03;             ///< m: first collision moving down within this → lying on (MA: lowered 3 cm)
  double inside_tolerance = 0.005;  ///< m: hull vertices may stick out this much and still count as inside
  int sweep_samples = 5;            ///< vertical sweep rays per axis over the object's footprint
  double floor_height = 0.0;        ///< m: the floor (not an entity) supports what rests on it
  /// isNextTo (SPARK): z-ranges overlap and 2D centre distance < factor × the larger xy extent.
  double next_to_factor = 1.0;

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("on_gap", p.on_gap, params::between(0, 0.5));
    v("inside_tolerance", p.inside_tolerance, params::between(0, 0.1));
    v("sweep_samples", p.sweep_samples, params::between(1, 32));
    v("floor_height", p.floor_height, params::between(-10, 10));
    v("next_to_factor", p.next_to_factor, params::between(0, 10));
  }
};

/// Agent-relative directions (SPARK); angles stay in degrees here as in files.
struct DirectionParams {
  double front_deg = 67.5;                           ///< |azimuth| below → isInFrontOf (SPARK)
  double behind_deg = 112.5;                         ///< |azimuth| above → isBehind
  double side_min_deg = 22.5, side_max_deg = 157.5;  ///< isLeftOf / isRightOf band
  double near_distance = 1.0;                        ///< m: isNear below (agent base to object centre, xy)
  double far_distance = 5.0;                         ///< m: isFar above (SPARK far > 5 m)

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("front_deg", p.front_deg, params::between(0, 180));
    v("behind_deg", p.behind_deg, params::between(0, 180));
    v("side_min_deg", p.side_min_deg, params::between(0, 180));
    v("side_max_deg", p.side_max_deg, params::between(0, 180));
    v("near_distance", p.near_distance, params::between(0, 100));
    v("far_distance", p.far_distance, params::between(0, 1000));
  }
};

/// Hall's proxemic zones, m between bases: below `intimate` is intimate, and so on.
struct ProxemicZones {
  double intimate = 0.45, personal = 1.2, social = 3.6;

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("intimate", p.intimate, params::between(0, 100));
    v("personal", p.personal, params::between(0, 100));
    v("social", p.social, params::between(0, 100));
  }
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
  ProxemicZones proxemics;

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("hand_contact_distance", p.hand_contact_distance, params::between(0, 0.2));
    v("sitting_fraction", p.sitting_fraction, params::fraction());
    v("rest_arm_angle_deg", p.rest_arm_angle_deg, params::between(0, 90));
    v("rest_arm_stretch", p.rest_arm_stretch, params::fraction());
    v("attention_foa_deg", p.attention_foa_deg, params::between(0.1, 180));
    v("attention_range", p.attention_range, params::between(0, 100));
    v("pointing_tolerance_deg", p.pointing_tolerance_deg, params::between(0.1, 90));
    v("pointing_stretch", p.pointing_stretch, params::fraction());
    v("proxemics", p.proxemics);
  }
};

/// Theory of mind: what each agent's beliefs copy and how they learn.
struct BeliefParams {
  /// Predicates copied into each agent's beliefs when it perceives the subject; location facts.
  std::vector<std::string> predicates = {"isOn", "isIn", "isInHandOf", "isFloating"};
  /// Drop an agent's location beliefs about an object when it sees the place where it last
  /// perceived the object and the object is not there (issue 11, "learning from absence").
  bool learn_from_absence = true;
  /// The place counts as seen when at least this fraction of the grid cells of the object's last
  /// perceived box are in the agent's No_Effort see map [INTERP: half the place].
  double absence_view_fraction = 0.5;

  /// The scalar fields; `predicates` is a list, which the params facility has no type for, so the
  /// reader and the JSON echo in situation_params.cpp handle it.
  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("learn_from_absence", p.learn_from_absence);
    v("absence_view_fraction", p.absence_view_fraction, params::range(0, 1, true, false));
  }
};

struct SituationParams {
  MotionParams motion;
  ObjectStateParams objects;
  DirectionParams directions;
  AgentStateParams agents;
  BeliefParams beliefs;
  /// Detectors to run, by registered name, in this order (empty = every registered one).
  std::vector<std::string> detectors;

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("motion", p.motion);
    v("objects", p.objects);
    v("directions", p.directions);
    v("agents", p.agents);
    v("beliefs", p.beliefs);
  }
  /// Every field range (params::validate) plus the relations between fields and the detector
  /// names: one "key: expected …, got …" line each; empty when valid.
  std::vector<std::string> validate() const;
};

/// Reads a params file over the defaults: every key optional; unknown keys, out-of-range values
/// and unknown detectors are InputErrors naming file, line and key.
SituationParams loadSituationParams(const std::filesystem::path& file);
/// data/situation/situation.yaml.
const SituationParams& defaultSituationParams();
/// Every parameter under its file key, in file units (read back as YAML it gives the same params).
nlohmann::json situationParamsJson(const SituationParams& p);

}  // namespace manava::situation
