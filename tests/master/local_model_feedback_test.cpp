// LocalModelFeedback: the contact model the master renders from the replica's delayed wrench.
// Unit tests of its geometry, and the property it exists for: a 1-D operator–device–link–replica
// loop with delay that stays put on the surface for any delay and K_H, where direct feedback
// oscillates once its loop gain exceeds one.
#include <algorithm>
#include <cmath>
#include <deque>
#include <random>

#include <gtest/gtest.h>

#include <fictel/master/local_model_feedback.h>

namespace fictel::master {
namespace {

constexpr double kK = 500.0;  // k̂ [N/m]
const Vec3 kUp(0.0, 0.0, 1.0);

LocalModelFeedback makeModel(LocalModelParams p = {}) {
  p.stiffness = kK;
  p.update_filter_s = 0.0;  // unit tests see each update at once
  p.normal_filter_s = 0.0;
  LocalModelFeedback m;
  EXPECT_TRUE(m.configure(p, 1e-3).ok());
  return m;
}

TEST(LocalModelFeedback, RejectsBadParametersByName) {
  LocalModelFeedback m;
  LocalModelParams p;
  p.stiffness = -1.0;
  EXPECT_NE(m.configure(p, 1e-3).message().find("local_model.stiffness"), std::string::npos);
  p = {};
  p.contact_full_n = p.contact_onset_n;
  EXPECT_NE(m.configure(p, 1e-3).message().find("contact_full_n"), std::string::npos);
  p = {};
  p.model_radius_m = std::nan("");
  EXPECT_NE(m.configure(p, 1e-3).message().find("model_radius_m"), std::string::npos);
  EXPECT_NE(m.configure({}, 0.0).message().find("dt"), std::string::npos);
}

TEST(LocalModelFeedback, FreeSpacePassesTheWrenchThrough) {
  LocalModelFeedback m = makeModel();
  const Vec3 h(0.3, -0.2, 0.5);  // below contact_full_n: no plane
  const LocalModelState& s = m.update(h, Vec3::Zero(), true, Vec3::Zero(), Vec3(0, 0, -0.01));
  EXPECT_FALSE(s.has_plane);
  EXPECT_TRUE(s.force_W.isApprox(h));
}

TEST(LocalModelFeedback, AtTheAnchorItRendersTheMeasuredForceAndStiffensAroundIt) {
  LocalModelFeedback m = makeModel();
  const Vec3 x0(0.5, 0.0, 0.30);       // the command the replica followed
  const Vec3 x_meas(0.5, 0.0, 0.31);   // 1 cm above it: pressed 1 cm into a stiff table
  const Vec3 h(1.0, -0.5, kK * 0.01);  // 5 N up plus some friction
  const LocalModelState& at = m.update(h, x_meas, true, x0, x0);
  ASSERT_TRUE(at.has_plane);
  EXPECT_LT((at.force_W - h).norm(), 1e-9);  // steady state: exactly what the replica measured
  // 2 mm deeper: k̂·2 mm more along the normal.
  const Vec3 deeper = x0 - 0.002 * at.normal_W;
  const double f_deeper = m.update(h, x_meas, true, x0, deeper).force_W.dot(at.normal_W);
  EXPECT_NEAR(f_deeper - h.dot(at.normal_W), kK * 0.002, 1e-9);
  // Lifted above the plane: nothing, and no friction without a normal force.
  const Vec3 above = x_meas + 0.005 * at.normal_W;
  EXPECT_LT(m.update(h, x_meas, true, x0, above).force_W.norm(), 1e-12);
}

TEST(LocalModelFeedback, ASaturatedReplicaDoesNotPushThePlanePastTheTool) {
  // 50 N from a replica 2 cm past a stiff surface (its FIC beyond the linear range): f/k̂ = 10 cm
  // would put the plane 8 cm above the table; the face is where the tool stopped, exactly (the
  // sensor's margin decides that the force is saturated; it is not added to the depth).
  LocalModelParams p;
  p.bound_margin_n = 3.0;
  LocalModelFeedback m = makeModel(p);
  const Vec3 x0(0.5, 0.0, 0.28), x_meas(0.5, 0.0, 0.30);
  const LocalModelState& s = m.update(Vec3(0, 0, 50.0), x_meas, true, x0, x0);
  ASSERT_TRUE(s.has_plane);
  EXPECT_NEAR(s.plane_point_W.z(), 0.30, 1e-12);
  EXPECT_NEAR(s.force_W.z(), kK * 0.02, 1e-9);  // what the replica's spring gives there
}

TEST(LocalModelFeedback, ThePlaneDepthIsContinuousInTheForce) {
  // From f/k̂ (a force the spring stopped at x explains, up to the margin) to x itself (a
  // saturated replica): no force makes the plane jump.
  LocalModelParams p;
  p.bound_margin_n = 3.0;
  const Vec3 x0(0.5, 0.0, 0.28), x_meas(0.5, 0.0, 0.30);
  double last = -1.0;
  for (double f = p.contact_full_n; f <= 30.0; f += 0.01) {
    LocalModelFeedback m = makeModel(p);
    const double z = m.update(Vec3(0, 0, f), x_meas, true, x0, x0).plane_point_W.z();
    if (f <= kK * 0.02 + 3.0) {
      EXPECT_NEAR(z, x0.z() + f / kK, 1e-12) << f;
    }
    if (f >= kK * 0.02 + 6.0) {
      EXPECT_NEAR(z, x_meas.z(), 1e-12) << f;
    }
    if (last > 0.0) {
      EXPECT_LT(std::abs(z - last), 0.011 / kK + 1e-12) << f;  // steps of 0.01 N
    }
    last = z;
  }
}

TEST(LocalModelFeedback, ThePlaneRecedesWithoutForceAndIsForgottenWhenLeftBehind) {
  LocalModelFeedback m = makeModel();
  const Vec3 x0(0.5, 0.0, 0.30);
  ASSERT_TRUE(m.update(Vec3(0, 0, 5.0), x0 + 0.01 * kUp, true, x0, x0).has_plane);
  // No force with the command 5 mm below the plane: the surface is lower than the model said.
  const Vec3 x1 = x0 + 0.005 * kUp;
  const LocalModelState& s1 = m.update(Vec3::Zero(), x1, true, x1, x1);
  ASSERT_TRUE(s1.has_plane);
  EXPECT_NEAR(s1.plane_point_W.z(), x1.z(), 1e-12);
  // Lifted 3 cm off: forgotten.
  const Vec3 x2 = x0 + 0.04 * kUp;
  EXPECT_FALSE(m.update(Vec3::Zero(), x2, true, x2, x2).has_plane);
  // A new plane, then the command moves 5 cm across it (to another surface): forgotten.
  ASSERT_TRUE(m.update(Vec3(0, 0, 5.0), x0 + 0.01 * kUp, true, x0, x0).has_plane);
  EXPECT_FALSE(
      m.update(Vec3(0, 0, 5.0), x0 + 0.01 * kUp, true, x0, x0 + Vec3(0, 0.05, 0)).has_plane);
}

TEST(LocalModelFeedback, NonFiniteInputsResetAndNeverRenderNonFinite) {
  LocalModelFeedback m = makeModel();
  const Vec3 x0(0.5, 0.0, 0.30);
  ASSERT_TRUE(m.update(Vec3(0, 0, 5.0), x0, true, x0, x0).has_plane);
  const double nan = std::nan("");
  const LocalModelState& s = m.update(Vec3(0, 0, nan), x0, true, x0, x0);
  EXPECT_FALSE(s.has_plane);
  EXPECT_TRUE(s.force_W.allFinite());
  EXPECT_TRUE(m.update(Vec3(0, 0, 5.0), x0, true, x0, Vec3(nan, 0, 0)).force_W.allFinite());
}

// ---- The delayed loop, in 1-D ------------------------------------------------------------------

struct LoopCase {
  double delay_s;    // one way
  double k_h;        // haptic gain
  double k_env;      // environment stiffness [N/m] (in series with the replica's K0 = k̂)
  bool local_model;  // else direct K_H·h_e
  int feedback_period_ms = 100;  // 10 Hz
};

struct LoopResult {
  double speed_rms = 0.0;     // handle speed over the last 5 s [m/s]
  double force_spread = 0.0;  // max − min of the replica's force over the last 5 s [N]
  double felt_error = 0.0;    // |felt − K_H·h| at the end, relative
  bool lost_contact = false;  // the replica's force fell to zero in the last 5 s
};

// Operator hand (300 N/m, 10 N·s/m) on a 0.2 kg handle, intending 3 cm below a surface at z = 0.
// The handle is the command (scale 1); commands reach the replica after the delay; the replica
// (an FIC spring K0 = k̂ against the environment, first-order lag 20 ms) returns its force and
// tool position at the feedback rate (10 Hz), again after the delay.
LoopResult runLoop(const LoopCase& c) {
  constexpr double dt = 1e-3, m = 0.2, k_hand = 300.0, d_hand = 10.0, x_int = -0.03;
  constexpr double duration = 30.0;
  const auto lag = static_cast<std::size_t>(std::lround(c.delay_s / dt));
  LocalModelFeedback model;
  LocalModelParams p;  // the scenario defaults: filtered updates
  p.stiffness = kK;
  EXPECT_TRUE(model.configure(p, dt).ok());
  const double k_series = 1.0 / (1.0 / kK + 1.0 / c.k_env);

  std::deque<double> commands(lag + 1, 0.0);  // the command wire
  struct Fb {
    double h, x_meas, anchor;
  };
  std::deque<std::pair<double, Fb>> feedback;  // (arrival time, message)
  Fb held{0.0, 0.0, 0.0};
  bool has_fb = false;
  double x = 0.0, v = 0.0, h = 0.0;
  LoopResult r;
  double lo = 1e9, hi = -1e9, speed2 = 0.0;
  int n_tail = 0;
  for (int k = 0; k * dt < duration; ++k) {
    const double t = k * dt;
    // Replica: the delayed command; the force relaxes to the steady map with a 20 ms lag.
    const double x_cmd = commands.front();
    const double h_ss = k_series * std::max(0.0, -x_cmd);
    h += dt / 0.02 * (h_ss - h);
    const double x_tool = h > 0.0 ? -h / c.k_env : x_cmd;
    if (k % c.feedback_period_ms == 0) feedback.push_back({t + c.delay_s, {h, x_tool, x_cmd}});
    while (!feedback.empty() && feedback.front().first <= t + 1e-12) {
      held = feedback.front().second;
      has_fb = true;
      feedback.pop_front();
    }
    // Master: render, then the handle moves.
    double felt = 0.0;
    if (has_fb) {
      felt = c.local_model ? model
                                 .update(Vec3(0, 0, held.h), Vec3(0, 0, held.x_meas), true,
                                         Vec3(0, 0, held.anchor), Vec3(0, 0, x))
                                 .force_W.z()
                           : held.h;
      felt *= c.k_h;
    }
    const double f_dev = std::clamp(felt, -12.0, 12.0);  // the device's limit
    v += dt * (k_hand * (x_int - x) - d_hand * v + f_dev) / m;
    x += dt * v;
    commands.push_back(x);
    commands.pop_front();
    if (t > duration - 5.0) {
      lo = std::min(lo, h);
      hi = std::max(hi, h);
      speed2 += v * v;
      ++n_tail;
      r.lost_contact = r.lost_contact || h < 0.1;
      r.felt_error = std::abs(f_dev - c.k_h * h) / std::max(1e-9, c.k_h * h);
    }
  }
  r.speed_rms = std::sqrt(speed2 / n_tail);
  r.force_spread = hi - lo;
  return r;
}

TEST(LocalModelFeedbackLoop, HoldsStillOnAnySurfaceForAnyDelayAndGain) {
  // The small-gain argument of the header: k̂ ≥ k/2 for every environment (k ≤ K0 = k̂), so the
  // loop settles for any delay and K_H. 60 random cases: delay 0–2 s, K_H 0.1–1, soft to rigid.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> delay(0.0, 2.0), kh(0.1, 1.0),
      log_k(std::log(150.0), std::log(1e5));
  for (int i = 0; i < 60; ++i) {
    const LoopCase c{delay(rng), kh(rng), std::exp(log_k(rng)), true};
    const LoopResult r = runLoop(c);
    SCOPED_TRACE(::testing::Message() << "delay " << c.delay_s << " s, K_H " << c.k_h << ", k_env "
                                      << c.k_env << " N/m");
    EXPECT_LT(r.speed_rms, 1e-4);     // the handle is still
    EXPECT_LT(r.force_spread, 0.05);  // the replica's force is steady [N]
    EXPECT_FALSE(r.lost_contact);     // no bounce
    EXPECT_LT(r.felt_error, 0.02);    // and the operator feels K_H·h_e
  }
}

TEST(LocalModelFeedbackLoop, DirectFeedbackOscillatesOnceItsLoopGainExceedsOne) {
  // The same loop with K_H·h_e rendered as received: gain K_H·k/k_hand = 1·497/300 > 1 on a rigid
  // surface. Without delay and at 1 kHz it settles; the 10 Hz sample-and-hold alone, or a delay,
  // makes it oscillate — what the model removes.
  const LoopResult no_delay = runLoop({0.0, 1.0, 1e5, false, 1});
  EXPECT_LT(no_delay.speed_rms, 1e-4);
  for (double d : {0.0, 0.25, 0.5, 1.0}) {
    const LoopResult r = runLoop({d, 1.0, 1e5, false});
    SCOPED_TRACE(::testing::Message() << "delay " << d);
    EXPECT_GT(r.force_spread, 1.0);
    EXPECT_GT(r.speed_rms, 1e-3);
  }
  // Below gain one (K_H 0.3: 0.5) direct feedback settles too, slowly: the model is needed when
  // the operator wants to feel the replica's force fully.
  EXPECT_LT(runLoop({0.5, 0.3, 1e5, false}).force_spread, 0.05);
}

}  // namespace
}  // namespace fictel::master
