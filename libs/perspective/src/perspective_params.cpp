// Reading PerspectiveParams from YAML: the field list in perspective_params.h does the work.
#include "manava/perspective/perspective_params.h"

namespace manava::perspective {

PerspectiveParams loadPerspectiveParams(const std::filesystem::path& path) {
  return params::readYamlFile<PerspectiveParams>(path);
}

}  // namespace manava::perspective
