// JSON and text views of an assessment (see report.h).
#include "manava/situation/report.h"

#include <cstdio>

namespace manava::situation {
namespace {

using nlohmann::json;

json valueJson(const FactValue& v) {
  if (const bool* b = std::get_if<bool>(&v)) return *b;
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  return std::get<double>(v);
}
json orNull(const std::string& s) { return s.empty() ? json() : json(s); }

}  // namespace

json factJson(const Fact& f) {
  json j = {{"subject", f.key.subject},
            {"predicate", f.key.predicate},
            {"target", orNull(f.key.target)},
            {"value", valueJson(f.value)},
            {"confidence", f.confidence},
            {"owner", f.key.owner},
            {"since", f.since},
            {"until", f.holds() ? json() : json(f.until)}};
  if (!f.key.part.empty()) j["part"] = f.key.part;
  if (!f.details.empty()) j["details"] = f.details;
  if (f.key.owner != kRobotOwner) {
    j["stale"] = f.stale;
    j["last_seen"] = f.last_seen;
  }
  return j;
}

json factsReport(const SituationAssessor& sa, const ReportRequest& req) {
  const FactStore& st = sa.store();
  json facts = json::array(), changes = json::array(), events = json::array(), div = json::array();
  FactQuery q;
  q.owner = req.owner;
  q.at = req.at;
  for (const Fact& f : st.query(q)) facts.push_back(factJson(f));
  for (const Change& c : st.changes()) {
    if (!req.owner.empty() && c.key.owner != req.owner) continue;
    if (req.at && c.t > *req.at) continue;
    json j = {{"t", c.t},
              {"owner", c.key.owner},
              {"subject", c.key.subject},
              {"predicate", c.key.predicate},
              {"target", orNull(c.key.target)},
              {"old", c.had_old ? valueJson(c.old_value) : json()},
              {"new", c.has_new ? valueJson(c.new_value) : json()}};
    if (!c.key.part.empty()) j["part"] = c.key.part;
    changes.push_back(std::move(j));
  }
  for (const Event& e : st.events()) {
    if (req.at && e.t > *req.at) continue;
    json j = {{"t", e.t}, {"kind", eventKindName(e.kind)}, {"subject", e.subject}};
    if (!e.part.empty()) j["part"] = e.part;
    events.push_back(std::move(j));
  }
  for (const Divergence& d : sa.divergences()) {
    if (!req.owner.empty() && d.agent != req.owner) continue;
    div.push_back({{"agent", d.agent},
                   {"subject", d.subject},
                   {"fact", d.fact},
                   {"believed", d.believed},
                   {"actual", d.actual},
                   {"last_seen", d.last_seen}});
  }
  return {{"scene", sa.scene().name},
          {"t", req.at ? *req.at : sa.time()},
          {"facts", facts},
          {"changes", changes},
          {"events", events},
          {"divergences", div},
          {"params", situationParamsJson(sa.params())}};
}

std::string factsText(const json& r) {
  std::string s;
  char buf[512];
  auto fact = [](const json& f) {
    std::string t = f["predicate"].get<std::string>() + "(" + f["subject"].get<std::string>();
    if (f.contains("part")) t += "." + f["part"].get<std::string>();
    if (!f["target"].is_null()) t += ", " + f["target"].get<std::string>();
    t += ")";
    if (!(f["value"].is_boolean() && f["value"].get<bool>()))
      t += " = " + (f["value"].is_string() ? f["value"].get<std::string>() : f["value"].dump());
    return t;
  };
  if (!r["changes"].empty()) {
    s += "timeline:\n";
    for (const auto& c : r["changes"]) {
      json f = c;
      f["value"] = c["new"].is_null() ? c["old"] : c["new"];
      std::snprintf(buf, sizeof buf, "  %7.2f  %-6s %s %s\n", c["t"].get<double>(),
                    c["new"].is_null()   ? "stop"
                    : c["old"].is_null() ? "start"
                                         : "change",
                    c["owner"].get<std::string>().c_str(), fact(f).c_str());
      s += buf;
    }
  }
  if (!r["events"].empty()) {
    s += "events:\n";
    for (const auto& e : r["events"]) {
      std::snprintf(buf, sizeof buf, "  %7.2f  %s %s%s\n", e["t"].get<double>(), e["kind"].get<std::string>().c_str(),
                    e["subject"].get<std::string>().c_str(),
                    e.contains("part") ? ("." + e["part"].get<std::string>()).c_str() : "");
      s += buf;
    }
  }
  std::snprintf(buf, sizeof buf, "facts at t = %.2f:\n", r["t"].get<double>());
  s += buf;
  for (const auto& f : r["facts"]) {
    std::snprintf(buf, sizeof buf, "  %-6s %s  (since %.2f%s)\n", f["owner"].get<std::string>().c_str(),
                  fact(f).c_str(), f["since"].get<double>(), f.value("stale", false) ? ", stale" : "");
    s += buf;
  }
  if (!r["divergences"].empty()) {
    s += "divergences:\n";
    for (const auto& d : r["divergences"]) {
      std::string b, a;
      for (const auto& x : d["believed"]) b += (b.empty() ? "" : ", ") + x.get<std::string>();
      for (const auto& x : d["actual"]) a += (a.empty() ? "" : ", ") + x.get<std::string>();
      std::snprintf(buf, sizeof buf, "  %s believes %s; actually %s (last seen %.2f)\n",
                    d["agent"].get<std::string>().c_str(), b.c_str(), a.empty() ? "nothing" : a.c_str(),
                    d["last_seen"].get<double>());
      s += buf;
    }
  }
  return s;
}

}  // namespace manava::situation
