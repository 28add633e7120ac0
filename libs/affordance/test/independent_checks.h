// Checks the affordance tests share, computed from the perspective engine's per-state maps and
// swept shoulder points rather than from the affordance layer's own bitset algebra.
#pragma once
#include <cmath>
#include <cstddef>

#include "manava/core/bitset.h"
#include "manava/perspective/perspective_engine.h"

namespace manava::affordance::checks {

/// Cells of the agent's `ab` states of level <= `lvl`, from the per-state maps.
inline Bitset stateUnion(const perspective::PerspectiveEngine& e, AgentId a, perspective::Ability ab,
                         perspective::Effort lvl) {
  Bitset u(e.grid().cellCount());
  for (const auto& st : e.agent(a).states)
    if (st.spec->ability == ab && st.spec->level <= lvl)
      if (const Bitset* m = e.stateMap(a, ab, st.spec->code)) u |= *m;
  return u;
}

/// Within arm's length of some swept shoulder point of a reach state of level <= `lvl` (geometry
/// only; the cell's half diagonal is the grid's slack).
inline bool withinArmLength(const perspective::PerspectiveEngine& e, AgentId a, perspective::Effort lvl,
                            const Vec3& p) {
  const auto& agent = e.scene().agent(a);
  const double half_diag = 0.5 * std::sqrt(3.0) * e.grid().cell();
  for (const auto& st : e.agent(a).states) {
    if (st.spec->ability != perspective::Ability::kReach || st.spec->level > lvl) continue;
    // p_WS_steps[step][arm]: the shoulder of every arm at every swept step.
    for (const auto& step : st.p_WS_steps)
      for (std::size_t h = 0; h < step.size(); ++h)
        if ((p - step[h]).norm() <=
            agent.model->semantics.arms[h].reach_length * e.params().reach_scale + half_diag + 1e-9)
          return true;
  }
  return false;
}

}  // namespace manava::affordance::checks
