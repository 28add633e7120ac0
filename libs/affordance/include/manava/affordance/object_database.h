// The object property database (thesis §7.4, Eq. 7.3): per object shape and hand, the ranked
// grasp set (§7.4.1), the stable placements on a plane (§7.4.3, Eq. 7.4) and, per pair of hands,
// the simultaneous compatible grasps (Eq. 7.5). Computed once per (shape, hand) and cached on
// disk: entries are keyed by a hash of the shape, the hand and the parameters; a stale entry is
// recomputed, a corrupt file ignored and rewritten. docs/affordance.md "Object property database".
//
// Frames: O is the object's own frame (the shape's frame in the scene, X_WO = entity pose).
// Every pose below is expressed in O unless its name says otherwise.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "manava/affordance/hand_model.h"
#include "manava/core/math.h"
#include "manava/core/params.h"
#include "manava/world/shape.h"

namespace manava::affordance {

/// One grasp of one hand on one object.
struct Grasp {
  Pose X_OG = Pose::Identity();  ///< grasp frame in the object frame (hand_model.h: x approach, y closing)
  GraspType type = GraspType::kParallel;
  int mode = 0;                                             ///< index into HandModel::modes
  double opening = 0.0;                                     ///< m, distance between the two contacts
  double depth = 0.0;                                       ///< m, contacts behind the fingertips
  Vec3 contact_a = Vec3::Zero(), contact_b = Vec3::Zero();  ///< object frame
  double antipodality = 0.0;  ///< min over both contacts of cos(normal, closing axis), 0..1
  double com_distance = 0.0;  ///< m, distance from the centre of mass to the grasp centre
  /// Ranking: 0.5·antipodality + 0.5·(1 − min(1, com_distance / half the longest bbox side)).
  double quality = 0.0;
};

/// A stable resting pose on a horizontal plane: one convex-hull facet down (§7.4.3).
struct StablePlacement {
  Vec3 normal_O = -Vec3::UnitZ();  ///< outward facet normal in O (points down when placed)
  /// Object pose on a support frame S (z up, plane z = 0), yaw 0: facet on the plane.
  Pose X_SO = Pose::Identity();
  double stability = 0.0;       ///< m, distance of the projected centre of mass to the nearest facet edge
  std::vector<Vec3> polygon_O;  ///< contact facet (convex, counter-clockwise seen from outside)
  double area = 0.0;            ///< m², facet area
  /// The object pose with an extra rotation `yaw` about the support's vertical.
  Pose at(double yaw) const;
};

/// Sampling and ranking parameters (defaults: ch07 §1.5 / §3, original code [CODE] values).
struct GraspParams {
  int positions = 600;           ///< surface samples (area-weighted); PR2 code 1000, SAHand 600
  int directions = 12;           ///< approach directions around each closing axis (30° apart)
  int max_grasps = 80;           ///< gpReduce_grasp_list_size(…, 80)
  double min_separation = 0.01;  ///< m: two kept grasps differ by this much in centre …
  double min_angle_deg = 20.0;   ///< … or this much in approach direction
  std::uint64_t seed = 1;
  int curve_segments = 32;  ///< tessellation of primitive shapes
  /// Placements: facets merged when coplanar within this (m, gpCompute_stable_placements 0.003).
  double facet_merge = 0.003;
  double min_stability = 0.001;  ///< m: "strictly inside" = at least this far from every edge
  int max_placements = 11;       ///< best facets kept (get_placements_at_position: 11)
  int yaw_steps = 10;            ///< yaw variations per facet (36°)

  template <class Self, class Visit>
  static void fields(Self& p, Visit&& v) {
    v("positions", p.positions, params::between(1, 100000));
    v("directions", p.directions, params::between(1, 360));
    v("max_grasps", p.max_grasps, params::between(1, 100000));
    v("min_separation", p.min_separation, params::nonNegative());
    v("min_angle_deg", p.min_angle_deg, params::between(0, 180));
    v("seed", p.seed, params::nonNegative());
    v("curve_segments", p.curve_segments, params::between(8, 256));
    v("facet_merge", p.facet_merge, params::positive());
    v("min_stability", p.min_stability, params::nonNegative());
    v("max_placements", p.max_placements, params::between(1, 1000));
    v("yaw_steps", p.yaw_steps, params::between(1, 360));
  }
};

/// Reads data/affordance/grasps.yaml through the core params facility (every key optional; unknown
/// keys and bad ranges are InputErrors with file, line and key).
GraspParams loadGraspParams(const std::filesystem::path& file);

/// What the database knows about one shape.
struct ShapeInfo {
  std::uint64_t hash = 0;     ///< of the shape's kind, dimensions and (for meshes) vertices and triangles
  Vec3 com = Vec3::Zero();    ///< centre of mass (uniform density), object frame
  Aabb bounds;                ///< object frame
  double longest_side = 0.0;  ///< m, longest bbox side (§5.2.4.1)
};

/// Grasps and placements of one shape for one hand.
struct ObjectProperties {
  ShapeInfo shape;
  std::string hand;
  std::vector<Grasp> grasps;                ///< sorted by quality, best first
  std::vector<StablePlacement> placements;  ///< sorted by stability, best first
  std::vector<double> yaws;                 ///< the yaw variations (rad) to apply with StablePlacement::at
  double build_ms = 0.0;                    ///< time to compute (0 when loaded)
  bool from_cache = false;
  /// How the cache answered: "hit", "miss" (no file), "stale" (key differs) or "corrupt" (unreadable).
  std::string cache;
};

/// The shape ready for geometric queries (triangles, normals, a BVH for collision).
class ObjectGeometry {
 public:
  explicit ObjectGeometry(const world::Shape& shape, int curve_segments = 32);
  ~ObjectGeometry();
  ObjectGeometry(ObjectGeometry&&) noexcept;
  ObjectGeometry& operator=(ObjectGeometry&&) noexcept;

  const world::TriMesh& mesh() const;
  const ShapeInfo& info() const;
  /// Outward unit normal per triangle of mesh().
  const std::vector<Vec3>& normals() const;
  /// Whether any of the boxes (at X_OB in the object frame, box frame X_OG·X_GB) touch the object (FCL).
  bool collides(const std::vector<HandBox>& boxes, const Pose& X_OG) const;
  /// First hit of a ray (object frame) with the surface: distance and outward unit normal.
  bool ray(const Vec3& origin, const Vec3& dir, double t_max, double& t, Vec3& normal) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Samples antipodal grasps of `hand` on the shape, filters them by collision and ranks them.
std::vector<Grasp> sampleGrasps(const ObjectGeometry& object, const HandModel& hand, const GraspParams& params);
/// Stable placements from the convex hull facets (Qhull).
std::vector<StablePlacement> stablePlacements(const ObjectGeometry& object, const GraspParams& params);

/// Eq. 7.5: whether the two hands, at grasps g1 (hand h1) and g2 (hand h2) on the same object,
/// are free of hand–hand collision (with HandModel::hand_clearance of h2 added around h2's boxes).
bool simultaneouslyCompatible(const HandModel& h1, const Grasp& g1, const HandModel& h2, const Grasp& g2);
/// For each grasp of `first`, the indices of the grasps of `second` compatible with it (Eq. 7.5),
/// restricted to modes of `second` whose max_weight_kg is at least `weight_kg`.
std::vector<std::vector<int>> compatibleGrasps(const HandModel& h1, const std::vector<Grasp>& first,
                                               const HandModel& h2, const std::vector<Grasp>& second,
                                               double weight_kg = 0.0);

/// Pose of the hand's semantic hand link (tool frame) in the object frame for a grasp.
Pose handLinkPose(const HandModel& hand, const Grasp& g);

/// The cache of object properties. One JSON file per (label, hand) in `cache_dir`; each holds the
/// key it was computed for (shape hash, hand, parameters, format version).
class ObjectDatabase {
 public:
  /// `data_dir` holds robots/ and affordance/ (hand models); `cache_dir` is created on demand.
  ObjectDatabase(std::filesystem::path cache_dir, std::filesystem::path data_dir, GraspParams params = {});

  /// Properties of `shape` for `hand` ("pr2", "jido", "human"): loaded from the cache when its key
  /// matches, else computed and written (atomically). `label` names the cache file (e.g. the
  /// object id or mesh stem); empty = the shape hash.
  /// @throws InputError for an unknown hand.
  const ObjectProperties& get(const world::Shape& shape, const std::string& hand, const std::string& label = "");
  const HandModel& hand(const std::string& name);
  const GraspParams& params() const { return params_; }
  const std::filesystem::path& cacheDir() const { return cache_dir_; }
  /// The cache file for (label or hash, hand).
  std::filesystem::path cacheFile(const world::Shape& shape, const std::string& hand, const std::string& label) const;

 private:
  std::filesystem::path cache_dir_, data_dir_;
  GraspParams params_;
  std::map<std::string, HandModel> hands_;
  std::map<std::string, std::unique_ptr<ObjectProperties>> memory_;
};

/// Hash of a shape (FNV-1a 64 over kind, dimensions, vertices and triangles).
std::uint64_t shapeHash(const world::Shape& shape);
/// The default cache directory: $MANAVA_CACHE_DIR if set, else `<dir of the executable>/../cache`.
std::filesystem::path defaultCacheDir();

}  // namespace manava::affordance
