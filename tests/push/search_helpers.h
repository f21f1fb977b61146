// Helpers shared by the push tests.
#pragma once

#include <cmath>

#include "push/cost_to_come.h"

namespace pgb::test {

/// Calls f(u, side, primitive, v, length) for every valid edge out of every reached state.
template <class F>
void forEachReachedEdge(const PushProblem& pb, const CostToCome& ctc, F f) {
  for (StateId u = 0; u < pb.numStates(); ++u) {
    if (!ctc.reached(u)) continue;
    int ix, iy, k;
    pb.coords(u, ix, iy, k);
    for (int s = 0; s < kNumPushSides; ++s)
      for (int p = 0; p < kNumPrimitives; ++p) {
        const PrimitiveKind kind = static_cast<PrimitiveKind>(p);
        StateId v;
        if (pb.edgeValid(u, s, kind, &v))
          f(u, s, kind, v, pb.lattice().primitive(k, s, kind).length_m);
      }
  }
}

}  // namespace pgb::test
