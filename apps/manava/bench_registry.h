// Targets of `manava bench <target>`: each layer registers its own benchmark in its own file
// (cmd_bench_navigation.cpp, later cmd_bench_perspective.cpp …); cmd_bench.cpp builds the parent.
#pragma once

#include <string>
#include <vector>

#include "command.h"

namespace manava::cli {

struct BenchTarget {
  std::string name;
  std::string description;
  Setup setup;
};

/// Registers `manava bench <name>`; used at namespace scope: MANAVA_BENCH_TARGET("navigation", "…", setup).
bool registerBenchTarget(std::string name, std::string description, Setup setup);
const std::vector<BenchTarget>& benchTargets();

}  // namespace manava::cli

#define MANAVA_BENCH_TARGET(...)                                            \
  static const bool MANAVA_CLI_CONCAT(manava_bench_registered_, __LINE__) = \
      ::manava::cli::registerBenchTarget(__VA_ARGS__)
