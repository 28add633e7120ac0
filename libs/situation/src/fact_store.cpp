// The fact store (see fact_store.h).
#include "manava/situation/fact_store.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace manava::situation {

std::string valueText(const FactValue& v) {
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::get<double>(v));
  return buf;
}

std::string FactKey::text() const {
  std::string s = predicate + "(" + subject;
  if (!part.empty()) s += "." + part;
  if (!target.empty()) s += ", " + target;
  return s + ")";
}

const char* eventKindName(Event::Kind k) {
  switch (k) {
    case Event::Kind::kAppear: return "appear";
    case Event::Kind::kDisappear: return "disappear";
    case Event::Kind::kStartMoving: return "startMoving";
    case Event::Kind::kStopMoving: return "stopMoving";
  }
  return "?";
}

namespace {
bool sameBody(const Fact& f, const Assertion& a) {
  return f.value == a.value && std::abs(f.confidence - a.confidence) < 1e-9 && f.details == a.details;
}
template <class Map>
auto groupBegin(Map& m, const std::string& owner, const std::string& subject, const std::string& predicate) {
  return m.lower_bound(FactKey{owner, subject, predicate, "", ""});
}
bool inGroup(const FactKey& k, const std::string& owner, const std::string& predicate, const std::string& subject) {
  return k.owner == owner && k.subject == subject && k.predicate == predicate;
}
}  // namespace

void FactStore::close(std::map<FactKey, Fact>::iterator it, double t) {
  Fact f = std::move(it->second);
  f.until = t;
  changes_.push_back(Change{f.key, true, false, f.value, {}, t});
  history_.push_back(std::move(f));
  current_.erase(it);
}

int FactStore::replaceGroup(const std::string& owner, const std::string& predicate, const std::string& subject,
                            const std::vector<Assertion>& now, double t) {
  int n = 0;
  // Close what is no longer asserted (or asserted differently).
  for (auto it = groupBegin(current_, owner, subject, predicate);
       it != current_.end() && inGroup(it->first, owner, predicate, subject);) {
    const Assertion* match = nullptr;
    for (const Assertion& a : now)
      if (a.target == it->first.target && a.part == it->first.part) match = &a;
    if (match && sameBody(it->second, *match)) {
      ++it;
      continue;
    }
    auto next = std::next(it);
    if (match) {  // value change: log one change old -> new, reopen below
      Fact f = std::move(it->second);
      f.until = t;
      changes_.push_back(Change{f.key, true, true, f.value, match->value, t});
      history_.push_back(std::move(f));
      current_.erase(it);
      Fact g;
      g.key = FactKey{owner, subject, predicate, match->target, match->part};
      g.value = match->value;
      g.confidence = match->confidence;
      g.details = match->details;
      g.since = t;
      current_.emplace(g.key, std::move(g));
      ++n;
      it = next;
      continue;
    }
    close(it, t);
    ++n;
    it = next;
  }
  for (const Assertion& a : now) {
    FactKey k{owner, subject, predicate, a.target, a.part};
    if (current_.count(k)) continue;
    Fact f;
    f.key = k;
    f.value = a.value;
    f.confidence = a.confidence;
    f.details = a.details;
    f.since = t;
    changes_.push_back(Change{k, false, true, {}, a.value, t});
    current_.emplace(std::move(k), std::move(f));
    ++n;
  }
  return n;
}

bool FactStore::put(const Fact& f, double t) {
  auto it = current_.find(f.key);
  if (it != current_.end()) {
    if (it->second.value == f.value && it->second.details == f.details) {
      it->second.stale = f.stale;
      it->second.last_seen = f.last_seen;
      return false;
    }
    Fact old = std::move(it->second);
    old.until = t;
    changes_.push_back(Change{f.key, true, true, old.value, f.value, t});
    history_.push_back(std::move(old));
    it->second = f;
    it->second.since = t;
    it->second.until = kOpen;
    return true;
  }
  Fact g = f;
  g.since = t;
  g.until = kOpen;
  changes_.push_back(Change{f.key, false, true, {}, f.value, t});
  current_.emplace(f.key, std::move(g));
  return true;
}

bool FactStore::retract(const FactKey& key, double t) {
  auto it = current_.find(key);
  if (it == current_.end()) return false;
  close(it, t);
  return true;
}

std::vector<const Fact*> FactStore::group(const std::string& owner, const std::string& predicate,
                                          const std::string& subject) const {
  std::vector<const Fact*> out;
  for (auto it = groupBegin(current_, owner, subject, predicate);
       it != current_.end() && inGroup(it->first, owner, predicate, subject); ++it)
    out.push_back(&it->second);
  return out;
}

const Fact* FactStore::find(const FactKey& key) const {
  auto it = current_.find(key);
  return it == current_.end() ? nullptr : &it->second;
}

Fact* FactStore::findMutable(const FactKey& key) {
  auto it = current_.find(key);
  return it == current_.end() ? nullptr : &it->second;
}

std::vector<Fact> FactStore::query(const FactQuery& q) const {
  auto match = [&](const Fact& f) {
    return (q.owner.empty() || f.key.owner == q.owner) && (q.subject.empty() || f.key.subject == q.subject) &&
           (q.predicate.empty() || f.key.predicate == q.predicate) && (q.target.empty() || f.key.target == q.target);
  };
  std::vector<Fact> out;
  for (const auto& [k, f] : current_)
    if (match(f) && (!q.at || f.since <= *q.at)) out.push_back(f);
  if (q.at)
    for (const Fact& f : history_)
      if (match(f) && f.holdsAt(*q.at)) out.push_back(f);
  std::sort(out.begin(), out.end(), [](const Fact& a, const Fact& b) { return a.key < b.key; });
  return out;
}

}  // namespace manava::situation
