// `manava demo` is assembled from sections, one per capability, each in its own cmd_demo_*.cpp.
// A section gets the loaded default scene and the output folder and returns text and JSON.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command.h"

namespace manava::world {
class Scene;
}

namespace manava::cli {

struct DemoContext {
  const world::Scene& scene;
  std::filesystem::path out_dir;
};

struct DemoSection {
  std::string title;
  std::string text;     ///< printed and copied into report.md
  nlohmann::json json;  ///< stored under demo.json["sections"][key]
  /// Parts of report.html's view document (docs/viewer.md): "scene", "perspective", "runs" (appended
  /// in section order), "timings" (appended). Not written to demo.json.
  nlohmann::json view = nlohmann::json::object();
};

struct DemoSectionSpec {
  std::string key;  ///< JSON key, e.g. "scene", "perspective", "guide"
  int order = 100;
  std::function<DemoSection(const DemoContext&)> run;
};

bool registerDemoSection(DemoSectionSpec spec);
const std::vector<DemoSectionSpec>& demoSections();

}  // namespace manava::cli

#define MANAVA_DEMO_SECTION(...)                                           \
  static const bool MANAVA_CLI_CONCAT(manava_demo_registered_, __LINE__) = \
      ::manava::cli::registerDemoSection({__VA_ARGS__})
