#include "piston_paddle.h"

#include <algorithm>
#include <cmath>

#include "coastal/linear_wave_theory.h"
#include "piston_near_field.h"
#include "probes/wave_gauge.h"

namespace overtop::solver {

Real piston_height_to_stroke(Real kd) {
  return 2.0 * (std::cosh(2.0 * kd) - 1.0) / (std::sinh(2.0 * kd) + 2.0 * kd);
}

namespace {

// Goring (1978): the solitary wave's extent is taken where sech²θ has fallen to 2e-3 (θ = 3.8),
// which is where the paddle starts and stops.
constexpr Real kSolitaryHalfWidth = 3.8;

}  // namespace

PistonPaddle::PistonPaddle(const WaveSpec& spec, Real g) : spec_(spec), g_(g) {
  const Real d = spec.depth;
  switch (spec.type) {
    case WaveType::Regular: {
      period_ = spec.period;
      omega_ = 2.0 * kPi / spec.period;
      k_ = coastal::wave_number(omega_, d, g);
      stroke_ = spec.height / piston_height_to_stroke(k_ * d);
      break;
    }
    case WaveType::Solitary: {
      // Goring (1978), eqs. 3.31–3.34: η = H sech²(κ (c t − X)), κ = sqrt(3H/(4d³)),
      // c = sqrt(g (d + H)), and the paddle follows dX/dt = c η/(d + η), which integrates to
      // X = (H/(κ d)) tanh(κ (c t − X)): full stroke S = 2H/(κ d).
      kappa_ = std::sqrt(3.0 * spec.height / (4.0 * d * d * d));
      c_ = std::sqrt(g * (d + spec.height));
      stroke_ = 2.0 * spec.height / (kappa_ * d);
      t0_ = (kSolitaryHalfWidth / kappa_ + 0.5 * stroke_) / c_;
      period_ = 2.0 * t0_;
      break;
    }
    case WaveType::Jonswap: {
      period_ = spec.period;
      components_ = jonswap_components(spec.height, spec.period, spec.gamma, spec.components,
                                       spec.f_min_over_fp, spec.f_max_over_fp, spec.seed, spec.synthesis);
      for (const WaveComponent& c : components_) {
        const Real k = coastal::wave_number(2.0 * kPi * c.frequency, d, g);
        component_k_.push_back(k);
        component_stroke_.push_back(2.0 * c.amplitude / piston_height_to_stroke(k * d));
      }
      break;
    }
    case WaveType::File: {
      if (spec.file_time.size() >= 2) period_ = spec.file_time.back() - spec.file_time.front();
      Real lo = 0.0, hi = 0.0;
      for (Real x : spec.file_displacement) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
      stroke_ = hi - lo;
      break;
    }
    case WaveType::None:
      break;
  }
  ramp_time_ = spec.ramp_time >= 0.0 ? spec.ramp_time : 2.0 * period_;
}

// Cosine ramp r(t) = (1 − cos(π t/T_r))/2 over the first T_r seconds: zero displacement, velocity
// and acceleration jump at the start.
Real PistonPaddle::ramp(Real t, Real& dr, Real& ddr) const {
  dr = ddr = 0.0;
  if (t <= 0.0) return 0.0;
  if (t >= ramp_time_ || ramp_time_ <= 0.0) return 1.0;
  const Real w = kPi / ramp_time_;
  dr = 0.5 * w * std::sin(w * t);
  ddr = 0.5 * w * w * std::cos(w * t);
  return 0.5 * (1.0 - std::cos(w * t));
}

PaddleMotion PistonPaddle::regular(Real t) const {
  Real dr, ddr;
  const Real r = ramp(t, dr, ddr);
  // X = r(t) (S/2) sin ωt sends η = r (H/2) cos(ωt − kx) (Dean & Dalrymple 1991, §6.2).
  const Real a = 0.5 * stroke_, s = std::sin(omega_ * t), c = std::cos(omega_ * t);
  PaddleMotion m;
  m.x = r * a * s;
  m.u = dr * a * s + r * a * omega_ * c;
  m.a = ddr * a * s + 2.0 * dr * a * omega_ * c - r * a * omega_ * omega_ * s;
  return m;
}

PaddleMotion PistonPaddle::solitary(Real t) const {
  const Real H = spec_.height, d = spec_.depth;
  const Real tau = t - t0_;
  const Real A = 0.5 * stroke_;
  // Newton on F(X) = X − A tanh(κ (c τ − X)); F' = 1 + A κ sech² > 0, so it converges.
  Real X = std::clamp(c_ * tau, -A, A);
  for (int it = 0; it < 60; ++it) {
    const Real th = std::tanh(kappa_ * (c_ * tau - X));
    const Real f = X - A * th;
    const Real df = 1.0 + A * kappa_ * (1.0 - th * th);
    X -= f / df;
    if (std::abs(f) < 1e-15 * (A + 1.0)) break;
  }
  const Real theta = kappa_ * (c_ * tau - X);
  const Real th = std::tanh(theta);
  const Real sech2 = 1.0 - th * th;
  const Real eta = H * sech2;
  PaddleMotion m;
  m.x = X + A;  // the face starts at rest and ends a full stroke forward
  m.u = c_ * eta / (d + eta);
  const Real deta_dt = -2.0 * H * sech2 * th * kappa_ * (c_ - m.u);
  m.a = c_ * d / ((d + eta) * (d + eta)) * deta_dt;
  return m;
}

PaddleMotion PistonPaddle::jonswap(Real t) const {
  Real dr, ddr;
  const Real r = ramp(t, dr, ddr);
  Real x = 0.0, u = 0.0, a = 0.0;
  for (std::size_t n = 0; n < components_.size(); ++n) {
    const Real w = 2.0 * kPi * components_[n].frequency;
    const Real half = 0.5 * component_stroke_[n];
    const Real s = std::sin(w * t + components_[n].phase), c = std::cos(w * t + components_[n].phase);
    x += half * s;
    u += half * w * c;
    a -= half * w * w * s;
  }
  return {r * x, dr * x + r * u, ddr * x + 2.0 * dr * u + r * a};
}

// Catmull-Rom cubic through the samples: velocity continuous, so the wall's continuity term
// does not see jumps between samples.
PaddleMotion PistonPaddle::from_file(Real t) const {
  const std::vector<Real>& ts = spec_.file_time;
  const std::vector<Real>& xs = spec_.file_displacement;
  PaddleMotion m;
  if (ts.size() < 2) return m;
  if (t <= ts.front()) return {xs.front(), 0.0, 0.0};
  if (t >= ts.back()) return {xs.back(), 0.0, 0.0};
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin()) - 1;
  const std::size_t n = ts.size();
  auto slope = [&](std::size_t k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, n - 1);
    return (xs[b] - xs[a]) / (ts[b] - ts[a]);
  };
  const Real h = ts[i + 1] - ts[i];
  const Real s = (t - ts[i]) / h;
  const Real p0 = xs[i], p1 = xs[i + 1], m0 = slope(i) * h, m1 = slope(i + 1) * h;
  const Real s2 = s * s, s3 = s2 * s;
  m.x = (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * m1;
  m.u = ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * p1 + (3 * s2 - 2 * s) * m1) /
        h;
  m.a = ((12 * s - 6) * p0 + (6 * s - 4) * m0 + (-12 * s + 6) * p1 + (6 * s - 2) * m1) / (h * h);
  return m;
}

PaddleMotion PistonPaddle::target(Real t) const {
  const Real local = t - spec_.start_time;
  if (local <= 0.0 && spec_.type != WaveType::File) return {};
  switch (spec_.type) {
    case WaveType::Regular:
      return regular(local);
    case WaveType::Solitary:
      return solitary(local);
    case WaveType::Jonswap:
      return jonswap(local);
    case WaveType::File:
      return from_file(local);
    case WaveType::None:
      break;
  }
  return {};
}

Real PistonPaddle::target_elevation(Real t, Real dx) const {
  const Real local = t - spec_.start_time;
  if (local <= 0.0) return 0.0;
  Real dr, ddr;
  switch (spec_.type) {
    case WaveType::Regular:
      return ramp(local, dr, ddr) * 0.5 * spec_.height * std::cos(omega_ * local - k_ * dx);
    case WaveType::Solitary: {
      const PaddleMotion m = solitary(local);
      const Real th = std::tanh(kappa_ * (c_ * (local - t0_) - (m.x - 0.5 * stroke_) - dx));
      return spec_.height * (1.0 - th * th);
    }
    case WaveType::Jonswap: {
      Real eta = 0.0;
      for (std::size_t n = 0; n < components_.size(); ++n)
        eta += components_[n].amplitude * std::cos(2.0 * kPi * components_[n].frequency * local +
                                                   components_[n].phase - component_k_[n] * dx);
      return ramp(local, dr, ddr) * eta;
    }
    case WaveType::File:
    case WaveType::None:
      break;
  }
  return 0.0;
}

Real PistonPaddle::target_near_field(Real t, Real from_face) const {
  const Real local = t - spec_.start_time;
  if (local <= 0.0) return 0.0;
  Real dr, ddr;
  switch (spec_.type) {
    case WaveType::Regular: {
      if (near_field_at_ != from_face) {
        near_field_ = {piston_near_field(omega_, spec_.depth, from_face, g_) * piston_height_to_stroke(k_ * spec_.depth)};
        near_field_at_ = from_face;
      }
      return near_field_[0] * regular(local).x;
    }
    case WaveType::Jonswap: {
      if (near_field_at_ != from_face) {
        near_field_.clear();
        for (std::size_t n = 0; n < components_.size(); ++n)
          near_field_.push_back(piston_near_field(2.0 * kPi * components_[n].frequency, spec_.depth, from_face, g_) *
                                piston_height_to_stroke(component_k_[n] * spec_.depth));
        near_field_at_ = from_face;
      }
      Real eta = 0.0;
      for (std::size_t n = 0; n < components_.size(); ++n)
        eta += near_field_[n] * 0.5 * component_stroke_[n] *
               std::sin(2.0 * kPi * components_[n].frequency * local + components_[n].phase);
      return ramp(local, dr, ddr) * eta;
    }
    case WaveType::Solitary:
    case WaveType::File:
    case WaveType::None:
      break;
  }
  return 0.0;
}

PaddleMotion PistonPaddle::motion(Real t) const {
  PaddleMotion m = target(t);
  m.x += correction_x_;
  m.u += correction_u_;
  m.a += correction_a_;
  return m;
}

Real absorption_gauge_offset(Real /*depth*/, Real support) { return support; }

void PistonPaddle::build_absorber(Real dx) {
  AbsorptionDesignSpec design;
  design.depth = spec_.depth;
  design.g = g_;
  design.gauge_offset = dx;
  const Real f0 = 1.0 / period_;
  if (spec_.type == WaveType::Jonswap) {
    design.f_lo = spec_.f_min_over_fp * f0;
    design.f_hi = spec_.f_max_over_fp * f0;
    design.f_peak = f0;
    design.gamma = spec_.gamma;
  } else {
    design.f_lo = 0.5 * f0;
    design.f_hi = 3.0 * f0;
    if (spec_.type == WaveType::Regular) design.f_peak = f0;
  }
  absorber_.emplace(design);
  absorber_dx_ = dx;
  WaveSpec generating = spec_;
  generating.absorption = false;
  const PaddleTravel travel = paddle_travel(generating, g_);
  // JONSWAP has no one stroke: its largest excursion range stands for it.
  const Real stroke = stroke_ > 0.0 ? stroke_ : travel.back + travel.forward;
  correction_limit_ = std::max(travel.back, travel.forward) + 0.5 * stroke;
}

void PistonPaddle::absorb(Real t, Real dt, Real eta_measured, Real dx, Real face_x) {
  if (!(dt > 0.0)) return;
  if (!absorber_ || dx != absorber_dx_) build_absorber(dx);
  // The gauge is dx in front of the face, which is face_x from its rest position: the target
  // elevation there, not at rest + dx (a phase error of k·X that would read as a reflection).
  // Close to the face the target's near field is part of what the gauge reads, too.
  const Real reflected = eta_measured - target_elevation(t, face_x + dx) - target_near_field(t, dx);
  absorber_->add(t, dt, reflected);
  const Real drift_time = spec_.absorption_drift_time > 0.0 ? spec_.absorption_drift_time : 10.0 * period_;
  // The velocity for the coming step (the paddle is moved to its state at t + dt/2), plus the
  // leak −X_c/τ that pulls the correction stroke back to zero (a random walk of the filter's
  // residual low-frequency output would otherwise accumulate).
  Real u_new = absorber_->velocity(t + 0.5 * dt) - correction_x_ / drift_time;
  const Real x_new = correction_x_ + u_new * dt;
  if (correction_limit_ > 0.0 && std::abs(x_new) > correction_limit_) {
    u_new = (std::clamp(x_new, -correction_limit_, correction_limit_) - correction_x_) / dt;
    saturated_time_ += dt;
  }
  correction_a_ = (u_new - correction_u_) / dt;
  correction_u_ = u_new;
  correction_x_ += correction_u_ * dt;
}

PaddleTravel paddle_travel(const WaveSpec& spec, Real g) {
  PaddleTravel travel;
  if (spec.type == WaveType::None || !(spec.depth > 0.0) || !(g > 0.0)) return travel;
  const PistonPaddle paddle(spec, g);
  switch (spec.type) {
    case WaveType::Regular:
      travel = {0.5 * paddle.stroke(), 0.5 * paddle.stroke()};
      break;
    case WaveType::Solitary:
      travel = {0.0, paddle.stroke()};
      break;
    case WaveType::Jonswap: {
      // The largest excursion over one repeat period 1/Δf of the synthesised signal.
      const auto& cs = paddle.components();
      const Real repeat = cs.size() >= 2 ? 1.0 / (cs[1].frequency - cs[0].frequency)
                                         : (cs.empty() ? 0.0 : 1.0 / cs[0].frequency);
      const Real tp = spec.period;
      const Real span = std::min(repeat, 200.0 * tp);
      for (Real t = 0.0; t <= span; t += tp / 40.0) {
        const Real x = paddle.target(spec.start_time + t).x;
        travel.back = std::max(travel.back, -x);
        travel.forward = std::max(travel.forward, x);
      }
      break;
    }
    case WaveType::File:
      for (Real x : spec.file_displacement) {
        travel.back = std::max(travel.back, -x);
        travel.forward = std::max(travel.forward, x);
      }
      break;
    case WaveType::None:
      break;
  }
  if (spec.absorption) {
    const Real stroke = paddle.stroke() > 0.0 ? paddle.stroke() : travel.back + travel.forward;  // JONSWAP: its range
    const Real extra = std::max(travel.back, travel.forward) + 0.5 * stroke;
    travel.back += extra;
    travel.forward += extra;
  }
  return travel;
}

Real paddle_bed_y(const CaseSpec& spec) { return still_water_level(spec) - spec.waves.depth; }

WallSpec paddle_wall(const CaseSpec& spec) {
  WallSpec w;
  if (spec.waves.type == WaveType::None) return w;
  const Real top = spec.waves.paddle_top > 0.0 ? spec.waves.paddle_top : spec.domain.max[1];
  w.points = {Vec2(spec.waves.paddle_x, top), Vec2(spec.waves.paddle_x, paddle_bed_y(spec))};
  w.layers = spec.waves.paddle_layers;
  return w;
}

void PistonPaddle::save_state(StateWriter& w) const {
  w.put_tag("PADL");
  w.put(correction_x_);
  w.put(correction_u_);
  w.put(correction_a_);
  w.put(correction_limit_);
  w.put(saturated_time_);
  w.put(absorber_.has_value());
  if (absorber_) {
    w.put(absorber_dx_);
    absorber_->save_state(w);
  }
}

void PistonPaddle::restore_state(StateReader& r) {
  r.expect_tag("PADL", "paddle absorption");
  r.get(correction_x_);
  r.get(correction_u_);
  r.get(correction_a_);
  r.get(correction_limit_);
  r.get(saturated_time_);
  if (r.get<bool>()) {
    // The filter's design comes from the preset and the gauge offset; only its state is read.
    const Real dx = r.get<Real>();
    if (!(dx > 0.0)) r.fail("an absorption gauge offset that is not positive");
    const Real limit = correction_limit_;
    build_absorber(dx);
    correction_limit_ = limit;
    absorber_->restore_state(r);
  } else {
    absorber_.reset();
    absorber_dx_ = -1.0;
  }
}

}  // namespace overtop::solver
