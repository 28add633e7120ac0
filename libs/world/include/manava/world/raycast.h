// Ray casting against the scene (Embree): first hit with the entity it belongs to, in batches.
// The perspective engine casts millions of rays per analysis, so the batch call is the main API.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "manava/core/ids.h"
#include "manava/core/math.h"
#include "manava/core/params.h"

namespace manava::world {

class Scene;

/// A ray from `origin` along unit `direction`, hits accepted in (t_min, t_max] metres.
struct Ray {
  Vec3f origin = Vec3f::Zero();
  Vec3f direction = Vec3f::UnitX();
  float t_min = 0.0f;
  float t_max = std::numeric_limits<float>::infinity();
};

/// First hit of a ray: distance along it and the entity hit. `entity` is invalid on a miss.
struct RayHit {
  float t = std::numeric_limits<float>::infinity();
  EntityId entity;
  std::uint32_t body = std::numeric_limits<std::uint32_t>::max();  ///< index into Scene::bodies()
  bool hit() const { return entity.valid(); }
};

struct RayCasterParams {
  int curve_segments = 16;  ///< tessellation of cylinders and spheres around their axis
  int threads = 1;          ///< Embree build threads (1: the single-core budget of the benchmarks)

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("curve_segments", p.curve_segments, params::between(3, 1024));
    v("threads", p.threads, params::between(1, 256));
  }
};

/// A BVH over every body of a Scene. Holds no reference to the scene after construction; call
/// updateEntity() after moving an entity, then the next cast sees the new pose. Not thread-safe
/// for updates; concurrent casts are safe.
class RayCaster {
 public:
  explicit RayCaster(const Scene& scene, const RayCasterParams& params = {});
  ~RayCaster();
  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /// Re-reads the bodies of `id` from `scene` (same scene as construction) and refits the BVH.
  void updateEntity(const Scene& scene, EntityId id);

  /// First hits of `rays` into `hits` (same size). Bodies of `ignore` (e.g. the looking agent)
  /// are transparent. O(n log bodies).
  void castBatch(std::span<const Ray> rays, std::span<RayHit> hits, EntityId ignore = {}) const;
  RayHit cast(const Ray& ray, EntityId ignore = {}) const;

  /// Number of triangles in the BVH (for reports).
  std::size_t triangleCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace manava::world
