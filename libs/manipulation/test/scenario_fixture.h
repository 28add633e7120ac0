// Shared set-up of the planner scenario tests: a loaded scene and its computed perspective engine.
#pragma once

#include <memory>

#include "manava/core/file_io.h"
#include "manava/manipulation/planner.h"
#include "manava/world/scene_loader.h"

namespace manava::manipulation {

struct Fixture {
  world::Scene scene;
  std::unique_ptr<perspective::PerspectiveEngine> engine;
  explicit Fixture(const std::filesystem::path& file) : scene(world::loadScene(file)) { refresh(); }
  void refresh() {
    engine = std::make_unique<perspective::PerspectiveEngine>(scene);
    engine->computeAll();
  }
  PlanRequest request(TaskType t, const std::string& object, const std::string& robot, const std::string& human) const {
    PlanRequest r;
    r.task = t;
    r.object = *scene.findEntity(object);
    r.performer = *scene.findAgent(robot);
    r.target = *scene.findAgent(human);
    r.deadline_ms = 20000;
    return r;
  }
};

inline std::filesystem::path defaultScene() { return dataDir() / "scenes" / "table-two-humans-pr2.yaml"; }
inline std::filesystem::path bundled(const std::string& name) { return dataDir() / "manipulation" / "scenes" / name; }

}  // namespace manava::manipulation
