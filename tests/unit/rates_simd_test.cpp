// The SIMD rates pass (solver/rates_simd.h) against the scalar loop it replaces: the same pair
// terms for every switch of the pass (viscosity model, δ-SPH, kernel correction, kernel), the
// neighbour sums in another order. A dam break ten steps after release, with the walls' Adami
// pressures, SPS and surface viscosity on, so that every term is non-zero.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver/case_builder.h"
#include "solver/step_profile.h"
#include "solver/wcsph_scheme.h"

using namespace overtop::solver;

namespace {

struct Variant {
  ViscosityModel viscosity;
  bool diffusion, corrected;
  KernelKind kernel;
};

CaseSpec tank(const Variant& v) {
  CaseSpec spec;
  spec.dr0 = 0.02;
  spec.duration = 1.0;
  spec.domain = {Vec2(-0.1, -0.1), Vec2(1.1, 0.8)};
  spec.walls.push_back({{Vec2(0.0, 0.8), Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(1.0, 0.8)}, 0});
  spec.fluid.push_back({Box{Vec2(0.0, 0.0), Vec2(0.6, 0.5)}, {}});
  spec.solver.scheme = SchemeKind::Wcsph;
  spec.solver.kernel = v.kernel;
  spec.solver.h_over_dr0 = 2.0;
  spec.solver.c0 = 25.0;
  spec.solver.viscosity = v.viscosity;
  spec.solver.alpha = 0.02;
  spec.solver.density_diffusion.enabled = v.diffusion;
  spec.solver.kernel_correction.enabled = v.corrected;
  spec.turbulence.model = TurbulenceModel::Sps;
  spec.surface_viscosity.enabled = true;
  spec.surface_viscosity.nu = 1e-3;
  return spec;
}

// Ten steps of each pass from the same state; the accelerations and density rates of the last
// evaluation, and the largest magnitude of each for the scale.
struct Rates {
  std::vector<Vec2> acceleration;
  std::vector<Real> density_rate;
};
Rates run(const CaseSpec& spec, bool simd) {
  State state = build_initial_state(spec);
  WcsphScheme scheme(spec, state);
  scheme.set_simd(simd);
  StepProfile profile;
  for (int k = 0; k < 10; ++k) scheme.step(state, profile);
  return {state.particles.acceleration, state.particles.density_rate};
}

}  // namespace

TEST(RatesSimd, AgreesWithTheScalarLoopForEverySwitch) {
  for (ViscosityModel viscosity : {ViscosityModel::LaminarSps, ViscosityModel::Artificial})
    for (bool diffusion : {false, true})
      for (bool corrected : {false, true})
        for (KernelKind kernel : {KernelKind::WendlandC2, KernelKind::CubicSpline}) {
          const Variant v{viscosity, diffusion, corrected, kernel};
          const CaseSpec spec = tank(v);
          const Rates scalar = run(spec, false), simd = run(spec, true);
          ASSERT_EQ(scalar.acceleration.size(), simd.acceleration.size());
          double a_scale = 0.0, d_scale = 0.0, a_diff = 0.0, d_diff = 0.0;
          for (std::size_t i = 0; i < scalar.acceleration.size(); ++i) {
            a_scale = std::max(a_scale, scalar.acceleration[i].norm());
            d_scale = std::max(d_scale, std::abs(scalar.density_rate[i]));
            a_diff = std::max(a_diff, (scalar.acceleration[i] - simd.acceleration[i]).norm());
            d_diff = std::max(d_diff, std::abs(scalar.density_rate[i] - simd.density_rate[i]));
          }
          // Ten steps of sums of ≈ 50 pair terms in another order: each evaluation differs by a
          // few units of the last place of its largest terms, and ten steps carry that forward
          // unamplified at this scale. 1e-9 of the largest rate, chosen before the first run.
          const std::string what = "viscosity " + std::to_string(static_cast<int>(viscosity)) + " diffusion " +
                                   std::to_string(diffusion) + " corrected " + std::to_string(corrected) + " kernel " +
                                   std::to_string(static_cast<int>(kernel));
          EXPECT_GT(a_scale, 1.0) << what;
          EXPECT_GT(d_scale, 0.0) << what;
          EXPECT_LE(a_diff, 1e-9 * a_scale) << what;
          EXPECT_LE(d_diff, 1e-9 * d_scale) << what;
        }
}
