manava_library(core
  SOURCES src/error.cpp src/file_io.cpp src/params.cpp src/status.cpp src/yaml_input.cpp
  PUBLIC_DEPS Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)

manava_test(core_test
  SOURCES test/bitset_test.cpp test/params_test.cpp test/status_test.cpp test/yaml_input_test.cpp test/math_test.cpp test/file_io_test.cpp
  DEPS manava::core)
