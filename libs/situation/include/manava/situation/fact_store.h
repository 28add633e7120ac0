// The fact store: current facts of every owner, their closed history, the change log and events.
// Detectors replace the facts of one (owner, predicate, subject) group at a time; the store diffs
// old against new, so only real changes reach the log.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "manava/situation/fact.h"

namespace manava::situation {

/// Query filter: empty strings match anything; `at` (if set) selects what held at that time.
struct FactQuery {
  std::string owner, subject, predicate, target;
  std::optional<double> at;
};

class FactStore {
 public:
  /// Replaces the facts of (owner, predicate, subject) by `now` at time t. Facts whose value,
  /// confidence or details differ close and reopen; missing ones close (until = t).
  /// @returns the number of changes logged.
  int replaceGroup(const std::string& owner, const std::string& predicate, const std::string& subject,
                   const std::vector<Assertion>& now, double t);
  /// Sets one whole fact (beliefs copy facts with their own since/stale flags); logs a change when
  /// the value differs. Returns true when something changed.
  bool put(const Fact& f, double t);
  /// Closes one fact at t. Returns true when it held.
  bool retract(const FactKey& key, double t);

  /// Currently held facts of one (owner, predicate, subject) group.
  std::vector<const Fact*> group(const std::string& owner, const std::string& predicate,
                                 const std::string& subject) const;
  const Fact* find(const FactKey& key) const;
  /// Current (or at `q.at`, historical) facts matching q, in key order.
  std::vector<Fact> query(const FactQuery& q) const;
  /// Every held fact of every owner.
  const std::map<FactKey, Fact>& current() const { return current_; }

  const std::vector<Change>& changes() const { return changes_; }
  const std::vector<Fact>& history() const { return history_; }
  const std::vector<Event>& events() const { return events_; }
  void addEvent(Event e) { events_.push_back(std::move(e)); }
  /// Mutable access for belief bookkeeping (stale flags, last_seen) that is not a value change.
  Fact* findMutable(const FactKey& key);

 private:
  void close(std::map<FactKey, Fact>::iterator it, double t);
  std::map<FactKey, Fact> current_;
  std::vector<Fact> history_;  ///< closed facts, in closing order
  std::vector<Change> changes_;
  std::vector<Event> events_;
};

}  // namespace manava::situation
