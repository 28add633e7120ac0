// World-state streams: JSON Lines of timestamped entity poses and joint states, to replay a
// changing scene. One frame per line (docs/scene-format.md, "World-state streams"):
//   {"t": 0.4, "poses": {"box": {"xyz": [0.1, 0.2, 0.8], "rpy": [0, 0, 90]}},
//    "joints": {"human1": {"neck_pan": 30}}}
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "manava/core/math.h"
#include "manava/world/scene.h"

namespace manava::world {

/// One frame: new poses for some entities (agents: their base) and joint values for some agents.
/// Joint values are in SI (radians, metres) here; the file uses degrees for revolute joints.
struct WorldFrame {
  double t = 0.0;
  int line = 0;  ///< line in the stream file, for messages
  std::map<std::string, Pose> poses;
  std::map<std::string, std::map<std::string, double>> joints;
};

/// Parses a stream; times must be finite and not decrease, every number finite. @throws InputError (file, line, key) on
/// bad lines.
std::vector<WorldFrame> parseWorldStream(const std::string& text, const std::string& name);
std::vector<WorldFrame> loadWorldStream(const std::filesystem::path& file);

/// Checks every frame against the scene without changing it (entity, agent and joint names), so a
/// replay can refuse a bad stream before it prints anything. @throws InputError (file, line, key).
void validateWorldStream(const Scene& scene, const std::vector<WorldFrame>& frames, const std::string& stream_name);

/// Applies a frame to `scene`, returning the entities that changed (in id order).
/// @throws InputError when the frame names an unknown entity or joint.
std::vector<EntityId> applyFrame(Scene& scene, const WorldFrame& frame, const std::string& stream_name);

/// One stream line for the scene's current state of `entities` (all when empty), at time t.
std::string frameLine(const Scene& scene, double t, const std::vector<EntityId>& entities = {});

}  // namespace manava::world
