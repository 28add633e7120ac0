// Embeds manava: loads a bundled scene from the data directory manava finds by itself, computes
// the perspective of its agents and checks the answer a person checks by eye (the seated human
// sees the cup on the table in front of them without effort and reaches it with some effort).
// Usage: consumer EXPECTED_DATA_PREFIX
#include <cstdio>
#include <string>

#include "manava/core/file_io.h"
#include "manava/core/version.h"
#include "manava/perspective/perspective_engine.h"
#include "manava/world/scene_loader.h"

int main(int argc, char** argv) {
  using namespace manava;
  const std::string data = dataDir().string();
  std::printf("manava %s, data %s\n", kVersion, data.c_str());
  if (argc > 1 && data.rfind(argv[1], 0) != 0) {
    std::fprintf(stderr, "consumer: data directory %s is not under %s\n", data.c_str(), argv[1]);
    return 1;
  }
  const world::Scene scene = world::loadScene(dataDir() / "scenes" / "s1-fig4.2-human-hrp2-table.yaml");
  perspective::PerspectiveEngine engine(scene);
  engine.computeAll();
  const AgentId human = *scene.findAgent("human");
  const EntityId cup = *scene.findEntity("cup");
  const auto& see = engine.leastEffort(human, cup, perspective::Ability::kSee);
  const auto& reach = engine.leastEffort(human, cup, perspective::Ability::kReach);
  const auto& h = engine.hierarchy();
  std::printf("human sees the cup with %s, reaches it with %s\n",
              h.name(perspective::Ability::kSee, see.effort).c_str(),
              h.name(perspective::Ability::kReach, reach.effort).c_str());
  const std::size_t seen = engine.map(human, perspective::Ability::kSee, perspective::Effort::kNone).count();
  if (see.effort != perspective::Effort::kNone || reach.effort == perspective::Effort::kNoPossibleKnown || seen == 0) {
    std::fprintf(stderr, "consumer: unexpected perspective (%zu cells seen)\n", seen);
    return 1;
  }
  return 0;
}
