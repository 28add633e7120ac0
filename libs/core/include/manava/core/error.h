// Errors of manava: bad input (InputError, tier 1) and always-on invariant checks (tier 3).
// Reasoner and planner outcomes are never exceptions; they are status values (see status.h: Status, FailureRecord,
// Outcome).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace manava {

/// Where in an input file something was found. Lines and columns are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

/// One problem of a user-provided input (scene, URDF, map, stream, CLI argument).
/// `key` is a dotted path into the document (`objects[2].shape.box`), `expected` says what
/// would have been accepted and `got` what was there.
struct InputIssue {
  SourceLocation where;
  std::string key;
  std::string expected;
  std::string got;

  /// "file:line:col: key 'a.b': expected X, got Y" — the one format every app prints.
  std::string format() const;
};

/// Thrown by loaders for bad input. Holds every issue found (validation collects them all,
/// like MTC's InitStageException); what() is the first issue, `issues()` has the rest.
/// Caught only in apps, which print it and exit with code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(InputIssue issue);
  explicit InputError(std::vector<InputIssue> issues);

  const std::vector<InputIssue>& issues() const { return issues_; }
  /// All issues, one per line.
  std::string formatAll() const;

 private:
  std::vector<InputIssue> issues_;
};

/// Collects issues during validation, then throws them together.
class IssueCollector {
 public:
  void add(InputIssue issue) { issues_.push_back(std::move(issue)); }
  bool empty() const { return issues_.empty(); }
  std::size_t size() const { return issues_.size(); }
  /// Throws InputError with every collected issue, if any.
  void throwIfAny() const;

 private:
  std::vector<InputIssue> issues_;
};

namespace detail {
[[noreturn]] void demandFailed(const char* expr, const char* file, int line, const std::string& msg);
}  // namespace detail

}  // namespace manava

/// Always-on invariant check: a failure is a bug in manava, so it aborts with file:line.
#define MANAVA_DEMAND(cond, msg)                                                   \
  do {                                                                             \
    if (!(cond)) ::manava::detail::demandFailed(#cond, __FILE__, __LINE__, (msg)); \
  } while (false)

#ifdef NDEBUG
#define MANAVA_ASSERT(cond) ((void)0)
#else
#define MANAVA_ASSERT(cond) MANAVA_DEMAND(cond, "assertion")
#endif
