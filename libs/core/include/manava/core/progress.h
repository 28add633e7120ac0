// Progress reporting of long operations (benchmark suites, replays), decoupled from any terminal.
#pragma once

#include <functional>
#include <string_view>

namespace manava {

/// Called with the fraction done in [0, 1] and a short label of the current step. Libraries call it
/// at coarse granularity (per scenario, per run); an empty function means "no reporting".
using ProgressFn = std::function<void(double fraction, std::string_view label)>;

}  // namespace manava
