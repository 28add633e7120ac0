// Composable deadlines for planners and reasoners (after OMPL's PlannerTerminationCondition).
#pragma once

#include <atomic>
#include <chrono>
#include <limits>
#include <memory>

namespace manava {

/// A point in time after which work should stop, optionally combined with a shared cancel flag.
/// Cheap to copy and to query; `expired()` is safe to call from a hot loop every few iterations.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never expires unless cancelled.
  static Deadline never() { return Deadline(Clock::time_point::max()); }
  /// Expires `seconds` from now.
  static Deadline in(double seconds) {
    return Deadline(Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)));
  }

  explicit Deadline(Clock::time_point at) : at_(at), cancel_(std::make_shared<std::atomic<bool>>(false)) {}

  bool expired() const { return cancel_->load(std::memory_order_relaxed) || Clock::now() >= at_; }
  /// Cancels this deadline and every copy of it.
  void cancel() const { cancel_->store(true, std::memory_order_relaxed); }
  /// The earlier of the two; cancelling either cancels the result only through its own flag.
  Deadline earliest(const Deadline& other) const { return at_ <= other.at_ ? *this : other; }
  double secondsLeft() const {
    if (at_ == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
    return std::chrono::duration<double>(at_ - Clock::now()).count();
  }

 private:
  Clock::time_point at_;
  std::shared_ptr<std::atomic<bool>> cancel_;
};

/// Wall-clock stopwatch in milliseconds, for the timing_ms blocks of result JSON.
class Stopwatch {
 public:
  Stopwatch() : start_(Deadline::Clock::now()) {}
  double elapsedMs() const {
    return std::chrono::duration<double, std::milli>(Deadline::Clock::now() - start_).count();
  }
  void reset() { start_ = Deadline::Clock::now(); }

 private:
  Deadline::Clock::time_point start_;
};

}  // namespace manava
