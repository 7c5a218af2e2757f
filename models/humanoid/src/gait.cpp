#include "mechsim/humanoid/gait.hpp"

#include <cmath>
#include <sstream>

#include "mechsim/core/error.hpp"

namespace mechsim::humanoid {

namespace {

struct Scalar3 {
  double x, v, a;
};

// IPM (3.3.15) with the printed ẋ_h(0) = w x0 (1 + e^{−wT*})/(1 − e^{−wT*}); returns the physical
// position, velocity and acceleration (§9.2).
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

}  // namespace

Gait::Gait(GaitParameters p) : p_(p), w_(std::sqrt(p.gravity / p.zh)) {
  if (!(p_.T > 0) || !(p_.stepTime > 0) || p_.nSteps < 1 || !(p_.zh > 0) || !(p_.gravity > 0))
    throw core::InvalidInputError("humanoid gait: gait.T, gait.step_time, gait.z_h, gravity must be > 0 and gait.n_steps >= 1");
}

double Gait::endTime() const noexcept { return p_.mode == GaitMode::R0 ? p_.T : p_.nSteps * p_.stepTime; }

GaitSample Gait::sample(double t) const {
  if (!(t >= 0.0) || t > endTime() * (1 + 1e-12)) {
    std::ostringstream os;
    os << "humanoid gait: " << (p_.mode == GaitMode::R0 ? "R0" : "R1") << " is defined on [0, " << endTime()
       << "] s (t = " << t << " s)";
    throw core::InvalidInputError(os.str());
  }
  const bool r0 = p_.mode == GaitMode::R0;
  const double Ts = r0 ? p_.T : p_.stepTime;
  const int k = r0 ? 0 : std::min(static_cast<int>(std::floor(t / Ts)), p_.nSteps - 1);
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
  return g;
}

}  // namespace mechsim::humanoid
