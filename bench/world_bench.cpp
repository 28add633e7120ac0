// Batched ray casting on the default scene (Embree, one thread): rays per second, from a seated
// human's eye over its whole field of view, beside a one-ray-at-a-time loop as the in-binary reference.
#include <benchmark/benchmark.h>

#include <cmath>

#include "manava/world/raycast.h"
#include "manava/world/scene_loader.h"

namespace {

using namespace manava;
using namespace manava::world;

struct Fixture {
  Scene scene = loadScene(defaultScenePath());
  RayCaster caster{scene};
  std::vector<Ray> rays;
  std::vector<RayHit> hits;
  EntityId viewer;

  Fixture() {
    const Agent& h = scene.agent(*scene.findAgent("human1"));
    viewer = h.entity;
    const Pose X_WE = h.X_WL[h.model->semantics.eye_link] * h.model->semantics.X_LE;
    const int n = 316;  // ~100k rays on a regular grid of directions over 120 x 90 degrees
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double yaw = deg2rad(-60.0 + 120.0 * i / (n - 1));
        const double pitch = deg2rad(-45.0 + 90.0 * j / (n - 1));
        const Vec3 d_E(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
        Ray r;
        r.origin = X_WE.translation().cast<float>();
        r.direction = (X_WE.linear() * d_E).normalized().cast<float>();
        r.t_max = 5.0f;
        rays.push_back(r);
      }
    hits.resize(rays.size());
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_RayCastBatch(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    f.caster.castBatch(f.rays, f.hits, f.viewer);
    benchmark::DoNotOptimize(f.hits.data());
  }
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(f.rays.size()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RayCastBatch)->Unit(benchmark::kMillisecond);

void BM_RayCastOneByOne(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    for (std::size_t i = 0; i < f.rays.size(); ++i) f.hits[i] = f.caster.cast(f.rays[i], f.viewer);
    benchmark::DoNotOptimize(f.hits.data());
  }
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(f.rays.size()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RayCastOneByOne)->Unit(benchmark::kMillisecond);

void BM_SceneLoadAndBvhBuild(benchmark::State& state) {
  for (auto _ : state) {
    Scene s = loadScene(defaultScenePath());
    RayCaster rc(s);
    benchmark::DoNotOptimize(rc.triangleCount());
  }
}
BENCHMARK(BM_SceneLoadAndBvhBuild)->Unit(benchmark::kMillisecond);

void BM_UpdateOneObject(benchmark::State& state) {
  Fixture& f = fixture();
  const EntityId box = *f.scene.findEntity("box");
  double x = 0.1;
  for (auto _ : state) {
    x = x > 0.2 ? 0.1 : x + 0.001;
    f.scene.setEntityPose(box, makePose(Vec3(x, 0.15, 0.855)));
    f.caster.updateEntity(f.scene, box);
  }
}
BENCHMARK(BM_UpdateOneObject)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
