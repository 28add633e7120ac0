// Situation assessment over time (see assessor.h).
#include "manava/situation/assessor.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <set>

#include "manava/perspective/perspective_engine.h"
#include "manava/situation/scene_geometry.h"

namespace manava::situation {
namespace {

double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// "isIn(grey_tape, box)=lyingInside"; booleans that hold print as the bare fact.
std::string factText(const Fact& f) {
  const bool plain = f.value == FactValue(true);
  return f.key.text() + (plain ? "" : "=" + valueText(f.value));
}

}  // namespace

SituationAssessor::SituationAssessor(world::Scene& scene, const SituationParams& params, AssessorOptions options)
    : scene_(scene), params_(params), options_(options) {
  if (options_.perspective) engine_ = std::make_unique<perspective::PerspectiveEngine>(scene_);
  geometry_ = std::make_unique<SceneGeometry>(scene_, params_);
  if (params_.detectors.empty()) {
    for (const DetectorSpec& d : detectorRegistry()) detectors_.emplace_back(d.name, d.make());
  } else {
    for (const std::string& n : params_.detectors) {
      const DetectorSpec* d = findDetector(n);
      MANAVA_DEMAND(d != nullptr, "unknown detector " + n);  // the params reader rejects these
      detectors_.emplace_back(n, d->make());
    }
  }
  for (std::size_t i = 0; i < scene_.entities().size(); ++i)
    revisions_.push_back(scene_.revision(EntityId(static_cast<EntityId::value_type>(i))));
  for (const auto& a : scene_.agents()) {
    last_q_.push_back(a.q);
    last_base_.push_back(a.X_WB);
  }
  touched_before_.resize(scene_.agents().size());
  seen_box_.assign(scene_.agents().size(), std::vector<Aabb>(scene_.entities().size()));
}

SituationAssessor::~SituationAssessor() = default;

FrameStats SituationAssessor::start(double t) {
  MANAVA_DEMAND(!started_, "start() called twice");
  started_ = true;
  t_ = t;
  const auto t0 = std::chrono::steady_clock::now();
  if (engine_) engine_->computeAll();
  const double pms = msSince(t0);
  FrameStats st = assess(t, true, std::vector<char>(scene_.entities().size(), 1), true);
  st.perspective_ms = pms;
  st.total_ms = msSince(t0);
  return st;
}

FrameStats SituationAssessor::step(const world::WorldFrame& frame, const std::string& stream_name) {
  if (!started_) start(frame.t);
  if (frame.t < t_)
    throw InputError(InputIssue{
        {stream_name, frame.line, 0}, "t", "a time not before " + std::to_string(t_), std::to_string(frame.t)});
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = threadCpuMs();
  world::applyFrame(scene_, frame, stream_name);
  // Issue 15: what changed comes from the scene's per-entity revisions, not from the frame's lists.
  std::vector<char> changed(scene_.entities().size(), 0);
  perspective::SceneChange change;
  for (std::size_t i = 0; i < changed.size(); ++i) {
    const EntityId e(static_cast<EntityId::value_type>(i));
    if (scene_.revision(e) == revisions_[i]) continue;
    revisions_[i] = scene_.revision(e);
    changed[i] = 1;
    const world::Entity& ent = scene_.entity(e);
    if (ent.kind != world::EntityKind::Agent) {
      change.moved_entities.push_back(e);
      continue;
    }
    const world::Agent& a = scene_.agent(ent.agent);
    const std::size_t ai = ent.agent.value();
    const auto& sem = a.model->semantics;
    const auto& kin = a.model->kinematics;
    bool head_only = a.X_WB.matrix() == last_base_[ai].matrix();
    for (int qi = 0; qi < a.q.size() && head_only; ++qi) {
      if (a.q[qi] == last_q_[ai][qi]) continue;
      const bool neck = (sem.neck_pan >= 0 && kin.joints[sem.neck_pan].q_index == qi) ||
                        (sem.neck_tilt >= 0 && kin.joints[sem.neck_tilt].q_index == qi);
      head_only = neck;
    }
    (head_only ? change.head_turned : change.moved_agents).push_back(ent.agent);
    last_q_[ai] = a.q;
    last_base_[ai] = a.X_WB;
  }
  const bool any = std::any_of(changed.begin(), changed.end(), [](char c) { return c != 0; });
  if (engine_) {
    if (options_.from_scratch) {
      // A fresh engine: a warm computeAll() after moves can differ from one (seen with the
      // benchmark stream; reported), and "from scratch" should mean it.
      engine_ = std::make_unique<perspective::PerspectiveEngine>(scene_);
      engine_->computeAll();
    } else if (any) {
      engine_->update(change);
    }
  }
  const double pms = msSince(t0);
  const double cpu_p = threadCpuMs();
  if (options_.from_scratch) std::fill(changed.begin(), changed.end(), 1);
  FrameStats st = assess(frame.t, options_.from_scratch, changed, any || options_.from_scratch);
  st.changed_entities =
      static_cast<int>(change.moved_entities.size() + change.moved_agents.size() + change.head_turned.size());
  st.perspective_ms = pms;
  st.total_ms = msSince(t0);
  st.facts_ms = st.total_ms - pms;
  st.cpu_ms = threadCpuMs() - cpu0;
  st.perspective_cpu_ms = cpu_p - cpu0;
  st.facts_cpu_ms = st.cpu_ms - st.perspective_cpu_ms;
  t_ = frame.t;
  return st;
}

FrameStats SituationAssessor::assess(double t, bool full, const std::vector<char>& changed, bool perspective_updated) {
  geometry_->update(scene_, changed);
  FrameContext ctx{scene_, engine_.get(), params_, *geometry_, store_, t, full, changed, perspective_updated};
  FactWriter out(store_, t);
  for (auto& [name, d] : detectors_) d->run(ctx, out);
  FrameStats st;
  st.t = t;
  st.groups_recomputed = out.groups();
  st.fact_changes = out.changes();
  if (ctx.anyChanged()) updateBeliefs(t);
  return st;
}

std::vector<std::string> SituationAssessor::believers() const {
  std::vector<std::string> out;
  for (const auto& a : scene_.agents())
    if (a.isHuman()) out.push_back(a.name);
  return out;
}

std::vector<std::string> SituationAssessor::perceivedBy(std::size_t ai) const {
  std::set<std::string> seen(touched_before_[ai].begin(), touched_before_[ai].end());
  const AgentId a(static_cast<AgentId::value_type>(ai));
  const world::Agent& ag = scene_.agent(a);
  for (std::size_t h = 0; h < ag.model->semantics.arms.size(); ++h)
    for (EntityId e : geometry_->contacts(a, static_cast<int>(h))) seen.insert(scene_.entity(e).name);
  for (std::size_t i = 0; i < scene_.entities().size(); ++i) {
    const EntityId e(static_cast<EntityId::value_type>(i));
    if (scene_.entity(e).kind == world::EntityKind::Agent) continue;
    // Without a perspective engine every agent sees everything; with one, No_Effort sight only.
    if (!engine_ || (engine_->agent(a).least.size() > i &&
                     engine_->leastEffort(a, e, perspective::Ability::kSee).effort == perspective::Effort::kNone))
      seen.insert(scene_.entity(e).name);
  }
  return {seen.begin(), seen.end()};
}

bool SituationAssessor::placeInView(std::size_t ai, const Aabb& box) const {
  if (!engine_ || box.empty()) return false;
  const perspective::WorkspaceGrid& grid = engine_->grid();
  const Bitset& seen = engine_->map(AgentId(static_cast<AgentId::value_type>(ai)), perspective::Ability::kSee,
                                    perspective::Effort::kNone);
  // The cells the box covers, shrunk by a millimetre so that a box resting on a cell boundary (an
  // object on a table top) does not claim the row of cells below it.
  std::array<int, 3> lo{}, hi{};
  const Vec3 eps = Vec3::Constant(1e-3);
  if (!grid.cellOf(box.min + eps, lo) || !grid.cellOf(box.max - eps, hi)) return false;
  int cells = 0, visible = 0;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        ++cells;
        visible += seen.test(grid.index(i, j, k)) ? 1 : 0;
      }
  return cells > 0 && visible >= params_.beliefs.absence_view_fraction * cells;
}

void SituationAssessor::updateBeliefs(double t) {
  for (std::size_t ai = 0; ai < scene_.agents().size(); ++ai) {
    const world::Agent& ag = scene_.agents()[ai];
    if (!ag.isHuman()) continue;
    const std::vector<std::string> seen = perceivedBy(ai);
    for (std::size_t ei = 0; ei < scene_.entities().size(); ++ei) {
      const world::Entity& ent = scene_.entities()[ei];
      if (ent.kind == world::EntityKind::Agent) continue;
      const bool perceived = std::binary_search(seen.begin(), seen.end(), ent.name);
      // Learning from absence: the agent looks at the place where it last perceived the object and
      // the object is not there, so its location beliefs no longer hold (it now does not know).
      const bool absent = !perceived && params_.beliefs.learn_from_absence && placeInView(ai, seen_box_[ai][ei]);
      if (perceived) seen_box_[ai][ei] = geometry_->hull(EntityId(static_cast<EntityId::value_type>(ei))).box;
      if (absent) seen_box_[ai][ei] = Aabb{};
      for (const std::string& pred : params_.beliefs.predicates) {
        if (perceived || absent) {
          std::vector<Assertion> now;
          if (perceived)
            for (const Fact* f : store_.group(kRobotOwner, pred, ent.name))
              now.push_back({ent.name, pred, f->key.target, f->key.part, f->value, f->confidence, f->details});
          store_.replaceGroup(ag.name, pred, ent.name, now, t);
        }
        for (const Fact* f : store_.group(ag.name, pred, ent.name)) {
          Fact* m = store_.findMutable(f->key);
          m->stale = !perceived;
          if (perceived) m->last_seen = t;
        }
      }
    }
    // What the hands touch now is perceived on the next frame too (the hand that let go knows).
    touched_before_[ai].clear();
    for (std::size_t h = 0; h < ag.model->semantics.arms.size(); ++h)
      for (EntityId e : geometry_->contacts(AgentId(static_cast<AgentId::value_type>(ai)), static_cast<int>(h)))
        touched_before_[ai].push_back(scene_.entity(e).name);
  }
}

std::vector<Divergence> SituationAssessor::divergences() const {
  std::vector<Divergence> out;
  for (const std::string& agent : believers()) {
    for (const world::Entity& ent : scene_.entities()) {
      if (ent.kind == world::EntityKind::Agent) continue;
      Divergence d{agent, ent.name, "", {}, {}, 0.0};
      for (const std::string& pred : params_.beliefs.predicates) {
        for (const Fact* f : store_.group(agent, pred, ent.name)) {
          d.believed.push_back(factText(*f));
          d.last_seen = std::max(d.last_seen, f->last_seen);
        }
        for (const Fact* f : store_.group(kRobotOwner, pred, ent.name)) d.actual.push_back(factText(*f));
      }
      if (d.believed.empty()) continue;  // never perceived: ignorance, not a false belief
      std::vector<std::string> b = d.believed, a = d.actual;
      std::sort(b.begin(), b.end());
      std::sort(a.begin(), a.end());
      if (a == b) continue;
      d.fact = d.believed.front();
      out.push_back(std::move(d));
    }
  }
  return out;
}

}  // namespace manava::situation
