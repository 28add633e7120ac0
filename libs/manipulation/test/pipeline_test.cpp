// The staged search framework on integer candidates: order, counts, the emptying stage, deadlines.
#include "manava/manipulation/pipeline.h"

#include <gtest/gtest.h>

namespace manava::manipulation {
namespace {

Pipeline<int> digits(int threshold) {
  Pipeline<int> p;
  p.add("numbers", StageKind::kGenerator, [](const int&, StageSink<int>& s) {
    for (int i = 0; i < 10; ++i) s.pass(i);
  });
  p.add("even", StageKind::kFilter, [](const int& c, StageSink<int>& s) {
    if (c % 2)
      s.reject("odd");
    else
      s.pass(c);
  });
  p.add("large", StageKind::kFilter, [threshold](const int& c, StageSink<int>& s) {
    if (c < threshold)
      s.reject("below threshold");
    else
      s.pass(c);
  });
  return p;
}

TEST(Pipeline, DepthFirstFindsTheFirstCandidateInGeneratorOrder) {
  Pipeline<int> p = digits(5);
  const SearchResult<int> r = p.run(0, Deadline::never());
  ASSERT_TRUE(r.solution);
  EXPECT_EQ(*r.solution, 6);
  EXPECT_EQ(r.outcome.status, Status::kExact);
  // numbers ran once and produced 10; even saw 0..6 (7 inputs), passed 0, 2, 4, 6.
  EXPECT_EQ(r.stages[0].in, 1);
  EXPECT_EQ(r.stages[0].out, 10);
  EXPECT_EQ(r.stages[1].in, 7);
  EXPECT_EQ(r.stages[1].out, 4);
  EXPECT_EQ(r.stages[1].rejected.at("odd"), 3);
  EXPECT_EQ(r.stages[2].in, 4);
  EXPECT_EQ(r.stages[2].rejected.at("below threshold"), 3);
}

TEST(Pipeline, FailureNamesTheStageThatEmptiedTheSearchWithCounts) {
  Pipeline<int> p = digits(100);
  const SearchResult<int> r = p.run(0, Deadline::never());
  EXPECT_FALSE(r.solution);
  EXPECT_EQ(r.outcome.status, Status::kInfeasible);
  ASSERT_EQ(r.outcome.failures.size(), 1u);
  const FailureRecord& f = r.outcome.failures.front();
  EXPECT_EQ(f.stage, "large");
  EXPECT_EQ(f.counts.at("in"), 5);
  EXPECT_EQ(f.counts.at("below threshold"), 5);
  EXPECT_NE(f.message.find("0 of 5"), std::string::npos) << f.message;
  // Exhaustive: every generated candidate reached the filters.
  EXPECT_EQ(r.stages[1].in, 10);
  ASSERT_TRUE(r.deepest);
  EXPECT_EQ(r.deepest_stage, 1);
}

TEST(Pipeline, ExpiredDeadlineFailsAsDeadline) {
  Pipeline<int> p = digits(5);
  const Deadline d = Deadline::in(10.0);
  d.cancel();
  const SearchResult<int> r = p.run(0, d);
  EXPECT_FALSE(r.solution);
  EXPECT_EQ(r.outcome.status, Status::kTimeout);
  ASSERT_FALSE(r.outcome.failures.empty());
  EXPECT_EQ(r.outcome.failures.front().stage, "deadline");
}

TEST(Pipeline, StageTimesExcludeTheirChildren) {
  Pipeline<int> p;
  p.add("gen", StageKind::kGenerator, [](const int&, StageSink<int>& s) { s.pass(1); });
  p.add("slow", StageKind::kFilter, [](const int& c, StageSink<int>& s) {
    const Stopwatch w;
    while (w.elapsedMs() < 20) {
    }
    s.pass(c);
  });
  const SearchResult<int> r = p.run(0, Deadline::never());
  EXPECT_LT(r.stages[0].ms, 5.0);
  EXPECT_GE(r.stages[1].ms, 20.0);
}

}  // namespace
}  // namespace manava::manipulation
