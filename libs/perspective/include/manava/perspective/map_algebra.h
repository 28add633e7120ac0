// Set algebra on Mightability Maps (thesis §4.5.1.2, §5.2.4): AND / OR / NOT across agents,
// abilities and efforts, restriction to support surfaces, growth by a sphere for object size.
#pragma once

#include "manava/core/bitset.h"
#include "manava/perspective/workspace_grid.h"

namespace manava::perspective {

inline Bitset mapAnd(const Bitset& a, const Bitset& b) { return a & b; }
inline Bitset mapOr(const Bitset& a, const Bitset& b) { return a | b; }
inline Bitset mapNot(const Bitset& a) { return ~a; }
/// a AND NOT b.
inline Bitset mapMinus(Bitset a, const Bitset& b) { return a.subtract(b); }
/// Keeps only support-surface cells ("on table-top", Fig. 4.8).
inline Bitset onSupport(const Bitset& m, const WorkspaceGrid& g) { return m & g.supportCells(); }
/// Every cell within `radius` (m, cell-centre distance) of a cell of `m` (§5.2.4.1: grow by 2·l).
/// O(|m| · stencil) with early word skipping.
Bitset growBySphere(const Bitset& m, const WorkspaceGrid& g, double radius);

}  // namespace manava::perspective
