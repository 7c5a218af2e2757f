#include "mechsim/humanoid/gait.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "mechsim/core/error.hpp"

namespace mechsim::humanoid {

namespace {

struct Scalar3 {
  double x, v, a;
};

// IPM (3.3.15) with the printed ẋ_h(0) = w x0 (1 + e^{−wT*})/(1 − e^{−wT*}); returns the physical
// position, velocity and acceleration (humanoid.md §9.2).
Scalar3 ipm(double x0, double w, double Tstar, double tau) {
  const double e = std::exp(-w * Tstar);
  const double xdotPrinted = w * x0 * (1 + e) / (1 - e);
  const double ch = std::cosh(w * tau), sh = std::sinh(w * tau);
  const double x = x0 * ch - xdotPrinted / w * sh;
  return {x, w * x0 * sh - xdotPrinted * ch, w * w * x};
}

// −amp cos(π τ / P) and derivatives.
Scalar3 cosine(double amp, double period, double tau) {
  const double k = M_PI / period;
  return {-amp * std::cos(k * tau), amp * k * std::sin(k * tau), amp * k * k * std::cos(k * tau)};
}

// Physically meaningful ranges. Gravity: from a small moon to ten Earth gravities. The IPM exponent
// w·T*: the pendulum solution x0 cosh(wτ) − (ẋ0/w) sinh(wτ) cancels terms of size e^{wT*}, so past
// e^20 ≈ 5e8 it has lost more than 8 of its 16 digits (R1 default: wT_s = 1.82).
constexpr double kMaxGravity = 100.0, kMaxIpmExponent = 20.0;

void require(bool ok, const std::string& key, double value, const char* range) {
  if (ok) return;
  std::ostringstream os;
  os.precision(10);
  os << "humanoid gait: parameter '" << key << "' = " << value << " out of range: " << range;
  throw core::InvalidInputError(os.str());
}

bool finite(const FrameMotion& f) {
  return f.Q.allFinite() && f.position.allFinite() && f.omega.allFinite() && f.velocity.allFinite() &&
         f.alpha.allFinite() && f.acceleration.allFinite();
}

}  // namespace

Gait::Gait(GaitParameters p) : p_(p), w_(0.0) {
  require(p_.gravity > 0 && p_.gravity <= kMaxGravity, "gravity", p_.gravity, "(0, 100] m/s2 (the IPM needs g > 0)");
  require(p_.zh > 0, "gait.z_h", p_.zh, "> 0 m");
  require(p_.T > 0, "gait.T", p_.T, "> 0 s");
  require(p_.stepTime > 0, "gait.step_time", p_.stepTime, "> 0 s");
  require(p_.nSteps >= 1, "gait.n_steps", p_.nSteps, ">= 1");
  require(p_.ls >= 0, "gait.l_s", p_.ls, ">= 0 m");
  require(p_.hf >= 0, "gait.h_f", p_.hf, ">= 0 m");
  require(p_.lateralHalfWidth >= 0, "gait.lateral_half_width", p_.lateralHalfWidth, ">= 0 m");
  w_ = std::sqrt(p_.gravity / p_.zh);
  const bool r0 = p_.mode == GaitMode::R0;
  const double wT = w_ * (r0 ? p_.T : p_.stepTime);
  if (!(wT <= kMaxIpmExponent)) {
    std::ostringstream os;
    os << "humanoid gait: the IPM exponent w·T* = sqrt(gravity / gait.z_h) · " << (r0 ? "gait.T" : "gait.step_time")
       << " = " << wT << " exceeds " << kMaxIpmExponent
       << " (the pendulum solution would lose its precision); reduce gravity or the step time, or raise gait.z_h";
    throw core::InvalidInputError(os.str());
  }
}

double Gait::endTime() const noexcept { return p_.mode == GaitMode::R0 ? p_.T : p_.nSteps * p_.stepTime; }

IkTarget GaitSample::ikTarget() const {
  IkTarget target;
  target.pelvis = pelvis;
  target.foot[0] = ankle[0];
  target.foot[1] = ankle[1];
  return target;
}

GaitSample Gait::sample(double t) const {
  if (!(t >= 0.0) || t > endTime() * (1 + 1e-12)) {
    std::ostringstream os;
    os << "humanoid gait: " << (p_.mode == GaitMode::R0 ? "R0" : "R1") << " is defined on [0, " << endTime()
       << "] s (t = " << t << " s)";
    throw core::InvalidInputError(os.str());
  }
  const bool r0 = p_.mode == GaitMode::R0;
  const double Ts = r0 ? p_.T : p_.stepTime;
  // Step k covers [kT_s, (k+1)T_s): the end point n·T_s is the first instant of step n (its stance,
  // τ = 0), so the last support exchange is reported like every other one (humanoid.md §9.4).
  const int k = r0 ? 0 : std::min(static_cast<int>(std::floor(t / Ts)), p_.nSteps);
  const double tau = t - k * Ts;
  const Side firstStance = p_.firstSwing == Side::right ? Side::left : Side::right;
  const Side stance = (k % 2 == 0) ? firstStance : (firstStance == Side::left ? Side::right : Side::left);
  const Side swing = stance == Side::left ? Side::right : Side::left;
  const double d = p_.lateralHalfWidth;
  const double Ox = k * p_.ls, Oy = sideSign(stance) * d;

  GaitSample g;
  g.step = k;
  g.stance[static_cast<int>(stance)] = true;
  const Scalar3 xh = ipm(p_.xh0, w_, Ts, tau);
  g.pelvis.position = {Ox + xh.x, 0.0, p_.datum == GaitDatum::A1 ? p_.ankleHeight + p_.zh : p_.zh};
  g.pelvis.velocity = {xh.v, 0.0, 0.0};
  g.pelvis.acceleration = {xh.a, 0.0, 0.0};
  if (p_.swayPivot != 0.0) {
    // Lateral IPM about the pivot y_p = s_st A: y − y_p = −s_st A cosh(w(τ − T_s/2))/cosh(wT_s/2).
    const double s = sideSign(stance) * p_.swayPivot, c0 = std::cosh(w_ * Ts / 2);
    const double u = w_ * (tau - Ts / 2);
    g.pelvis.position.y() = s * (1 - std::cosh(u) / c0);
    g.pelvis.velocity.y() = -s * w_ * std::sinh(u) / c0;
    g.pelvis.acceleration.y() = -s * w_ * w_ * std::cosh(u) / c0;
  }
  FrameMotion& st = g.ankle[static_cast<int>(stance)];
  st.position = {Ox, Oy, p_.ankleHeight};
  FrameMotion& sw = g.ankle[static_cast<int>(swing)];
  const bool relative = r0 || p_.swingReference == SwingReference::pelvis;
  // x: R0 and the pelvis variant add the thesis cosine x_a to the pelvis; R1-world spans O_{k−1} → O_{k+1}.
  const Scalar3 xa = relative ? cosine(p_.ls / 2, Ts, tau) : cosine(p_.ls, Ts, tau);
  // z: (h_f/2)(1 − cos(πt/T)) in R0, (h_f/2)(1 − cos(2πτ/T_s)) in R1: peak h_f at the step's middle.
  const Scalar3 za = cosine(p_.hf / 2, r0 ? Ts : Ts / 2, tau);
  sw.position = {(relative ? g.pelvis.position.x() : Ox) + xa.x, sideSign(swing) * d, p_.ankleHeight + p_.hf / 2 + za.x};
  sw.velocity = {(relative ? xh.v : 0.0) + xa.v, 0.0, za.v};
  sw.acceleration = {(relative ? xh.a : 0.0) + xa.a, 0.0, za.a};
  // The parameter ranges keep every term finite; this guards the ranges, never silently.
  for (const auto& [what, frame] : {std::pair<const char*, const FrameMotion*>{"pelvis", &g.pelvis},
                                    {"left ankle", &g.ankle[0]}, {"right ankle", &g.ankle[1]}})
    if (!finite(*frame)) {
      std::ostringstream os;
      os.precision(17);
      os << "humanoid gait: non-finite " << what << " motion at t = " << t << " s (check the gait parameters)";
      throw core::ModelError(os.str());
    }
  return g;
}

}  // namespace mechsim::humanoid
