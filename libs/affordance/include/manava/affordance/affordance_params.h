// Every parameter of the affordance layer in one document, through the core params facility
// (core/params.h): `agent` (AffordanceParams, data/affordance/affordances.yaml), `grasps` (the
// object property database's GraspParams, data/affordance/grasps.yaml) and `tasks` (TaskParams, the
// `params:` map of data/affordance/tasks.yaml). `manava affordances --params FILE` reads such a
// document over the data files' values and echoes the result as `params` in its JSON.
#pragma once

#include <filesystem>

#include "manava/affordance/agent_affordances.h"
#include "manava/affordance/object_database.h"
#include "manava/affordance/tasks.h"
#include "manava/core/params.h"

namespace manava::affordance {

struct AffordanceLayerParams {
  AffordanceParams agent;
  GraspParams grasps;
  TaskParams tasks;

  template <class Self, class Visit>
  static void fields(Self& p, Visit&& v) {
    v("agent", p.agent);
    v("grasps", p.grasps);
    v("tasks", p.tasks);
  }
};

/// The values of the data files under `data_dir`/affordance (defaults where a file omits a key).
/// @throws InputError (file, line, key) for bad content.
AffordanceLayerParams dataLayerParams(const std::filesystem::path& data_dir);
/// `base` overridden by the keys present in `file` (sections agent / grasps / tasks, each optional;
/// unknown keys and out-of-range values are InputErrors with file, line and key).
AffordanceLayerParams loadLayerParams(const std::filesystem::path& file, AffordanceLayerParams base);

}  // namespace manava::affordance
