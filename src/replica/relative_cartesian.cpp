#include <fictel/math/tolerances.h>
#include <fictel/replica/grasp_closing.h>
#include <fictel/replica/relative_cartesian.h>

namespace fictel::replica {

fic::NlpdParams RelativeCartesianParams::defaultNlpd() {
  // Twice the arms' own linear stiffness in its linear range (1000 N/m up to 1 cm, 20 N at most;
  // 20 Nm/rad up to 0.05 rad, 2 Nm at most). Carrying an object 5 cm/s while turning it
  // 0.3 rad/s (tests/integration/bimanual_loop_test.cpp), the arms' own tracking lags moved the
  // hands up to 13 mm apart without it; switched on as the motion started, 9 mm at 200 N/m and
  // 5 mm at 1000 N/m; on before it started, 2.7 mm at 1000 N/m. It squeezes, never carries, and
  // stays soft enough not to crush a held object on its own: 20 N at most.
  fic::NlpdParams p;
  p.linear = {1000.0, 0.01, 0.03, 20.0};
  p.angular = {20.0, 0.05, 0.2, 2.0};
  p.damping_linear = 10.0;
  p.damping_angular = 0.5;
  // The IC's deadbands (configs/gains.yaml): the FIC phase does not chatter on sensor-level motion.
  p.deadband_linear = 0.03;
  p.deadband_angular = 0.05;
  return p;
}

std::string RelativeCartesianParams::validate(const std::string& prefix) const {
  if (auto e = nlpd.validate(prefix); !e.empty()) return e;
  if (auto e = params::checkDeclared(*this, prefix); !e.empty()) return e;
  return {};
}

Status RelativeCartesianController::configure(const RelativeCartesianParams& params, double dt) {
  if (auto e = params.validate(); !e.empty()) return Status::invalid(e);
  if (!(dt > 0.0)) return Status::invalid("bimanual.relative: the period must be > 0");
  fic::NlpdParams nlpd = params.nlpd;
  nlpd.sample_period = dt;
  if (Status s = nlpd_.configure(nlpd, "bimanual.relative"); !s.ok()) return s;
  ramp_.configure(params.switch_ramp_s, dt);
  ramp_.reset(false);
  params_ = params;
  configured_ = true;
  out_ = RelativeCartesianOutput{};
  return {};
}

math::Pose RelativeCartesianController::grasp() const {
  return closedGrasp(grasp_lr_, closing_ - closing_at_reference_);
}

Status RelativeCartesianController::reset(const math::Pose& grasp_lr, bool on) {
  if (!configured_) return Status::invalid("bimanual.relative: reset() before configure()");
  if (!math::isFinite(grasp_lr) || grasp_lr.q.norm() < math::kDegenerateQuaternionNorm) {
    return Status::invalid("bimanual.relative: the grasp pose must be finite");
  }
  grasp_lr_ = {grasp_lr.p, grasp_lr.q.normalized()};
  closing_at_reference_ = closing_;  // the grasp given is the one held now, as closed now
  nlpd_.reset();
  ramp_.reset(on);
  out_ = RelativeCartesianOutput{};
  out_.weight = ramp_.weight();
  return {};
}

const RelativeCartesianOutput& RelativeCartesianController::update(const math::Pose& x_left,
                                                                   const Vec6& twist_left,
                                                                   const math::Pose& x_right,
                                                                   const Vec6& twist_right,
                                                                   bool on) {
  const bool finite = math::isFinite(x_left) && math::isFinite(x_right) && twist_left.allFinite() &&
                      twist_right.allFinite();
  if (!configured_ || !finite) {
    out_.wrench_left.setZero();
    out_.wrench_right.setZero();
    return out_;
  }
  if (on && ramp_.weight() == 0.0 && !ramp_.requested()) {
    grasp_lr_ = x_left.inverse() * x_right;  // switched on from off: start relaxed
    closing_at_reference_ = closing_;
    nlpd_.reset();
  }
  ramp_.request(on);
  out_.weight = ramp_.update();
  const math::Pose goal = x_left * grasp();
  Mat6 a = Mat6::Identity();
  a.topRightCorner<3, 3>() = -math::skew(goal.p - x_left.p);
  const Vec6 rel_twist = twist_right - a * twist_left;
  out_.pose_error = math::poseError(goal, x_right);
  const Vec6 h =
      out_.weight > 0.0 ? nlpd_.update(out_.pose_error, -rel_twist, rel_twist) : Vec6::Zero();
  out_.wrench_right = out_.weight * h;
  out_.wrench_left = -(a.transpose() * out_.wrench_right);
  return out_;
}

}  // namespace fictel::replica
