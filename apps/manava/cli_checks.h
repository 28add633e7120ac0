// Option validators shared by the subcommands (docs/cli.md, "Option values").
#pragma once

#include <CLI/CLI.hpp>

namespace manava::cli {

/// Option checks run on the text before CLI11 converts it, so `--seed -1`, `--seed 1e23`,
/// `--max-time nan` or `--repeats -3` are refused (exit 2, naming the option) instead of wrapping
/// or passing a NaN through. Use: `sub.add_option("--seed", seed)->check(seedValue())`.
/// A seed: a decimal integer in [0, 2^64 - 1], digits only.
CLI::Validator seedValue();
/// A finite number within [lo, hi] (NaN and infinities refused).
CLI::Validator finiteIn(double lo, double hi);
/// A finite number within (lo, hi].
CLI::Validator finiteAbove(double lo, double hi);
/// A decimal integer within [lo, hi].
CLI::Validator integerIn(long long lo, long long hi);

}  // namespace manava::cli
