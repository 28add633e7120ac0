// The scenario files under data/situation are the generators' output (MANAVA_REGENERATE=1 rewrites
// them), so `manava facts` on them replays exactly what the tests assert.
#include <gtest/gtest.h>

#include <cstdlib>

#include "manava/core/file_io.h"
#include "manava/situation/scenarios.h"
#include "manava_build_paths.h"

namespace manava::situation {
namespace {

TEST(DataFiles, ScenarioFilesMatchTheirGenerators) {
  for (const Scenario& s : {s14Scenario(), sallyAnneScenario(), attentionScenario()}) {
    const std::string base = std::string(MANAVA_SOURCE_DIR) + "/data/situation/" + s.name;
    if (std::getenv("MANAVA_REGENERATE")) {
      writeFileAtomic(base + ".yaml", s.scene_yaml);
      writeFileAtomic(base + ".jsonl", s.stream_jsonl);
    }
    EXPECT_EQ(readTextFile(base + ".yaml"), s.scene_yaml) << base;
    EXPECT_EQ(readTextFile(base + ".jsonl"), s.stream_jsonl) << base;
  }
}

}  // namespace
}  // namespace manava::situation
