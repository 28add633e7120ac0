// The JSON conventions of every `manava ... --json` document (docs/cli.md): a header naming the
// version and schema, numbers rounded to what the data means (no -0, no 43.200000000000344),
// timings separable so that two runs with one seed are byte-identical (--no-timings).
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

namespace manava::cli {

/// {"manava_version": "0.1.0", "schema": "manava.<name>/1"}: the start of every JSON document.
nlohmann::json jsonDocument(const std::string& schema_name);

/// Rounds every floating-point number of `j` to `decimals` places, turns -0 into 0 and
/// non-finite numbers into null (absent), recursively. Integers and strings are left alone.
void tidyNumbers(nlohmann::json& j, int decimals = 9);

/// Removes wall-clock measurements from `j` recursively: keys "timing", "timing_ms" and any key
/// ending in "_ms" or holding "_ms_" (plan_ms_mean): durations measured, not simulated (those end
/// in "_s").
void stripTimings(nlohmann::json& j);

/// The whole convention in one call, for commands whose document is built elsewhere: `body`
/// under the header of `schema_name`, numbers tidied, timings stripped when `no_timings`;
/// returns the text to print (indented by 2).
std::string finishJsonDocument(nlohmann::json body, const std::string& schema_name, bool no_timings);

/// Adds `--no-timings` to `sub`: leave measured durations out so runs compare byte for byte.
void addNoTimingsFlag(CLI::App& sub, bool& flag);

}  // namespace manava::cli
