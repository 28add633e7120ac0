// The on-disk cache of object properties: one JSON file per (label, hand), holding the key it was
// computed for. A matching key loads; a different key (shape, hand file or parameters changed) is
// stale and recomputed; an unreadable file is corrupt, ignored and rewritten (atomically).
#include "manava/affordance/object_database.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava/core/yaml_input.h"

namespace manava::affordance {

namespace {

constexpr int kFormatVersion = 1;

std::string hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::uint64_t textHash(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

nlohmann::json vecJson(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 vecFrom(const nlohmann::json& j) {
  return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

nlohmann::json poseJson(const Pose& p) {
  const Quat q(p.linear());
  return {{"xyz", vecJson(p.translation())}, {"quat", {q.w(), q.x(), q.y(), q.z()}}};
}
Pose poseFrom(const nlohmann::json& j) {
  Pose p = Pose::Identity();
  p.translation() = vecFrom(j.at("xyz"));
  const auto& q = j.at("quat");
  p.linear() = Quat(q.at(0).get<double>(), q.at(1).get<double>(), q.at(2).get<double>(), q.at(3).get<double>())
                   .normalized()
                   .toRotationMatrix();
  return p;
}

std::string paramsKey(const GraspParams& p) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%d/%d/%d/%.6g/%.6g/%llu/%d/%.6g/%.6g/%d/%d", p.positions, p.directions, p.max_grasps,
                p.min_separation, p.min_angle_deg, static_cast<unsigned long long>(p.seed), p.curve_segments,
                p.facet_merge, p.min_stability, p.max_placements, p.yaw_steps);
  return buf;
}

nlohmann::json toJson(const ObjectProperties& o, const std::string& key) {
  nlohmann::json j;
  j["format"] = kFormatVersion;
  j["key"] = key;
  j["hand"] = o.hand;
  j["shape"] = {{"hash", hex(o.shape.hash)},
                {"com", vecJson(o.shape.com)},
                {"min", vecJson(o.shape.bounds.min)},
                {"max", vecJson(o.shape.bounds.max)},
                {"longest_side", o.shape.longest_side}};
  j["build_ms"] = o.build_ms;
  auto& gs = j["grasps"] = nlohmann::json::array();
  for (const auto& g : o.grasps)
    gs.push_back({{"pose", poseJson(g.X_OG)},
                  {"type", graspTypeName(g.type)},
                  {"mode", g.mode},
                  {"opening", g.opening},
                  {"depth", g.depth},
                  {"contact_a", vecJson(g.contact_a)},
                  {"contact_b", vecJson(g.contact_b)},
                  {"antipodality", g.antipodality},
                  {"com_distance", g.com_distance},
                  {"quality", g.quality}});
  auto& ps = j["placements"] = nlohmann::json::array();
  for (const auto& p : o.placements) {
    nlohmann::json poly = nlohmann::json::array();
    for (const auto& v : p.polygon_O) poly.push_back(vecJson(v));
    ps.push_back({{"normal", vecJson(p.normal_O)},
                  {"pose", poseJson(p.X_SO)},
                  {"stability", p.stability},
                  {"area", p.area},
                  {"polygon", poly}});
  }
  j["yaws"] = o.yaws;
  return j;
}

GraspType graspTypeFrom(const std::string& s) {
  if (s == "parallel") return GraspType::kParallel;
  if (s == "power") return GraspType::kPower;
  if (s == "precision") return GraspType::kPrecision;
  throw std::runtime_error("unknown grasp type " + s);
}

ObjectProperties fromJson(const nlohmann::json& j, const HandModel& hand) {
  ObjectProperties o;
  o.hand = j.at("hand").get<std::string>();
  const auto& s = j.at("shape");
  o.shape.hash = std::stoull(s.at("hash").get<std::string>(), nullptr, 16);
  o.shape.com = vecFrom(s.at("com"));
  o.shape.bounds.min = vecFrom(s.at("min"));
  o.shape.bounds.max = vecFrom(s.at("max"));
  o.shape.longest_side = s.at("longest_side").get<double>();
  for (const auto& g : j.at("grasps")) {
    Grasp x;
    x.X_OG = poseFrom(g.at("pose"));
    x.type = graspTypeFrom(g.at("type").get<std::string>());
    x.mode = g.at("mode").get<int>();
    if (x.mode < 0 || x.mode >= static_cast<int>(hand.modes.size()))
      throw std::runtime_error("grasp mode out of range");
    x.opening = g.at("opening").get<double>();
    x.depth = g.at("depth").get<double>();
    x.contact_a = vecFrom(g.at("contact_a"));
    x.contact_b = vecFrom(g.at("contact_b"));
    x.antipodality = g.at("antipodality").get<double>();
    x.com_distance = g.at("com_distance").get<double>();
    x.quality = g.at("quality").get<double>();
    o.grasps.push_back(x);
  }
  for (const auto& p : j.at("placements")) {
    StablePlacement x;
    x.normal_O = vecFrom(p.at("normal"));
    x.X_SO = poseFrom(p.at("pose"));
    x.stability = p.at("stability").get<double>();
    x.area = p.at("area").get<double>();
    for (const auto& v : p.at("polygon")) x.polygon_O.push_back(vecFrom(v));
    o.placements.push_back(std::move(x));
  }
  o.yaws = j.at("yaws").get<std::vector<double>>();
  return o;
}

std::string sanitize(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out;
}

}  // namespace

GraspParams loadGraspParams(const std::filesystem::path& file) { return params::readYamlFile<GraspParams>(file); }

std::filesystem::path defaultCacheDir() {
  if (const char* env = std::getenv("MANAVA_CACHE_DIR"); env && *env) return env;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return std::filesystem::temp_directory_path() / "manava-cache";
  return exe.parent_path().parent_path() / "cache" / "objects";
}

ObjectDatabase::ObjectDatabase(std::filesystem::path cache_dir, std::filesystem::path data_dir, GraspParams params)
    : cache_dir_(std::move(cache_dir)), data_dir_(std::move(data_dir)), params_(params) {}

const HandModel& ObjectDatabase::hand(const std::string& name) {
  auto it = hands_.find(name);
  if (it == hands_.end()) it = hands_.emplace(name, loadHandModel(name, data_dir_)).first;
  return it->second;
}

std::filesystem::path ObjectDatabase::cacheFile(const world::Shape& shape, const std::string& hand,
                                                const std::string& label) const {
  const std::string stem = label.empty() ? hex(shapeHash(shape)) : sanitize(label);
  return cache_dir_ / (stem + "." + sanitize(hand) + ".json");
}

const ObjectProperties& ObjectDatabase::get(const world::Shape& shape, const std::string& hand_name,
                                            const std::string& label) {
  const HandModel& h = hand(hand_name);
  const std::uint64_t hash = shapeHash(shape);
  const std::string key = "v" + std::to_string(kFormatVersion) + ";shape=" + hex(hash) + ";hand=" + hand_name +
                          ";hand_file=" + hex(textHash(readTextFile(h.source))) + ";params=" + paramsKey(params_);
  const std::string memo = key + ";label=" + label;
  if (auto it = memory_.find(memo); it != memory_.end()) return *it->second;

  const std::filesystem::path file = cacheFile(shape, hand_name, label);
  auto props = std::make_unique<ObjectProperties>();
  props->cache = "miss";
  if (std::filesystem::exists(file)) {
    try {
      std::ifstream in(file);
      const nlohmann::json j = nlohmann::json::parse(in);
      if (j.at("format").get<int>() == kFormatVersion && j.at("key").get<std::string>() == key) {
        *props = fromJson(j, h);
        props->from_cache = true;
        props->cache = "hit";
      } else {
        props->cache = "stale";
      }
    } catch (const std::exception&) {
      *props = ObjectProperties{};
      props->cache = "corrupt";
    }
  }
  if (!props->from_cache) {
    const std::string why = props->cache;
    const auto t0 = std::chrono::steady_clock::now();
    const ObjectGeometry geom(shape, params_.curve_segments);
    *props = ObjectProperties{};
    props->shape = geom.info();
    props->hand = hand_name;
    props->grasps = sampleGrasps(geom, h, params_);
    props->placements = stablePlacements(geom, params_);
    for (int k = 0; k < params_.yaw_steps; ++k) props->yaws.push_back(2.0 * kPi * k / params_.yaw_steps);
    props->build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    props->cache = why;
    writeFileAtomic(file, toJson(*props, key).dump());
  }
  return *memory_.emplace(memo, std::move(props)).first->second;
}

}  // namespace manava::affordance
