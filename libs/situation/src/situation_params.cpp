// Reading SituationParams from YAML: the field lists in situation_params.h do the work; the two
// lists (belief predicates, detectors) are read here, as the params facility has no list type.
#include "manava/situation/situation_params.h"

#include "manava/core/file_io.h"
#include "manava/core/yaml_input.h"
#include "manava/situation/detector.h"

namespace manava::situation {
namespace {

std::vector<std::string> strings(const YamlValue& v) {
  if (!v.isSequence()) v.fail("a list of names", v.describe());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(v[i].asString());
  return out;
}

std::string number(double x) { return params::detail::formatNumber(x); }

}  // namespace

std::vector<std::string> SituationParams::validate() const {
  std::vector<std::string> bad = params::validate(*this);
  const ProxemicZones& z = agents.proxemics;
  if (!(z.intimate <= z.personal && z.personal <= z.social))
    bad.push_back("agents.proxemics: expected intimate <= personal <= social, got " + number(z.intimate) + ", " +
                  number(z.personal) + ", " + number(z.social));
  for (const std::string& d : detectors)
    if (!findDetector(d))
      bad.push_back("detectors: expected a registered detector (" + detectorNames() + "), got " + d);
  return bad;
}

SituationParams loadSituationParams(const std::filesystem::path& file) {
  const YamlValue root = loadYamlFile(file);
  SituationParams p;
  if (root.isNull()) return p;
  if (!root.isMap()) root.fail("a mapping of parameters", root.describe());
  root.allowOnly({"motion", "objects", "directions", "agents", "beliefs", "detectors"});
  IssueCollector issues;
  if (auto m = root.find("motion")) params::detail::readFields(*m, p.motion, issues);
  if (auto m = root.find("objects")) params::detail::readFields(*m, p.objects, issues);
  if (auto m = root.find("directions")) params::detail::readFields(*m, p.directions, issues);
  if (auto m = root.find("agents")) {
    params::detail::readFields(*m, p.agents, issues);
    const ProxemicZones& z = p.agents.proxemics;
    if (auto zn = m->find("proxemics"); zn && !(z.intimate <= z.personal && z.personal <= z.social))
      issues.add(zn->issue("intimate <= personal <= social",
                           number(z.intimate) + ", " + number(z.personal) + ", " + number(z.social)));
  }
  if (auto b = root.find("beliefs")) {
    if (!b->isMap()) b->fail("a mapping of parameters", b->describe());
    b->allowOnly({"predicates", "learn_from_absence", "absence_view_fraction"});
    if (auto pr = b->find("predicates")) p.beliefs.predicates = strings(*pr);
    BeliefParams::fields(p.beliefs, [&](const char* key, auto& field, const auto&... spec) {
      if (auto v = b->find(key)) params::detail::readAny(*v, field, issues, spec...);
    });
  }
  if (auto d = root.find("detectors")) {
    for (const std::string& name : strings(*d)) p.detectors.push_back(name);
    for (std::size_t i = 0; i < d->size(); ++i)
      if (!findDetector(p.detectors[i]))
        issues.add((*d)[i].issue("a registered detector (" + detectorNames() + ")", "'" + p.detectors[i] + "'"));
  }
  issues.throwIfAny();
  return p;
}

const SituationParams& defaultSituationParams() {
  static const SituationParams p = loadSituationParams(dataDir() / "situation" / "situation.yaml");
  return p;
}

nlohmann::json situationParamsJson(const SituationParams& p) {
  nlohmann::json j = params::toJson(p);
  j["beliefs"]["predicates"] = p.beliefs.predicates;
  j["detectors"] = p.detectors;
  return j;
}

}  // namespace manava::situation
