// Closed-loop runs of an attention behaviour (S16 and the share / focus variants): each frame the
// behaviour says where the robot should look, the robot's neck turns there at a bounded speed,
// the person's head and arm follow a script or a simple cooperative rule, and the situation
// assessor turns the new poses into facts, which the behaviour reads on the next frame.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "manava/situation/attention_behaviour.h"

namespace manava::situation {

struct AttentionRunOptions {
  double seconds = 12.0;
  double hz = 10.0;
  double head_speed_deg = 90.0;  ///< neck speed of both agents, deg/s [INTERP]
  /// Cooperative person: looks back at the robot once the robot looks at them, then follows the
  /// robot's gaze to what it looks at (joint attention). Ignored when `human_looks` is given.
  bool responsive = true;
  /// Scripted gaze of the person: from each time on, look at that entity ("" = keep the head still).
  std::vector<std::pair<double, std::string>> human_looks;
  /// Scripted joints of the person (degrees), linear between keys, held after the last.
  std::vector<std::pair<double, std::map<std::string, double>>> human_joints;
};

/// One frame of a run: where the behaviour asked to look, what each agent was found looking at
/// (the robot's isLookingAt facts), and both eye frames for independent geometric checks.
struct AttentionFrame {
  double t = 0.0;
  GazeCommand command;
  std::string robot_looks_at, human_looks_at;
  Pose robot_eye = Pose::Identity(), human_eye = Pose::Identity();
};

struct AttentionRun {
  std::vector<AttentionFrame> frames;
  std::vector<std::pair<double, std::string>> history;  ///< the behaviour's phase changes
  std::optional<Outcome> outcome;
};

/// Runs `request` on a scene (YAML text); the assessor runs without a perspective engine (looking
/// and hand facts need only geometry).
AttentionRun runAttention(const std::string& scene_yaml, const AttentionRequest& request,
                          const AttentionRunOptions& options = {});

/// S16 (thesis Fig 5.19): HRP2 and a person face to face across a table, a toy dinosaur on the
/// table to one side and a book in front of the person, who looks at the book; the robot's head
/// starts turned away (40° to its right).
std::string s16SceneYaml();

}  // namespace manava::situation
