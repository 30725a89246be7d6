#pragma once
/// First shapes for a fresh solve: the handles' motion spread smoothly over the free vertices.

#include "arap/constraints.h"
#include "arap/mesh.h"

namespace arap::bench {

/// The constrained vertices' displacement carried smoothly to the others: harmonic (`order` 1, L d = 0 on the free
/// vertices) or biharmonic (`order` 2, L M⁻¹ L d = 0, M the lumped barycentric mass), as the smooth-ARAP code starts
/// its solves. L is the rest shape's cotangent Laplacian.
Positions smoothFirstShape(const Positions& rest, const Triangles& triangles, const Constraints& constraints,
                           int order);

/// Each handle group's rigid motion applied in part: with h_g the harmonic function that is 1 on group g and 0 on
/// the other constrained vertices, a free vertex p moves by Σ_g (T_g(h_g(p)) p − p), where T_g(s) turns by s times
/// the group's rotation angle about its centre and translates by s times its centre's displacement. A twist
/// spreads along the part it twists instead of collapsing it, as a displacement does.
Positions blendedMotionFirstShape(const Positions& rest, const Triangles& triangles, const Constraints& constraints);

}  // namespace arap::bench
