#include "manava/manipulation/benchmark.h"

#include <algorithm>

#include "manava/core/file_io.h"
#include "manava/manipulation/planner.h"
#include "manava/world/scene_loader.h"

namespace manava::manipulation {
namespace {

struct Case {
  std::string scene, object, robot, human;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

}  // namespace

nlohmann::json runPlanBenchmark(const PlanBenchmarkOptions& opt) {
  const std::vector<Case> cases = {
      {"scenes/table-two-humans-pr2.yaml", "bottle", "pr2", "human1"},
      {"manipulation/scenes/three-objects.yaml", "cup", "pr2", "human1"},
      {"manipulation/scenes/jido-give.yaml", "bottle", "jido", "human"},
      {"manipulation/scenes/jido-hide.yaml", "bottle", "jido", "human"},  // jido-give with an occluder
  };
  nlohmann::json runs = nlohmann::json::array();
  std::vector<double> staged_ms, paired_staged, paired_ref;
  int ok = 0, total = 0, agree = 0, paired = 0;
  std::map<std::string, std::pair<std::int64_t, std::int64_t>> stage_io;
  std::map<std::string, double> stage_ms;
  std::map<std::string, int> failed_at;                 // "robot task: stage" -> plans
  std::map<std::string, std::pair<int, int>> by_robot;  // robot -> (ok, plans)
  std::string solver;
  for (const Case& c : cases) {
    const world::Scene scene = world::loadScene(dataDir() / c.scene);
    perspective::PerspectiveEngine engine(scene);
    engine.computeAll();
    // One affordance evaluator per scene: its grown maps are shared by every plan on it.
    affordance::TaskEvaluator places = placeEvaluator(engine, *scene.findEntity(c.object));
    for (TaskType t : kAllTasks) {
      for (int s = 0; s < opt.seeds; ++s) {
        PlanRequest req;
        req.task = t;
        req.object = *scene.findEntity(c.object);
        req.performer = *scene.findAgent(c.robot);
        req.target = *scene.findAgent(c.human);
        req.seed = static_cast<std::uint64_t>(s + 1);
        req.deadline_ms = opt.deadline_ms;
        const Plan p = planTask(engine, req, defaultTaskSet(), defaultPlannerParams(), &places);
        ++total;
        ok += p.outcome.ok();
        solver = p.ik_solver;
        by_robot[c.robot].first += p.outcome.ok();
        ++by_robot[c.robot].second;
        if (!p.outcome.ok() && !p.outcome.failures.empty())
          ++failed_at[c.robot + " " + taskName(t) + ": " + p.outcome.failures.front().stage];
        staged_ms.push_back(p.ms);
        for (const StageStats& st : p.stages) {
          stage_io[st.name].first += st.in;
          stage_io[st.name].second += st.out;
          stage_ms[st.name] += st.ms;
        }
        nlohmann::json run = {{"scene", scene.name},
                              {"robot", c.robot},
                              {"task", taskName(t)},
                              {"seed", req.seed},
                              {"ok", p.outcome.ok()},
                              {"ms", p.ms},
                              {"failure", p.outcome.ok() ? "" : p.outcome.summary()}};
        if (s < opt.reference_seeds) {
          req.naive_order = true;
          const Plan r = planTask(engine, req, defaultTaskSet(), defaultPlannerParams(), &places);
          run["reference_ms"] = r.ms;
          run["reference_ok"] = r.outcome.ok();
          ++paired;
          agree += r.outcome.ok() == p.outcome.ok();
          paired_staged.push_back(p.ms);
          paired_ref.push_back(r.ms);
        }
        runs.push_back(run);
      }
    }
  }
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& [name, io] : stage_io)
    stages.push_back({{"name", name}, {"in", io.first}, {"out", io.second}, {"ms", stage_ms[name]}});
  double sum_s = 0, sum_r = 0;
  for (double v : paired_staged) sum_s += v;
  for (double v : paired_ref) sum_r += v;
  nlohmann::json robots = nlohmann::json::object();
  for (const auto& [r, n] : by_robot)
    robots[r] = {{"ok", n.first}, {"plans", n.second}, {"success_rate", n.second ? double(n.first) / n.second : 0.0}};
  return {{"runs", runs},
          {"ik_solver", solver},
          {"robots", robots},
          {"failed_at", failed_at},
          {"plans", total},
          {"success_rate", total ? static_cast<double>(ok) / total : 0.0},
          {"median_ms", percentile(staged_ms, 0.5)},
          {"p95_ms", percentile(staged_ms, 0.95)},
          {"max_ms", percentile(staged_ms, 1.0)},
          {"stages", stages},
          {"reference",
           {{"plans", paired},
            {"verdicts_agree", agree},
            {"staged_total_ms", sum_s},
            {"reference_total_ms", sum_r},
            {"median_staged_ms", percentile(paired_staged, 0.5)},
            {"median_reference_ms", percentile(paired_ref, 0.5)},
            {"ratio", sum_s > 0 ? sum_r / sum_s : 0.0}}}};
}

}  // namespace manava::manipulation
