// The planner's view of the affordance layer's object property database (object_props.h).
#include "manava/manipulation/object_props.h"

#include <mutex>

#include "manava/core/file_io.h"

namespace manava::manipulation {
namespace {
std::mutex& databaseMutex() {
  static std::mutex m;
  return m;
}
}  // namespace

affordance::ObjectDatabase& objectDatabase() {
  // The same parameters as `manava grasps` and `manava affordances`, so the three share cache entries.
  static affordance::ObjectDatabase db(affordance::defaultCacheDir(), dataDir(),
                                       affordance::loadGraspParams(dataDir() / "affordance" / "grasps.yaml"));
  return db;
}

ObjectProps objectProps(const world::Shape& shape, const std::string& robot_hand, bool with_human, double weight_kg,
                        const std::string& label) {
  const std::lock_guard<std::mutex> lock(databaseMutex());
  affordance::ObjectDatabase& db = objectDatabase();
  ObjectProps p;
  const affordance::ObjectProperties& r = db.get(shape, robot_hand, label);
  p.robot_hand = db.hand(robot_hand);
  p.robot_grasps = r.grasps;
  p.placements = r.placements;
  p.yaws = r.yaws;
  p.longest_side = r.shape.longest_side;
  for (const affordance::Grasp& g : p.robot_grasps) p.X_OT.push_back(affordance::handLinkPose(p.robot_hand, g));
  if (with_human) {
    p.human_hand = db.hand("human");
    p.human_grasps = db.get(shape, "human", label).grasps;
    p.compatible = affordance::compatibleGrasps(p.robot_hand, p.robot_grasps, p.human_hand, p.human_grasps, weight_kg);
  }
  return p;
}

int restingFacet(const std::vector<affordance::StablePlacement>& placements, const Mat3& R_WO) {
  const Vec3 down_O = R_WO.transpose() * (-Vec3::UnitZ());
  int best = -1;
  double best_dot = -2;
  for (std::size_t i = 0; i < placements.size(); ++i) {
    const double d = placements[i].normal_O.dot(down_O);
    if (d > best_dot) {
      best_dot = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace manava::manipulation
