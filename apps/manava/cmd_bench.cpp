// `manava bench <target>`: the parent command; targets come from bench_registry.h.
#include <memory>

#include "bench_registry.h"

namespace manava::cli {

bool registerBenchTarget(std::string name, std::string description, Setup setup) {
  registry<BenchTarget>().push_back({std::move(name), std::move(description), std::move(setup)});
  return true;
}

const std::vector<BenchTarget>& benchTargets() { return registry<BenchTarget>(); }

}  // namespace manava::cli

MANAVA_COMMAND("bench", "run a layer's benchmark suite and print its table", 90,
               [](CLI::App& sub) -> manava::cli::Runner {
                 sub.require_subcommand(1);
                 auto chosen = std::make_shared<manava::cli::Runner>();
                 for (const auto& t : manava::cli::benchTargets()) {
                   CLI::App* child = sub.add_subcommand(t.name, t.description);
                   manava::cli::Runner run = t.setup(*child);
                   child->callback([chosen, run] { *chosen = run; });
                 }
                 return [chosen] { return *chosen ? (*chosen)() : 0; };
               });
