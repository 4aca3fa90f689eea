// Passivity of FicSpring3 driving a unit mass along random target motions: the energy absorbed
// E(t) = ∫ h·dx̃/dt dt never drops below −tol, and never falls below what the spring holds.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/fic/fic_spring.h>

#include "fic_test_support.h"

namespace fictel::fic {
namespace {

constexpr double kDt = 1e-3;

// A random target motion x_d(t) (starting at 0) with its velocity, in one of five families,
// at most v_max fast: the replica's target comes out of motion adaptation, which bounds it by the
// arm's Cartesian limit (1.7 m/s on the Panda); we allow 2 m/s.
class TargetPath {
 public:
  enum Kind { kSmooth, kPiecewise, kCircle, kSteps, kCircleAndReversals, kKinds };

  TargetPath(Kind kind, double scale, double t_end, double v_max, std::mt19937& rng) : kind_(kind) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> n(0.0, 1.0);
    auto randomVec = [&](double radius) -> Vec3 {
      const Vec3 dir = test::draw3(n, rng).normalized();
      return dir * (radius * std::cbrt(u(rng)));
    };
    if (kind == kCircleAndReversals) v_max *= 0.5;  // two motions add up
    for (int j = 0; j < 3; ++j) {  // multi-sine: 0.1–2.5 Hz, each up to scale and v_max/3
      const double w = 0.6 + 15.0 * u(rng);
      const Vec3 a = randomVec(std::min(scale, v_max / (3.0 * w)));
      sines_.push_back({a, w, 2.0 * M_PI * u(rng)});
    }
    // Waypoints within 3·scale: piecewise linear (40 % of the segments go straight back: a
    // reversal), or smoothstep "steps" (as fast as v_max allows, at least 20 ms; peak speed 1.5
    // times the mean) separated by holds of 0.1–1.2 s.
    double t = 0.0;
    Vec3 p = Vec3::Zero();
    knots_.push_back({0.0, p});
    while (t < t_end) {
      Vec3 next = randomVec(3.0 * scale);
      if (knots_.size() >= 2 && u(rng) < 0.4) next = knots_[knots_.size() - 2].p;
      const double shortest = (next - p).norm() / v_max;
      if (kind == kSteps) {
        t += 0.1 + 1.1 * u(rng);
        knots_.push_back({t, p});  // hold
        t += std::max(0.02, 1.5 * shortest);
      } else {
        t += std::max(shortest, 0.05 + 0.9 * u(rng));
      }
      knots_.push_back({t, next});
      p = next;
    }
    const Vec3 axis = randomVec(1.0).normalized();
    circle_u_ = axis.unitOrthogonal();
    circle_v_ = axis.cross(circle_u_);
    circle_w_ = 2.0 * M_PI * (0.2 + 2.3 * u(rng));
    circle_r_ = std::min(scale * (0.3 + 2.0 * u(rng)), v_max / circle_w_);
  }

  void at(double t, Vec3& x, Vec3& v) const {
    x.setZero();
    v.setZero();
    if (kind_ == kSmooth) {
      for (const Sine& s : sines_) {
        x += s.a * (std::sin(s.w * t + s.phase) - std::sin(s.phase));
        v += s.a * (s.w * std::cos(s.w * t + s.phase));
      }
      return;
    }
    if (kind_ == kCircle || kind_ == kCircleAndReversals) {
      const double c = std::cos(circle_w_ * t), s = std::sin(circle_w_ * t);
      x += circle_r_ * ((c - 1.0) * circle_u_ + s * circle_v_);
      v += circle_r_ * circle_w_ * (-s * circle_u_ + c * circle_v_);
      if (kind_ == kCircle) return;
    }
    std::size_t i = 1;
    while (i + 1 < knots_.size() && knots_[i].t < t) ++i;
    const Knot& a = knots_[i - 1];
    const Knot& b = knots_[i];
    const double dur = b.t - a.t;
    const double s = std::clamp((t - a.t) / dur, 0.0, 1.0);
    if (kind_ == kSteps) {  // smoothstep 3s² − 2s³
      x += a.p + (b.p - a.p) * (s * s * (3.0 - 2.0 * s));
      if (s > 0.0 && s < 1.0) v += (b.p - a.p) * (6.0 * s * (1.0 - s) / dur);
    } else {
      x += a.p + (b.p - a.p) * s;
      if (s > 0.0 && s < 1.0) v += (b.p - a.p) / dur;
    }
  }

 private:
  struct Sine {
    Vec3 a;
    double w, phase;
  };
  struct Knot {
    double t;
    Vec3 p;
  };
  Kind kind_;
  std::vector<Sine> sines_;
  std::vector<Knot> knots_;
  Vec3 circle_u_, circle_v_;
  double circle_r_ = 0.0, circle_w_ = 0.0;
};

struct RunResult {
  double min_absorbed = 0.0;  // min_t E(t) [J]
  double min_margin = 0.0;    // min_t E(t) − V(t) [J]
  double max_stored = 0.0;    // max_t V(t) [J]
};

RunResult runOne(const FicProfile& profile, ConvergenceForm form, TargetPath::Kind kind,
                 double t_end, std::mt19937& rng, bool change_profile_online) {
  FicSpring3 spring;
  FicSpringOptions options;
  options.form = form;
  EXPECT_TRUE(spring.configure(profile, options).ok());
  const TargetPath path(kind, profile.saturation, t_end, /*v_max=*/2.0, rng);
  test::UnitMass3 mass;
  RunResult r;
  Vec3 xd, vd, xd_next, vd_next;
  path.at(0.0, xd, vd);
  const int steps = static_cast<int>(t_end / kDt);
  for (int k = 0; k < steps; ++k) {
    path.at((k + 1) * kDt, xd_next, vd_next);
    const double absorbed_k = mass.absorbed;  // E(t_k)
    mass.step(spring, xd, vd, xd_next, kDt);
    const double stored = spring.storedEnergy();  // V(t_k): the storage at the sample just used
    r.min_absorbed = std::min(r.min_absorbed, mass.absorbed);
    r.min_margin = std::min(r.min_margin, absorbed_k - stored);
    r.max_stored = std::max(r.max_stored, stored);
    if (change_profile_online && k % 1000 == 999) {
      FicProfile p = profile;
      p.k0 *= 0.5 + std::uniform_real_distribution<double>(0.0, 1.0)(rng);
      p.max_force = std::max(p.max_force, 1.01 * p.k0 * p.linear_limit);
      EXPECT_TRUE(spring.configure(p, options).ok());
    }
    xd = xd_next;
    vd = vd_next;
  }
  return r;
}

void checkPassivity(ConvergenceForm form, const char* label) {
  // Tolerance. The held force does exactly the work the storage books for the *predicted* end of
  // the hold interval, x̃ + T·dx̃/dt. What remains is the prediction's miss: the step the force
  // itself causes (|h|·T²/m, semi-implicit Euler) and the target's acceleration (½·ẍ_d·T²), each
  // weighed by how fast the law's force changes over it. Relative to the stored energy the first
  // is about ρ = Fmax·T²/(m·x̃0), i.e. (ωT)² for ω² = Fmax/(m·x̃0): 3.5e-4 for the replica
  // profile on a unit mass, 5e-3 for the KUKA-like one. Hence tol = max(1e-3, ρ)·max_t V(t).
  std::mt19937 rng(form == ConvergenceForm::kEnergy ? 31 : 32);
  const int runs = 1000;
  const double t_end = 5.0;
  double worst_absorbed = 0.0, worst_margin = 0.0, worst_vs_tol = 0.0;
  double worst_by_profile[4] = {};  // min over runs of min(E, E − V)/Vmax, per profile family
  for (int run = 0; run < runs; ++run) {
    FicProfile p;
    switch (run % 4) {
      case 0:
        p = test::replicaLinear();
        break;
      case 1:
        p = test::kukaLinear();
        break;
      case 2:
        p = test::slowSaturating();
        break;
      default:
        p = test::randomProfile(rng);
        break;
    }
    if (run % 4 == 2) p.saturation = 0.1;  // slow profile, but keep the motions at a 0.1 m scale
    const auto kind = static_cast<TargetPath::Kind>((run / 4) % TargetPath::kKinds);
    const RunResult r = runOne(p, form, kind, t_end, rng, /*change_profile_online=*/run % 10 == 9);
    const double rho = p.max_force * kDt * kDt / p.linear_limit;    // unit mass
    const double tol = std::max(1e-3, rho) * r.max_stored + 1e-12;  // [J]; 1e-12: still runs
    EXPECT_GE(r.min_absorbed, -tol) << label << " run " << run << " kind " << kind;
    EXPECT_GE(r.min_margin, -tol) << label << " run " << run << " kind " << kind;
    if (r.max_stored > 1e-9) {
      worst_absorbed = std::min(worst_absorbed, r.min_absorbed / r.max_stored);
      worst_margin = std::min(worst_margin, r.min_margin / r.max_stored);
      double& w = worst_by_profile[run % 4];
      w = std::min(w, std::min(r.min_absorbed, r.min_margin) / r.max_stored);
    }
    worst_vs_tol = std::max(worst_vs_tol, -std::min(r.min_absorbed, r.min_margin) / tol);
  }
  std::printf(
      "[ measure ] %s, %d runs of %.0f s: min E/Vmax = %.3g, min (E - V)/Vmax = %.3g, "
      "worst dip = %.2f tol\n",
      label, runs, t_end, worst_absorbed, worst_margin, worst_vs_tol);
  std::printf(
      "[ measure ] %s, min(E, E - V)/Vmax by profile: replica %.3g, KUKA-like %.3g, slow %.3g, "
      "random %.3g\n",
      label, worst_by_profile[0], worst_by_profile[1], worst_by_profile[2], worst_by_profile[3]);
}

TEST(FicPassivity, EnergyFormNeverReturnsMoreThanItAbsorbed) {
  checkPassivity(ConvergenceForm::kEnergy, "energy form");
}

TEST(FicPassivity, PaperFormNeverReturnsMoreThanItAbsorbed) {
  checkPassivity(ConvergenceForm::kPaper, "paper form");
}

}  // namespace
}  // namespace fictel::fic
