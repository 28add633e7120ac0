// A staged search in the manner of MoveIt Task Constructor, specialised to the depth-first
// constraint hierarchy of thesis ch. 7 (§2.4–2.5 of the spec): each stage takes one partial
// candidate and yields its children (a generator yields many, a filter keeps or rejects, a
// connecting stage adds a motion between two states). Every rejection is counted with its reason,
// every stage keeps in / out / exclusive time, and when the search empties the first stage that
// produced nothing is named with its counts.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "manava/core/deadline.h"
#include "manava/core/status.h"

namespace manava::manipulation {

enum class StageKind : std::uint8_t { kGenerator, kFilter, kConnecting };
const char* stageKindName(StageKind k);

/// Counters of one stage over a whole search.
struct StageStats {
  std::string name;
  StageKind kind = StageKind::kFilter;
  std::int64_t in = 0;                           ///< candidates the stage was given
  std::int64_t out = 0;                          ///< children it passed on
  double ms = 0.0;                               ///< time inside the stage (children excluded)
  std::map<std::string, std::int64_t> rejected;  ///< reason -> count
  std::string last_detail;                       ///< a detail line of the last rejection (for messages)
  std::string emptied_by;                        ///< the constraint that left nothing, when a stage knows it
};

/// Where a stage reports what it did with one input.
template <class C>
class StageSink {
 public:
  explicit StageSink(std::vector<C>& children, StageStats& stats) : children_(children), stats_(stats) {}
  void pass(C c) { children_.push_back(std::move(c)); }
  /// Counts one rejected candidate under `reason` ("collides with table", "ik failed").
  void reject(const std::string& reason, std::int64_t n = 1) {
    if (n > 0) stats_.rejected[reason] += n;
  }
  void detail(std::string line) { stats_.last_detail = std::move(line); }
  /// Names the constraint that removed the last candidates (a generator filtering a set in steps).
  void emptiedBy(const std::string& reason) {
    if (stats_.emptied_by.empty()) stats_.emptied_by = reason;
  }

 private:
  std::vector<C>& children_;
  StageStats& stats_;
};

/// One stage over candidates of type C.
template <class C>
class Stage {
 public:
  virtual ~Stage() = default;
  virtual std::string name() const = 0;
  virtual StageKind kind() const = 0;
  /// Children of `c` in the order they should be tried (best first).
  virtual void expand(const C& c, StageSink<C>& sink) = 0;
};

/// A stage from a lambda (small stages need no class).
template <class C>
class LambdaStage final : public Stage<C> {
 public:
  using Fn = std::function<void(const C&, StageSink<C>&)>;
  LambdaStage(std::string name, StageKind kind, Fn fn) : name_(std::move(name)), kind_(kind), fn_(std::move(fn)) {}
  std::string name() const override { return name_; }
  StageKind kind() const override { return kind_; }
  void expand(const C& c, StageSink<C>& sink) override { fn_(c, sink); }

 private:
  std::string name_;
  StageKind kind_;
  Fn fn_;
};

/// Result of a pipeline run.
template <class C>
struct SearchResult {
  Outcome outcome;
  std::optional<C> solution;  ///< the first candidate that passed every stage
  std::optional<C> deepest;   ///< the deepest partial candidate reached (best partial result)
  int deepest_stage = -1;     ///< index of the last stage `deepest` passed
  std::vector<StageStats> stages;
};

/// The first stage (in order) that received candidates and passed none: the one that emptied the
/// search. -1 when every stage passed something (cannot happen for a failed search) or none ran.
int emptyingStage(const std::vector<StageStats>& stages);
/// "grasps [wrist toward human]: 0 of 64 passed; rejected: collides with box 40, no compatible human grasp 24".
FailureRecord describeEmptyStage(const StageStats& s);

/// Runs stages depth first: the children of stage i are tried one by one through stage i+1 …, the
/// search stops at the first candidate that passes the last stage. Exhaustive over the discrete
/// space when no solution exists. The deadline is checked before every expansion.
template <class C>
class Pipeline {
 public:
  void add(std::unique_ptr<Stage<C>> s) { stages_.push_back(std::move(s)); }
  void add(std::string name, StageKind kind, typename LambdaStage<C>::Fn fn) {
    stages_.push_back(std::make_unique<LambdaStage<C>>(std::move(name), kind, std::move(fn)));
  }
  std::size_t size() const { return stages_.size(); }

  SearchResult<C> run(const C& root, const Deadline& deadline) {
    SearchResult<C> r;
    r.stages.resize(stages_.size());
    for (std::size_t i = 0; i < stages_.size(); ++i) {
      r.stages[i].name = stages_[i]->name();
      r.stages[i].kind = stages_[i]->kind();
    }
    bool timed_out = false;
    search(0, root, deadline, r, timed_out);
    if (r.solution) {
      r.outcome.status = Status::kExact;
    } else if (timed_out) {
      r.outcome.status = Status::kTimeout;
      FailureRecord f;
      f.stage = "deadline";
      const std::string at = r.deepest_stage >= 0 ? r.stages[r.deepest_stage].name : std::string("start");
      f.message = "deadline passed during the search; deepest partial candidate passed stage '" + at + "'";
      f.counts["deepest_stage"] = r.deepest_stage;
      r.outcome.failures.push_back(std::move(f));
    } else {
      r.outcome.status = Status::kInfeasible;
      const int e = emptyingStage(r.stages);
      if (e >= 0) r.outcome.failures.push_back(describeEmptyStage(r.stages[e]));
    }
    return r;
  }

 private:
  // Returns true when a solution was found (stop everything).
  bool search(std::size_t i, const C& c, const Deadline& deadline, SearchResult<C>& r, bool& timed_out) {
    if (i == stages_.size()) {
      r.solution = c;
      return true;
    }
    if (deadline.expired()) {
      timed_out = true;
      return true;
    }
    StageStats& st = r.stages[i];
    std::vector<C> children;
    StageSink<C> sink(children, st);
    ++st.in;
    const Stopwatch watch;
    stages_[i]->expand(c, sink);
    st.ms += watch.elapsedMs();
    st.out += static_cast<std::int64_t>(children.size());
    if (!children.empty() && static_cast<int>(i) > r.deepest_stage) {
      r.deepest_stage = static_cast<int>(i);
      r.deepest = children.front();
    }
    for (const C& child : children)
      if (search(i + 1, child, deadline, r, timed_out)) return true;
    return false;
  }

  std::vector<std::unique_ptr<Stage<C>>> stages_;
};

}  // namespace manava::manipulation
