// Parameter files: the guide's (guide.yaml) and the navigation rule set (rules.yaml); the first
// byte picks which reader gets the YAML.
#include "fuzz_common.h"
#include "manava/core/yaml_input.h"
#include "manava/guide/state_machine.h"
#include "manava/navigation/rules.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  manava::fuzz::expectOnlyInputErrors([&] {
    const manava::YamlValue doc = manava::parseYamlString(text, "fuzz.yaml");
    if (data[0] % 2 == 0) {
      manava::guide::guideParamsFromYaml(doc);
    } else {
      manava::navigation::ruleSetFromYaml(doc);
    }
  });
  return 0;
}
