#include <algorithm>
#include <cmath>
#include <limits>

#include <fictel/math/tolerances.h>
#include <fictel/replica/motion_adaptation.h>
#include <fictel/replica/motion_adaptation_terms.h>

namespace fictel::replica {
namespace {

// [1/m²] the weight of the pull back into the envelope: a thousand times the pose task's, so a
// target outside cannot hold the pose out.
constexpr double kEnvelopeRecoveryWeight = 1e6;

}  // namespace

const char* toString(MotionAdaptationStatus status) {
  switch (status) {
    case MotionAdaptationStatus::ok:
      return "ok";
    case MotionAdaptationStatus::qp_failed:
      return "qp_failed";
    case MotionAdaptationStatus::not_reset:
      return "not_reset";
  }
  return "unknown";
}

Status MotionAdaptation::configure(const MotionAdaptationParams& params,
                                   const robot::JointLimits& limits, const robot::ArmModel& model) {
  if (auto err = params.validate(); !err.empty()) return Status::invalid(err);
  if (auto err = validateMotionAdaptationLimits(limits, params.joint_limit_margin); !err.empty()) {
    return Status::invalid(err);
  }
  const int control = model.siteId(params.control_site);
  if (control < 0) {
    return Status::invalid("motion_adaptation.control_site: the model has no site '" +
                           params.control_site + "'");
  }
  const int flange = model.siteId(params.flange_site);
  if (flange < 0) {
    return Status::invalid("motion_adaptation.flange_site: the model has no site '" +
                           params.flange_site + "'");
  }
  params_ = params;
  limits_ = limits;
  control_site_ = control;
  flange_site_ = flange;
  step_max_ = params.dt * params.velocity_factor * limits.qd_max;
  tau_limit_ = params.torque_factor * limits.tau_max;

  qp::Settings settings;
  settings.warm_start = true;  // consecutive ticks differ little: start from the last active set
  settings.compute_kkt_residuals = false;
  const int rows = kArmDof + params.envelope.rows();
  if (Status s = solver_.configure(kArmDof, 0, rows, settings); !s.ok()) return s;
  problem_.resize(kArmDof, 0, rows);
  dq_ = Eigen::VectorXd::Zero(kArmDof);
  configured_ = true;
  reset_ = false;
  out_ = MotionAdaptationOutput{};
  return {};
}

Status MotionAdaptation::reset(const robot::ArmModel& model, robot::ArmData& data,
                               const JointVec& q_measured) {
  if (!configured_ || !q_measured.allFinite()) {
    reset_ = false;
    out_.status = MotionAdaptationStatus::not_reset;
    return Status::invalid(configured_
                               ? "motion_adaptation: reset() with a non-finite measured q"
                               : "motion_adaptation: reset() before a successful configure()");
  }
  q_a_ = q_measured;
  model.compute(q_a_, JointVec::Zero(), data);
  x_a_ = data.sitePose(control_site_);
  last_target_ = x_a_;
  q_posture_ = params_.posture_from_reset ? q_measured : params_.q_posture;
  allowance_set_ = false;  // the first update() sets it, with that tick's payload
  sphere_hold_.fill(false);
  solver_.resetWarmStart();
  out_ = MotionAdaptationOutput{};
  out_.q_adapted = q_a_;
  out_.x_adapted = x_a_;
  out_.x_reference = x_a_;
  out_.tau_static = data.gravity();
  out_.status = MotionAdaptationStatus::ok;
  reset_ = true;
  return {};
}

void MotionAdaptation::setPosture(const JointVec& q_posture) {
  if (q_posture.allFinite()) q_posture_ = q_posture;
}

const MotionAdaptationOutput& MotionAdaptation::update(const robot::ArmModel& model,
                                                       robot::ArmData& data,
                                                       const math::Pose& x_target,
                                                       const LoadParams* payload) {
  if (!reset_) {
    out_.status = MotionAdaptationStatus::not_reset;
    return out_;
  }
  out_.target_rejected =
      !math::isFinite(x_target) || x_target.q.norm() < math::kDegenerateQuaternionNorm;
  if (!out_.target_rejected) last_target_ = {x_target.p, x_target.q.normalized()};

  // `data` sits at q_a (left there by reset() or the previous update()) unless someone else
  // computed it since; only positions matter below, so zero velocity is as good as the last q̇.
  if (data.q() != q_a_) model.compute(q_a_, JointVec::Zero(), data);
  data.siteJacobian(control_site_, jac_);
  computeStaticTorque(data, flange_site_, payload, jac_flange_, static_);
  buildProblem(x_a_, last_target_);

  out_.qp_status = solver_.solve(problem_, dq_, report_);
  out_.qp_iterations = report_.iterations;
  if (out_.qp_status != qp::SolveStatus::optimal || !dq_.allFinite()) {
    failTick();
    return out_;
  }

  // The solver meets the bounds to its tolerance; clamping makes them exact.
  JointVec dq;
  MotionAdaptationActiveSet active;
  for (int i = 0; i < kArmDof; ++i) {
    dq[i] = std::clamp(dq_[i], problem_.lb[i], problem_.ub[i]);
    const auto bit = static_cast<std::uint8_t>(1u << i);
    const int side = solver_.boundSide(i);
    const bool from_limit =
        (side > 0 && (lower_from_limit_ & bit)) || (side < 0 && (upper_from_limit_ & bit));
    if (side != 0) (from_limit ? active.joint_limit : active.velocity) |= bit;
    if (solver_.rowSide(i) != 0) active.torque |= bit;
  }
  for (int r = kArmDof; r < problem_.numIneq(); ++r) {
    if (solver_.rowSide(r) != 0)
      active.envelope |=
          static_cast<std::uint16_t>(1u << (r - kArmDof + (params_.envelope.box ? 0 : 3)));
  }
  // A sphere that holds the target out limits the command as its row does (the operator's
  // residual range of motion is rendered from this).
  for (std::size_t k = 0; k < params_.envelope.forbidden.size(); ++k) {
    if (sphere_hold_[k]) active.envelope |= static_cast<std::uint16_t>(1u << (3 + k));
  }
  // The tool's speed bound: the same step, shorter (every row still holds; workspace_envelope.h).
  const double s = toolSpeedScale(jac_, dq, params_.dt, params_.envelope.max_speed,
                                  params_.envelope.max_angular_speed);
  if (s < 1.0) {
    dq *= s;
    active.tool_speed = true;
  }
  q_a_ += dq;
  const JointVec qd = dq / params_.dt;
  model.compute(q_a_, qd, data);
  x_a_ = data.sitePose(control_site_);

  out_.status = MotionAdaptationStatus::ok;
  out_.active = active;
  out_.q_adapted = q_a_;
  out_.qd_adapted = qd;
  out_.x_adapted = x_a_;
  out_.twist_adapted = jac_ * qd;
  out_.tau_static = static_.tau + static_.dtau * dq;
  return out_;
}

void MotionAdaptation::buildProblem(const math::Pose& x_a, const math::Pose& target) {
  // Before the error: a target pressed into a forbidden sphere stays on its near side.
  const math::Pose held = heldOutsideSpheres(x_a, target);
  const Vec6 e = clampedPoseError(params_, held, x_a, out_.x_reference, out_.target_error);
  JointMat h;
  JointVec g;
  armCost(params_, jac_, e, q_a_, q_posture_, static_, h, g);
  problem_.H = h;
  problem_.g = g;

  // Static torque rows |τ₀ + T·Δq| ≤ allowance (motion_adaptation_terms.h).
  problem_.C.topRows<kArmDof>() = static_.dtau;
  updateTorqueAllowance(tau_limit_, static_.tau, allowance_set_, tau_allowance_);
  for (int i = 0; i < kArmDof; ++i) {
    problem_.l[i] = -tau_allowance_[i] - static_.tau[i];
    problem_.u[i] = tau_allowance_[i] - static_.tau[i];
  }
  allowance_set_ = true;
  buildEnvelopeRows(x_a.p);

  JointStepBounds bounds;
  jointStepBounds(params_, limits_, step_max_, q_a_, bounds);
  lower_from_limit_ = bounds.lower_from_limit;
  upper_from_limit_ = bounds.upper_from_limit;
  problem_.lb = bounds.lb;
  problem_.ub = bounds.ub;
}

math::Pose MotionAdaptation::heldOutsideSpheres(const math::Pose& x_a, const math::Pose& target) {
  // A target inside a forbidden sphere is held on the side the pose met it from: moved out along
  // the normal at the pose where the target went in (frozen until the target leaves the sphere)
  // to the tangent plane there, which then acts as a wall. Left as it is, a target pressed in
  // past the centre has its closest allowed point on the far side: the adapted pose raced around
  // the surface at the joints' speed and the tool, lagging it, cut through the sphere (1 cm,
  // tests/console/rig_view_test.cpp). With the normal of the present pose instead of a frozen
  // one, the held target moves sideways as the pose does, and it still ran around.
  math::Pose held = target;
  const auto& spheres = params_.envelope.forbidden;
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const ForbiddenSphere& s = spheres[k];
    const Vec3 to_target = target.p - s.center;
    if (!(to_target.squaredNorm() < s.radius * s.radius)) {
      sphere_hold_[k] = false;
      continue;
    }
    if (!sphere_hold_[k]) {
      const Vec3 d = x_a.p - s.center;
      const double dist = d.norm();
      sphere_normal_[k] = dist > 1e-12 ? Vec3(d / dist) : Vec3::UnitZ();
      sphere_hold_[k] = true;
    }
    const Vec3& n = sphere_normal_[k];
    held.p += std::max(0.0, s.radius - n.dot(to_target)) * n;
  }
  return held;
}

void MotionAdaptation::buildEnvelopeRows(const Vec3& p) {
  // Linearised at the adapted pose. A side that would exclude Δq = 0 (the pose already outside:
  // a reset there, or the O(Δq²) excess of the last step) is relaxed to 0 — never further out, so
  // the QP stays feasible — and a cost pulls the pose back in. Without the pull the excess of a
  // pose pressed against a face by its target would ratchet outwards, tick after tick (0.3 mm
  // was measured at a corner of the box).
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const WorkspaceEnvelope& env = params_.envelope;
  auto pullBack = [&](const auto& row, double needed) {  // ½w(row·Δq − needed)²
    const double step = std::clamp(needed, -params_.position_clamp, params_.position_clamp);
    problem_.H.noalias() += kEnvelopeRecoveryWeight * (row.transpose() * row);
    problem_.g.noalias() -= kEnvelopeRecoveryWeight * step * row.transpose();
  };
  int row = kArmDof;
  if (env.box) {
    for (int a = 0; a < 3; ++a, ++row) {
      problem_.C.row(row) = jac_.row(a);
      const double lo = env.box_min[a] - p[a], hi = env.box_max[a] - p[a];
      problem_.l[row] = std::min(lo, 0.0);
      problem_.u[row] = std::max(hi, 0.0);
      if (lo > 0.0) pullBack(jac_.row(a), lo);
      if (hi < 0.0) pullBack(jac_.row(a), hi);
    }
  }
  for (const ForbiddenSphere& s : env.forbidden) {
    const Vec3 d = p - s.center;
    const double dist = d.norm();
    // At the centre any direction is outward; the row then only forbids going deeper along it.
    const Vec3 n = dist > 1e-12 ? Vec3(d / dist) : Vec3::UnitZ();
    const Eigen::Matrix<double, 1, kArmDof> c = n.transpose() * jac_.topRows<3>();
    problem_.C.row(row) = c;
    problem_.l[row] = std::min(s.radius - dist, 0.0);
    problem_.u[row] = kInf;
    if (dist < s.radius) pullBack(c, s.radius - dist);
    ++row;
  }
}

void MotionAdaptation::failTick() {
  // Keep the last feasible state: the IC holds it until a QP succeeds again. Should the torque
  // rows have caused it (a heavier payload declared at this pose), accept the present static
  // torque as the allowance, so that "do not get worse" (Δq = 0) is feasible next tick.
  solver_.resetWarmStart();
  if (static_.tau.allFinite()) tau_allowance_ = tau_allowance_.cwiseMax(static_.tau.cwiseAbs());
  ++out_.failures;
  out_.status = MotionAdaptationStatus::qp_failed;
  out_.active = {};
  out_.q_adapted = q_a_;
  out_.qd_adapted.setZero();
  out_.x_adapted = x_a_;
  out_.twist_adapted.setZero();
  out_.tau_static = static_.tau;
}

}  // namespace fictel::replica
