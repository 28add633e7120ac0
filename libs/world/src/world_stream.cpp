// JSON Lines world-state streams (nlohmann::json).
#include "manava/world/world_stream.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "manava/core/file_io.h"

namespace manava::world {

namespace {
using nlohmann::json;

[[noreturn]] void bad(const std::string& file, int line, const std::string& key, const std::string& expected,
                      const std::string& got) {
  throw InputError(InputIssue{{file, line, 0}, key, expected, got});
}

Vec3 readVec3(const json& j, const std::string& file, int line, const std::string& key) {
  if (!j.is_array() || j.size() != 3) bad(file, line, key, "a list of 3 numbers", j.dump());
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    if (!j[i].is_number()) bad(file, line, key, "a list of 3 numbers", j.dump());
    v[i] = j[i].get<double>();
    if (!std::isfinite(v[i])) bad(file, line, key, "a list of 3 finite numbers", j.dump());
  }
  return v;
}

/// Dotted key path of the JSON object keys open at byte `pos` of a line ("poses.box.xyz"), so a
/// syntax error (NaN, a truncated line) still names where it happened.
std::string keyAt(const std::string& text, std::size_t pos) {
  std::vector<std::string> stack;
  for (std::size_t i = 0; i < text.size() && i < pos; ++i) {
    const char c = text[i];
    if (c == '{')
      stack.emplace_back();
    else if (c == '[')
      stack.emplace_back("[]");
    else if ((c == '}' || c == ']') && !stack.empty())
      stack.pop_back();
    else if (c == '"') {
      std::size_t e = i + 1;
      while (e < text.size() && text[e] != '"') e += text[e] == '\\' ? 2 : 1;
      std::size_t k = e + 1;
      while (k < text.size() && (text[k] == ' ' || text[k] == '\t')) ++k;
      if (k < text.size() && text[k] == ':' && !stack.empty() && stack.back() != "[]")
        stack.back() = text.substr(i + 1, e - i - 1);
      i = e;
    }
  }
  std::string key;
  for (const std::string& s : stack)
    if (!s.empty() && s != "[]") key += (key.empty() ? "" : ".") + s;
  return key;
}

bool isRevolute(const Joint& j) { return j.type == JointType::Revolute || j.type == JointType::Continuous; }
}  // namespace

std::vector<WorldFrame> parseWorldStream(const std::string& text, const std::string& name) {
  std::vector<WorldFrame> frames;
  std::istringstream in(text);
  std::string line_text;
  int line = 0;
  while (std::getline(in, line_text)) {
    ++line;
    if (line_text.find_first_not_of(" \t\r") == std::string::npos) continue;
    json j;
    try {
      j = json::parse(line_text);
    } catch (const json::parse_error& e) {
      // e.byte is 1-based and points past the offending character.
      const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
      const std::string near = line_text.substr(at > 8 ? at - 8 : 0, 16);
      bad(name, line, keyAt(line_text, at), "one JSON object per line (finite numbers, complete)",
          at >= line_text.size() ? "a line that ends early" : "'" + near + "'");
    } catch (const json::out_of_range& e) {  // a number beyond double range, e.g. 1e999
      const std::string what = e.what(), mark = "parsing '";
      const auto q = what.find(mark);
      const std::string token = q == std::string::npos
                                    ? ""
                                    : what.substr(q + mark.size(), what.find('\'', q + mark.size()) - q - mark.size());
      const auto at = token.empty() ? std::string::npos : line_text.find(token);
      bad(name, line, at == std::string::npos ? "" : keyAt(line_text, at), "a finite number",
          token.empty() ? what : "'" + token + "'");
    }
    if (!j.is_object()) bad(name, line, "", "a JSON object", j.dump());
    WorldFrame f;
    f.line = line;
    for (auto it = j.begin(); it != j.end(); ++it)
      if (it.key() != "t" && it.key() != "poses" && it.key() != "joints")
        bad(name, line, it.key(), "one of the keys t, poses, joints", "unknown key '" + it.key() + "'");
    if (!j.contains("t") || !j["t"].is_number()) bad(name, line, "t", "a time in seconds", j.value("t", json()).dump());
    f.t = j["t"].get<double>();
    if (!std::isfinite(f.t)) bad(name, line, "t", "a finite time in seconds", j["t"].dump());
    if (!frames.empty() && f.t < frames.back().t)
      bad(name, line, "t", "times that do not decrease (previous " + std::to_string(frames.back().t) + ")",
          std::to_string(f.t));
    if (j.contains("poses")) {
      if (!j["poses"].is_object()) bad(name, line, "poses", "a mapping of entity id to pose", j["poses"].dump());
      for (auto& [id, p] : j["poses"].items()) {
        const std::string key = "poses." + id;
        if (!p.is_object() || !p.contains("xyz")) bad(name, line, key, "an object with xyz (and rpy)", p.dump());
        const Vec3 xyz = readVec3(p["xyz"], name, line, key + ".xyz");
        const Vec3 rpy = p.contains("rpy") ? readVec3(p["rpy"], name, line, key + ".rpy") : Vec3::Zero();
        f.poses[id] = makePose(xyz, rpy * (kPi / 180.0));
      }
    }
    if (j.contains("joints")) {
      if (!j["joints"].is_object()) bad(name, line, "joints", "a mapping of agent id to joints", j["joints"].dump());
      for (auto& [id, js] : j["joints"].items()) {
        if (!js.is_object()) bad(name, line, "joints." + id, "a mapping of joint name to value", js.dump());
        for (auto& [jn, v] : js.items()) {
          if (!v.is_number() || !std::isfinite(v.get<double>()))
            bad(name, line, "joints." + id + "." + jn, "a finite number", v.dump());
          f.joints[id][jn] = v.get<double>();  // unit conversion needs the model: see applyFrame
        }
      }
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

std::vector<WorldFrame> loadWorldStream(const std::filesystem::path& file) {
  const std::string text = readTextFile(file);
  std::vector<WorldFrame> frames = parseWorldStream(text, file.string());
  // A stream file without frames is a mistake (the wrong file, /dev/null's copy), not a replay of
  // nothing: `facts` and `perspective --stream` used to report the scene as if it had played.
  if (frames.empty())
    bad(file.string(), 0, "", "a world-state stream of at least one frame (one JSON object per line)",
        text.empty() ? "an empty file" : "only blank lines");
  return frames;
}

void validateWorldStream(const Scene& scene, const std::vector<WorldFrame>& frames, const std::string& stream_name) {
  for (const WorldFrame& frame : frames) {
    for (const auto& [id, pose] : frame.poses)
      if (!scene.findEntity(id))
        bad(stream_name, frame.line, "poses." + id, "an entity of the scene", "unknown id '" + id + "'");
    for (const auto& [id, values] : frame.joints) {
      auto a = scene.findAgent(id);
      if (!a) bad(stream_name, frame.line, "joints." + id, "an agent of the scene", "unknown id '" + id + "'");
      const auto& kin = scene.agent(*a).model->kinematics;
      for (const auto& [jn, v] : values) {
        const int j = kin.jointIndex(jn);
        if (j < 0 || kin.joints[j].q_index < 0)
          bad(stream_name, frame.line, "joints." + id + "." + jn, "a movable joint of " + id, "'" + jn + "'");
      }
    }
  }
}

std::vector<EntityId> applyFrame(Scene& scene, const WorldFrame& frame, const std::string& stream_name) {
  std::vector<EntityId> changed;
  for (const auto& [id, pose] : frame.poses) {
    auto e = scene.findEntity(id);
    if (!e) bad(stream_name, frame.line, "poses." + id, "an entity of the scene", "unknown id '" + id + "'");
    // A repeated value is no change: the revision (what incremental reasoners compare) stays.
    const Entity& ent = scene.entity(*e);
    const Pose& now = ent.kind == EntityKind::Agent ? scene.agent(ent.agent).X_WB : ent.X_WE;
    if (now.matrix() == pose.matrix()) continue;
    scene.setEntityPose(*e, pose);
    changed.push_back(*e);
  }
  for (const auto& [id, values] : frame.joints) {
    auto a = scene.findAgent(id);
    if (!a) bad(stream_name, frame.line, "joints." + id, "an agent of the scene", "unknown id '" + id + "'");
    const auto& kin = scene.agent(*a).model->kinematics;
    Eigen::VectorXd q = scene.agent(*a).q;
    for (const auto& [jn, v] : values) {
      const int j = kin.jointIndex(jn);
      if (j < 0 || kin.joints[j].q_index < 0)
        bad(stream_name, frame.line, "joints." + id + "." + jn, "a movable joint of " + id, "'" + jn + "'");
      q[kin.joints[j].q_index] = isRevolute(kin.joints[j]) ? deg2rad(v) : v;
    }
    if (q == scene.agent(*a).q) continue;
    scene.setAgentJoints(*a, q);
    changed.push_back(scene.agent(*a).entity);
  }
  std::sort(changed.begin(), changed.end());
  changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
  return changed;
}

std::string frameLine(const Scene& scene, double t, const std::vector<EntityId>& entities) {
  json j;
  j["t"] = t;
  std::vector<EntityId> ids = entities;
  if (ids.empty())
    for (std::size_t i = 0; i < scene.entities().size(); ++i) ids.emplace_back(static_cast<EntityId::value_type>(i));
  for (EntityId id : ids) {
    const Entity& e = scene.entity(id);
    const Vec3 rpy = rpyFromRotation(e.X_WE.linear()) * (180.0 / kPi);
    const Vec3 xyz = e.X_WE.translation();
    j["poses"][e.name] = {{"xyz", {xyz.x(), xyz.y(), xyz.z()}}, {"rpy", {rpy.x(), rpy.y(), rpy.z()}}};
    if (e.kind == EntityKind::Agent) {
      const Agent& a = scene.agent(e.agent);
      for (const auto& jt : a.model->kinematics.joints) {
        if (jt.q_index < 0) continue;
        const double v = a.q[jt.q_index];
        j["joints"][e.name][jt.name] = isRevolute(jt) ? rad2deg(v) : v;
      }
    }
  }
  return j.dump();
}

}  // namespace manava::world
