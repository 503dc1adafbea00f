#pragma once
// The near field of a piston wavemaker: besides the progressive wave, the face's motion sets up
// evanescent modes (Havelock 1929; Dean & Dalrymple 1991, §6.2) that decay as e^{−k_n x} away
// from it. At the surface their elevation is in phase with the face's displacement, a quarter
// period from the progressive wave's; close to the face it is a sizeable part of what a gauge
// reads (kd = 1.2: 9 % of the progressive amplitude at the face, 6 % a quarter depth out; kd =
// 2.5: 36 % and 18 %), so an absorber that measures there must expect it.
#include "types.h"

namespace overtop::solver {

/// ε(ω, d, x): the evanescent modes' surface elevation x in front of a piston face, per unit
/// progressive amplitude, in phase with the displacement: for a face motion X(t) = (S/2) sin ωt
/// whose progressive wave is η_p = (H/2) cos(kx − ωt), H = F S, the near field is
/// η_e(x, t) = ε F X(t). Sum over the first `modes` evanescent modes (k_n d in ((n − ½)π, nπ),
/// ω² = −g k_n tan k_n d); 0 for ω ≤ 0.
Real piston_near_field(Real omega, Real depth, Real x, Real g, int modes = 100);

}  // namespace overtop::solver
