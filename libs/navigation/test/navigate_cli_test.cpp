// `manava navigate` as a user runs it: a start or goal that cannot be used is refused at once
// with exit 2 and the reason (it used to simulate 90 s and print "did not reach… collisions 1",
// exit 1); a run that has to relax C.3 says so on stderr and in the JSON.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "manava/navigation/grid_map.h"
#include "manava_build_paths.h"  // MANAVA_EXE (generated)

namespace manava::navigation {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out, err;
  double seconds = 0.0;
};

std::string slurp(const fs::path& p) {
  std::string s;
  if (FILE* f = std::fopen(p.c_str(), "rb")) {
    std::array<char, 4096> buf{};
    std::size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) s.append(buf.data(), n);
    std::fclose(f);
  }
  return s;
}

class NavigateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(MANAVA_EXE)) GTEST_SKIP() << "manava binary not built";
    dir_ = fs::temp_directory_path() / ("manava-navigate-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    // 12 m x 6 m at 0.05 m: left room, a wall at x = 6 with a 0.7 m gap (robot fits, C.3 does
    // not allow it), an unknown patch, and a closed box on the right (another region).
    OccupancyGrid g = walledArea(12.0, 6.0);
    g.fillRect({5.9, 0.0}, {6.1, 6.0}, CellState::kOccupied);
    g.fillRect({5.9, 2.0}, {6.1, 2.7}, CellState::kFree);
    g.fillRect({1.0, 4.5}, {2.0, 5.5}, CellState::kUnknown);
    g.fillRect({9.0, 4.0}, {11.0, 5.6}, CellState::kOccupied);
    g.fillRect({9.2, 4.2}, {10.8, 5.4}, CellState::kFree);
    writeRosMap(g, dir_ / "map.yaml");
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  CliRun run(const std::string& args) {
    const fs::path out = dir_ / "out.txt", err = dir_ / "err.txt";
    const std::string cmd = std::string(MANAVA_EXE) + " navigate " + (dir_ / "map.yaml").string() + " " + args + " >" +
                            out.string() + " 2>" + err.string();
    const auto t0 = std::chrono::steady_clock::now();
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
  fs::path dir_;
};

TEST_F(NavigateCli, UnusableStartOrGoalIsExit2WithTheReasonBeforeSimulating) {
  struct Case {
    const char* args;
    const char* status;
    const char* why;
  };
  for (const Case& c : {Case{"--from -3,2 --to 3,2", "invalid_start", "off the map"},
                        Case{"--from 6.0,1.0 --to 3,2", "invalid_start", "occupied"},
                        Case{"--from 1,1 --to 1.5,5.0", "invalid_goal", "unknown space"},
                        Case{"--from 1,1 --to 10,4.8", "invalid_goal", "another connected free region"},
                        Case{"--from 1,1 --to 20,2", "invalid_goal", "off the map"}}) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.status), std::string::npos) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.why), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(r.out, "") << c.args;  // no report of a run that did not happen
    EXPECT_LT(r.seconds, 10.0) << c.args << ": refused at once, not after simulating";
  }
}

TEST_F(NavigateCli, C3RelaxationIsReportedInJsonAndOnStderr) {
  const CliRun r = run("--from 2,2.35 --to 10,2.35 --json --max-time 60");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["relaxed_rules"], nlohmann::json::array({"C3"}));
  EXPECT_EQ(j["plan_status"], "approximate");
  EXPECT_NE(r.err.find("C3 relaxed"), std::string::npos) << r.err;
  // The shortest planner has no C.3: nothing to relax, nothing reported.
  const CliRun s = run("--from 2,2.35 --to 10,2.35 --json --max-time 60 --planner shortest");
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(nlohmann::json::parse(s.out)["relaxed_rules"], nlohmann::json::array());
  EXPECT_EQ(s.err.find("relaxed"), std::string::npos) << s.err;
}

}  // namespace
}  // namespace manava::navigation
