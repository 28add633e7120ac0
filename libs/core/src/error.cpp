#include "manava/core/error.h"

#include <cstdio>
#include <cstdlib>

namespace manava {

std::string InputIssue::format() const {
  std::string out = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line > 0) {
    out += ":" + std::to_string(where.line);
    if (where.column > 0) out += ":" + std::to_string(where.column);
  }
  out += ": ";
  if (!key.empty()) out += "key '" + key + "': ";
  out += "expected " + expected;
  if (!got.empty()) out += ", got " + got;
  return out;
}

InputError::InputError(InputIssue issue) : InputError(std::vector<InputIssue>{std::move(issue)}) {}

InputError::InputError(std::vector<InputIssue> issues)
    : std::runtime_error(issues.empty() ? std::string("input error") : issues.front().format()),
      issues_(std::move(issues)) {}

std::string InputError::formatAll() const {
  std::string out;
  for (const auto& issue : issues_) {
    if (!out.empty()) out += '\n';
    out += issue.format();
  }
  return out;
}

void IssueCollector::throwIfAny() const {
  if (!issues_.empty()) throw InputError(issues_);
}

namespace detail {
void demandFailed(const char* expr, const char* file, int line, const std::string& msg) {
  std::fprintf(stderr, "manava: internal error at %s:%d: %s (%s)\n", file, line, msg.c_str(), expr);
  std::abort();
}
}  // namespace detail

}  // namespace manava
