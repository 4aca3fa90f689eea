// Passivity audit of the interaction controller in closed loop: over random runs in contact (the
// stiff table and the soft block of the contact scene, targets inside them and in free space, IC
// terms switched at random), the energy each term delivers to the arm, ∫τ_termᵀq̇ dt, against what
// its own storage lost. A passive term never delivers more than its storage held.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include <fictel/replica/postural_pd.h>
#include <fictel/scenarios/replica_rig.h>
#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {
namespace {

struct TermLedger {
  double delivered = 0.0;       // ∫ τᵀq̇ dt: energy the term put into the arm [J]
  double peak_excess = -1e300;  // max over time of delivered − (V(0) − V(t)) [J]
  double supplied = 0.0;  // energy put in through the term's input port (a moving reference) [J]
  double supplied_abs = 0.0;  // ∫|supplied power|: the scale the excess compares with
  void add(double power_dt, double storage_drop, double supplied_dt = 0.0) {
    delivered += power_dt;
    supplied += supplied_dt;
    supplied_abs += std::abs(supplied_dt);
    peak_excess = std::max(peak_excess, delivered - storage_drop - supplied);
  }
};

struct Audit {
  TermLedger nlpd, posture, dynamics, guards;
  double posture_bound = 0.0;  // ∫ |ẋ|·|J̄ᵀ K e| dt: the bound on the postural spring's exchange
};

// Postural spring storage ½ eᵀ K e (weighted by the switch).
double posturalEnergy(const replica::PosturalParams& p, const JointVec& q, const JointVec& q_ref,
                      double w) {
  const JointVec e = q_ref - q;
  return 0.5 * w * e.dot(p.stiffness.cwiseProduct(e));
}

Audit runAudit(std::uint32_t seed) {
  // Ideal velocity sensing for the bookkeeping (the power uses the plant's true q̇); the model
  // mismatch of the teleop scenarios stays.
  ReplicaRig rig(loadScenarioConfig(
      "contact-hold",
      {"plant.sensors.qd_std=0", "plant.sensors.tau_std=0", "plant.collision.force_limit_n=0"}));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> dx(-0.03, 0.03), dy(-0.06, 0.06), dz(-0.05, 0.01);
  std::bernoulli_distribution flip(0.002);
  replica::ArmCommand cmd = rig.holdCommand();
  const math::Pose start = rig.startPose();
  const auto& ic_params = rig.controller().params().ic;
  Audit a;
  double v_nlpd0 = rig.controller().ic().nlpd().storedEnergy(), v_post0 = 0.0;
  bool first = true;
  math::Pose x_d_prev = rig.startPose();
  JointVec q_ref_prev = rig.state().q;
  double w_post_prev = 0.0;
  for (int k = 0; k < 8000; ++k) {
    if (k % 1000 == 0) {  // a new target: into the table, the block, or the air
      cmd.x_d.p = start.p + Vec3(dx(rng), dy(rng), dz(rng));
    }
    if (flip(rng)) cmd.switches.postural = !cmd.switches.postural;
    if (flip(rng)) cmd.switches.dynamics_compensation = !cmd.switches.dynamics_compensation;
    const robot::ArmState before = rig.state();
    if (!rig.step(cmd)) break;
    const replica::InteractionOutput& o = rig.output().ic;
    // The torque acted over this step; the power uses the velocity over the step (mean of the
    // two samples, the plant's true values).
    const JointVec qd = 0.5 * (before.qd + rig.state().qd);
    const double dt = rig.dt();
    const double v_post =
        posturalEnergy(ic_params.posture, rig.state().q, rig.output().ma.q_adapted, o.w_posture);
    if (first) {
      v_post0 = v_post;
      first = false;
    }
    // Input ports: the NLPD's target x_d (the MA's output) and the posture's q_ref move; the
    // energy they supply is h·Δx_d and (K e)ᵀΔq_ref (the wrench of this step, the reference's
    // step).
    const math::Pose& x_d = rig.output().ma.x_adapted;
    const Vec6 dx_d = math::poseError(x_d, x_d_prev);
    x_d_prev = x_d;
    const JointVec& q_ref = rig.output().ma.q_adapted;
    const JointVec spring =
        o.w_posture * ic_params.posture.stiffness.cwiseProduct(q_ref - before.q);
    // Ramping the switch changes the storage by ½Δw·eᵀKe: supplied by the switch, not the arm.
    const double post_in =
        spring.dot(q_ref - q_ref_prev) +
        posturalEnergy(ic_params.posture, rig.state().q, q_ref, o.w_posture - w_post_prev);
    q_ref_prev = q_ref;
    w_post_prev = o.w_posture;
    a.nlpd.add(o.tau_nlpd.dot(qd) * dt, v_nlpd0 - rig.controller().ic().nlpd().storedEnergy(),
               o.wrench_nlpd.dot(dx_d));
    a.posture.add(o.tau_posture.dot(qd) * dt, v_post0 - v_post, post_in);
    // What the null-space projection of the spring exchanges with the task: q̇ᵀ(Nᵀ − I)·wKe.
    if (o.w_posture > 0.0) {
      replica::PosturalParams springs = ic_params.posture;
      springs.damping.setZero();
      Jacobian jac;
      rig.icData().siteJacobian(rig.controller().ic().controlSite(), jac);
      const JointVec projected =
          o.w_posture * replica::posturalTorque(springs, before.q, before.qd, q_ref, jac,
                                                rig.icData().massMatrix());
      a.posture_bound += std::abs(qd.dot(projected - spring)) * dt;
    }
    a.dynamics.add(o.tau_dynamics.dot(qd) * dt, 0.0);
    a.guards.add(o.tau_guard.dot(qd) * dt, 0.0);
  }
  return a;
}

TEST(IcPassivityAudit, EveryTermDeliversNoMoreThanItsStorageHeld) {
  double worst_nlpd = -1e300, worst_post = -1e300, worst_dyn = -1e300, worst_guard = -1e300;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const Audit a = runAudit(seed);
    worst_nlpd = std::max(worst_nlpd, a.nlpd.peak_excess);
    worst_post = std::max(worst_post, a.posture.peak_excess);
    worst_dyn = std::max(worst_dyn, a.dynamics.peak_excess);
    worst_guard = std::max(worst_guard, a.guards.peak_excess);
    SCOPED_TRACE(seed);
    // NLPD: passive with respect to its target port, up to the sampling of that port (the force
    // of a tick times the target's step): within 1 % of the energy the target moved through it.
    EXPECT_LE(a.nlpd.peak_excess, 0.01 * a.nlpd.supplied_abs + 1e-3);
    // Postural PD: its damper only dissipates; what is left is the spring's exchange with the task
    // through the null-space projection, bounded by ∫|q̇ᵀ(Nᵀ − I)wKe|.
    EXPECT_LE(a.posture.peak_excess, a.posture_bound + 1e-6);
    // (C − ½Ṁ)q̇ is workless up to the finite-difference Ṁ (the full C q̇ delivered 0.02 J here).
    EXPECT_LE(a.dynamics.peak_excess, 1e-3);
    // The guards are dampers (and a spring far from these targets): never a source.
    EXPECT_LE(a.guards.peak_excess, 1e-9);
    std::printf(
        "[measured] seed %u: excess energy NLPD %.3g J (of %.3g J supplied by the target), "
        "postural %.3g J (exchange bound %.3g J), C(q,q̇)q̇ %.3g J, guards %.3g J\n",
        seed, a.nlpd.peak_excess, a.nlpd.supplied_abs, a.posture.peak_excess, a.posture_bound,
        a.dynamics.peak_excess, a.guards.peak_excess);
  }
  std::printf(
      "[measured] worst excess: NLPD %.3g J, postural %.3g J, C(q,q̇)q̇ %.3g J, guards %.3g J\n",
      worst_nlpd, worst_post, worst_dyn, worst_guard);
}

}  // namespace
}  // namespace fictel::scenarios
