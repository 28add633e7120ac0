// The affordance layer's parameter document (affordance_params.h).
#include "manava/affordance/affordance_params.h"

namespace manava::affordance {

AffordanceLayerParams dataLayerParams(const std::filesystem::path& data_dir) {
  const auto dir = data_dir / "affordance";
  AffordanceLayerParams p;
  p.agent = loadAffordanceParams(dir / "affordances.yaml");
  p.grasps = loadGraspParams(dir / "grasps.yaml");
  p.tasks = loadTaskParams(dir / "tasks.yaml");
  return p;
}

AffordanceLayerParams loadLayerParams(const std::filesystem::path& file, AffordanceLayerParams base) {
  return params::readYamlFile<AffordanceLayerParams>(file, std::move(base));
}

}  // namespace manava::affordance
