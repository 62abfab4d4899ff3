#include "core/field/analytic_fields.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace zermelo::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Stream-function pieces of the jet at one point. eta = q / D with q = y - B cos(k xi),
// D = sqrt(1 + a^2), a = k B sin(k xi) = dq/dx, a1 = da/dx.
struct JetTerms {
  double sech2;  // sech^2(eta)
  double tanh_eta;
  double inv_d;
  double a;
  double a1;
  double q;
  double eta_x;
};

JetTerms Terms(const MeanderingJet::Parameters& jet, double x, double y, double t) {
  const double b = jet.b0 + jet.epsilon * std::cos(jet.omega * t + jet.theta);
  const double phase = jet.k * (x - jet.c * t);
  const double sin_phase = std::sin(phase);
  const double cos_phase = std::cos(phase);
  JetTerms terms{};
  terms.a = jet.k * b * sin_phase;
  terms.a1 = jet.k * jet.k * b * cos_phase;
  terms.q = y - b * cos_phase;
  terms.inv_d = 1.0 / std::sqrt(1.0 + terms.a * terms.a);
  const double eta = terms.q * terms.inv_d;
  // tanh and sech^2 from one exponential: faster than std::tanh, and sech^2 keeps its relative
  // accuracy far from the jet where 1 - tanh^2 would cancel.
  const double e = std::exp(-2.0 * std::abs(eta));
  const double one_plus_e = 1.0 + e;
  terms.tanh_eta = std::copysign((1.0 - e) / one_plus_e, eta);
  terms.sech2 = 4.0 * e / (one_plus_e * one_plus_e);
  const double inv_d3 = terms.inv_d * terms.inv_d * terms.inv_d;
  terms.eta_x = terms.a * terms.inv_d - terms.q * terms.a * terms.a1 * inv_d3;
  return terms;
}

}  // namespace

TimeWindow UniformCurrent::Span() const {
  return {-kInf, kInf};
}

CurrentSample LinearShear::VelocityAndGradient(const Vec2& p, double depth_m, double t) const {
  CurrentSample sample;
  sample.velocity = Velocity(p, depth_m, t);
  sample.gradient.u_y = shear_;
  return sample;
}

double LinearShear::SpeedBound(const Box& area, const TimeWindow& /*window*/) const {
  return std::max(std::abs(u0_ + shear_ * area.min.y()), std::abs(u0_ + shear_ * area.max.y()));
}

TimeWindow LinearShear::Span() const {
  return {-kInf, kInf};
}

MeanderingJet::MeanderingJet() : MeanderingJet(Parameters{}) {}

MeanderingJet::MeanderingJet(const Parameters& parameters)
    : parameters_(parameters), speed_bound_(ComputeSpeedBound()) {}

TimeWindow MeanderingJet::Span() const {
  return {-kInf, kInf};
}

Vec2 MeanderingJet::Velocity(const Vec2& p, double /*depth_m*/, double t) const {
  const JetTerms terms = Terms(parameters_, p.x(), p.y(), t);
  // u = -dphi/dy = sech^2(eta) / D, v = dphi/dx = -sech^2(eta) deta/dx.
  return {terms.sech2 * terms.inv_d, -terms.sech2 * terms.eta_x};
}

CurrentSample MeanderingJet::VelocityAndGradient(const Vec2& p, double /*depth_m*/,
                                                 double t) const {
  const JetTerms s = Terms(parameters_, p.x(), p.y(), t);
  const double k2 = parameters_.k * parameters_.k;
  const double inv_d2 = s.inv_d * s.inv_d;
  const double inv_d3 = inv_d2 * s.inv_d;
  const double inv_d5 = inv_d3 * inv_d2;
  const double eta_y = s.inv_d;
  const double eta_xy = -s.a * s.a1 * inv_d3;
  const double eta_xx = s.a1 * s.inv_d - 2.0 * s.a * s.a * s.a1 * inv_d3 -
                        s.q * (s.a1 * s.a1 - k2 * s.a * s.a) * inv_d3 +
                        3.0 * s.q * s.a * s.a * s.a1 * s.a1 * inv_d5;
  // d(sech^2 eta)/d eta = -2 sech^2(eta) tanh(eta).
  const double dsech2 = -2.0 * s.sech2 * s.tanh_eta;
  CurrentSample sample;
  sample.velocity = Vec2(s.sech2 * s.inv_d, -s.sech2 * s.eta_x);
  sample.gradient.u_x = dsech2 * s.eta_x * s.inv_d - s.sech2 * s.a * s.a1 * inv_d3;
  sample.gradient.u_y = dsech2 * eta_y * s.inv_d;
  sample.gradient.v_x = -(dsech2 * s.eta_x * s.eta_x + s.sech2 * eta_xx);
  sample.gradient.v_y = -(dsech2 * eta_y * s.eta_x + s.sech2 * eta_xy);
  return sample;
}

double MeanderingJet::ComputeSpeedBound() const {
  // speed = sech^2(eta) |grad eta| and, with D^2 = 1 + a^2,
  //   |grad eta|^2 = 1 - 2 eta a^2 a1 / D^3 + eta^2 a^2 a1^2 / D^4 <= 1 + c1 |eta| + c2 eta^2,
  // where c1 and c2 bound the two coefficients over every phase and amplitude B(t). That leaves a
  // one-dimensional bound in eta. Both maxima are taken on fine scans of smooth functions and
  // padded, so the result stays above the true maximum (1.01598 found by a dense scan; this gives
  // 1.0162).
  const auto& jet = parameters_;
  constexpr int kPhaseSteps = 4096;
  constexpr int kAmplitudeSteps = 64;
  double c1 = 0.0;
  double c2 = 0.0;
  for (int ib = 0; ib <= kAmplitudeSteps; ++ib) {
    const double b = jet.b0 - jet.epsilon + 2.0 * jet.epsilon * ib / kAmplitudeSteps;
    for (int ip = 0; ip < kPhaseSteps; ++ip) {
      const double phase = 2.0 * std::numbers::pi * ip / kPhaseSteps;
      const double a = jet.k * b * std::sin(phase);
      const double a1 = jet.k * jet.k * b * std::cos(phase);
      const double d2 = 1.0 + a * a;
      c1 = std::max(c1, 2.0 * a * a * std::abs(a1) / (d2 * std::sqrt(d2)));
      c2 = std::max(c2, a * a * a1 * a1 / (d2 * d2));
    }
  }
  c1 *= 1.01;
  c2 *= 1.01;
  constexpr int kEtaSteps = 20000;
  constexpr double kEtaMax = 20.0;  // sech^2 is below 1e-16 there
  double bound = 0.0;
  for (int i = 0; i <= kEtaSteps; ++i) {
    const double eta = kEtaMax * i / kEtaSteps;
    const double sech = 1.0 / std::cosh(eta);
    bound = std::max(bound, sech * sech * std::sqrt(1.0 + c1 * eta + c2 * eta * eta));
  }
  // The eta scan step is 1e-3 and the function's slope is below 2, so pad by 2e-3.
  return bound + 2e-3;
}

}  // namespace zermelo::core
