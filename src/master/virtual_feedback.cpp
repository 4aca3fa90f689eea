#include <algorithm>
#include <cmath>

#include <fictel/master/virtual_feedback.h>
#include <fictel/math/param_check.h>
#include <fictel/math/se3.h>
#include <fictel/math/tolerances.h>

namespace fictel::master {
namespace {

// φ̇ for R = exp(φ) turning at the spatial angular velocity ω: φ̇ = J_l⁻¹(φ)·ω with
// J_l⁻¹ = I − ½[φ]× + (1/θ² − (1 + cos θ)/(2θ sin θ))·[φ]×².
Vec3 rotationVectorRate(const Vec3& phi, const Vec3& omega) {
  const double theta = phi.norm();
  const Mat3 S = math::skew(phi);
  double c;
  if (theta < 1e-4) {
    c = 1.0 / 12.0 + theta * theta / 720.0;
  } else {
    c = 1.0 / (theta * theta) - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  }
  return omega - 0.5 * (S * omega) + c * (S * (S * omega));
}

// One-pole low-pass coefficient for a filter time constant tau (0 = pass-through).
double lowPassAlpha(double tau, double dt) {
  return tau > 0.0 ? dt / (tau + dt) : 1.0;
}

// Resistive force against a lag: −F(max(0, |lag|·k − deadzone))·laĝ.
Vec3 lagForce(const fic::FicProfile& profile, const Vec3& lag, double k, double deadzone) {
  const double n = lag.norm();
  if (!(n > 0.0)) return Vec3::Zero();
  const double e = std::max(0.0, n * k - deadzone);
  return -profile.force(e) * (lag / n);
}

}  // namespace

bool parseFeedbackSource(std::string_view name, FeedbackSource& out) {
  for (const auto& s : kFeedbackSourceNames) {
    if (name == s.name) {
      out = s.value;
      return true;
    }
  }
  return false;
}

const char* feedbackSourceName(FeedbackSource source) {
  for (const auto& s : kFeedbackSourceNames) {
    if (s.value == source) return s.name;
  }
  return "?";
}

bool parseFeedbackMethod(std::string_view name, FeedbackMethod& out) {
  for (const auto& m : kFeedbackMethodNames) {
    if (name == m.name) {
      out = m.value;
      return true;
    }
  }
  return false;
}

const char* feedbackMethodName(FeedbackMethod method) {
  for (const auto& m : kFeedbackMethodNames) {
    if (m.value == method) return m.name;
  }
  return "?";
}

fic::NlpdParams publishedCentringGains() {
  fic::NlpdParams p;
  p.linear = {.k0 = 100.0, .linear_limit = 0.04, .saturation = 0.05, .max_force = 17.5};
  p.angular = {.k0 = 0.25, .linear_limit = 0.6, .saturation = 0.785, .max_force = 0.3};
  p.damping_linear = 2.5;
  p.damping_angular = 0.01;
  p.deadband_linear = 0.04;
  p.deadband_angular = 1.0;
  return p;
}

std::string VirtualFeedbackParams::validate(const HapticDeviceLimits& limits,
                                            std::string_view prefix) const {
  using params::checkNonNegative;
  using params::join;
  if (auto e = centring.validate(join(prefix, "centring")); !e.empty()) return e;
  if (auto e = boundary.validate(join(prefix, "boundary")); !e.empty()) return e;
  if (auto e = replica_limit_linear.validate(join(prefix, "replica_limit_linear")); !e.empty()) {
    return e;
  }
  if (auto e = replica_limit_angular.validate(join(prefix, "replica_limit_angular")); !e.empty()) {
    return e;
  }
  if (auto e = k_h.validate(join(prefix, "k_h")); !e.empty()) return e;
  if (auto e = fade.validate(join(prefix, "fade")); !e.empty()) return e;
  if (auto e = local_model.validate(join(prefix, "local_model")); !e.empty()) return e;
  if (static_cast<std::uint8_t>(method) > static_cast<std::uint8_t>(FeedbackMethod::kWave)) {
    return join(prefix, "method is not a known feedback method");
  }
  if (auto e = passivity.validate(join(prefix, "passivity")); !e.empty()) return e;
  if (auto e = two_port_tdpa.validate(join(prefix, "two_port_tdpa")); !e.empty()) return e;
  if (static_cast<std::uint8_t>(source) > static_cast<std::uint8_t>(FeedbackSource::kReplicaNlpd)) {
    return join(prefix, "source is not a known feedback source");
  }
  if (auto e = replica_nlpd.validate(join(prefix, "replica_nlpd")); !e.empty()) return e;
  const struct {
    const char* name;
    double value;
    bool strictly_positive;
  } fields[] = {{"centring_ramp_s", centring_ramp_s, false},
                {"boundary_onset_m", boundary_onset_m, true},
                {"boundary_rate_deadband", boundary_rate_deadband, false},
                {"replica_limit_deadzone_m", replica_limit_deadzone_m, false},
                {"replica_limit_deadzone_rad", replica_limit_deadzone_rad, false},
                {"replica_limit_filter_s", replica_limit_filter_s, false},
                {"force_scale", force_scale, false},
                {"torque_scale", torque_scale, false},
                {"h_e_filter_s", h_e_filter_s, false},
                {"wave_impedance", wave_impedance, true},
                {"haptic_ramp_s", haptic_ramp_s, false},
                {"damping_linear", damping_linear, false},
                {"damping_angular", damping_angular, false},
                {"dt", dt, true}};
  for (const auto& f : fields) {
    if (auto e = checkNonNegative(prefix, f.name, f.value, f.strictly_positive); !e.empty()) {
      return e;
    }
  }
  if (force_scale > 1.0) {
    return params::fieldMessage(prefix, "force_scale", force_scale, "must be in [0, 1]");
  }
  if (torque_scale > 1.0) {
    return params::fieldMessage(prefix, "torque_scale", torque_scale, "must be in [0, 1]");
  }
  if (!(boundary_onset_m < limits.workspace_radius_m)) {
    return params::fieldMessage(prefix, "boundary_onset_m", boundary_onset_m,
                                "must be below the device workspace radius");
  }
  return {};
}

Status VirtualFeedback::configure(const VirtualFeedbackParams& params,
                                  const HapticDeviceLimits& limits, const Mat3& R_WD,
                                  double translation_scale, std::string_view prefix) {
  if (!(limits.max_force_N > 0.0) || !(limits.max_torque_Nm > 0.0) ||
      !(limits.workspace_radius_m > 0.0) || !std::isfinite(limits.max_force_N) ||
      !std::isfinite(limits.max_torque_Nm) || !std::isfinite(limits.workspace_radius_m)) {
    return Status::fromMessage(params::join(prefix, "device limits must be finite and positive"));
  }
  if (!R_WD.allFinite() ||
      (R_WD * R_WD.transpose() - Mat3::Identity()).norm() > math::kRotationMatrixTolerance ||
      R_WD.determinant() < 0.0) {
    return Status::fromMessage(params::join(prefix, "R_WD must be a rotation matrix"));
  }
  if (auto e = params::checkNonNegative(prefix, "translation_scale", translation_scale, true);
      !e.empty()) {
    return Status::fromMessage(e);
  }
  if (std::string err = params.validate(limits, prefix); !err.empty())
    return Status::fromMessage(err);

  VirtualFeedbackParams p = params;
  // The centring spring never asks for more than the device renders (see header).
  const auto lower = [](fic::FicProfile& prof, double limit) {
    if (prof.max_force > limit && limit > prof.k0 * prof.linear_limit) prof.max_force = limit;
  };
  lower(p.centring.linear, limits.max_force_N);
  lower(p.centring.angular, limits.max_torque_Nm);
  p.centring.sample_period = p.dt;

  fic::Nlpd centring;
  if (Status s = centring.configure(p.centring, params::join(prefix, "centring")); !s.ok()) {
    return Status::fromMessage(s.message());
  }
  fic::FicSpringOptions boundary_options;
  boundary_options.sample_period = p.dt;
  boundary_options.rate_deadband = p.boundary_rate_deadband;
  fic::FicSpring3 boundary;
  if (Status s = boundary.configure(p.boundary, boundary_options, params::join(prefix, "boundary"));
      !s.ok()) {
    return Status::fromMessage(s.message());
  }
  LocalModelFeedback local_model;
  if (Status s = local_model.configure(p.local_model, p.dt, params::join(prefix, "local_model"));
      !s.ok())
    return s;
  PassivityLayer passivity;
  if (Status s = passivity.configure(
          p.method == FeedbackMethod::kTank ? PassivityLayerKind::kTank : PassivityLayerKind::kTdpa,
          p.passivity, p.dt, params::join(prefix, "passivity"));
      !s.ok())
    return s;
  TwoPortTdpaMaster two_port;
  if (Status s = two_port.configure(p.two_port_tdpa, p.dt, params::join(prefix, "two_port_tdpa"));
      !s.ok())
    return s;
  params_ = p;
  limits_ = limits;
  two_port_ = two_port;
  R_WD_ = R_WD;
  local_model_ = local_model;
  passivity_ = passivity;
  scale_ = translation_scale;
  centring_ = centring;
  boundary_ = boundary;
  centring_switch_.configure(p.centring_ramp_s, p.dt);
  haptic_switch_.configure(p.haptic_ramp_s, p.dt);
  configured_ = true;
  reset(link::TeleopMode::kPosition);
  return {};
}

void VirtualFeedback::reset(link::TeleopMode mode) {
  centring_.reset();
  boundary_.reset();
  centring_switch_.reset(mode == link::TeleopMode::kVelocity);
  centring_live_ = mode == link::TeleopMode::kVelocity;
  haptic_switch_.reset(false);
  local_model_.reset();
  passivity_.reset();
  two_port_.reset();
  wave_rx_.reset();
  wave_integral_.setZero();
  wave_energy_out_ = 0.0;
  has_prev_command_ = false;
  h_e_filtered_D_.setZero();
  limit_filtered_D_.setZero();
  has_prev_twist_ = false;
}

double VirtualFeedback::storedEnergy() const {
  return centring_.storedEnergy() + boundary_.storedEnergy();
}

void VirtualFeedback::update(const VirtualFeedbackInput& in, VirtualFeedbackOutput& out) {
  out = VirtualFeedbackOutput{};
  if (!configured_ || !math::isFinite(in.handle_D) || !in.twist_D.allFinite() ||
      in.handle_D.q.norm() < math::kDegenerateQuaternionNorm) {
    ++counters_.handle_faults;
    out.input_rejected = true;
    return;
  }
  const Vec3 p = in.handle_D.p;
  const Quat q = in.handle_D.q.normalized();
  // The FIC springs decide their phase, and predict the next sample, from the error rate. A
  // sampled handle that chatters at the Nyquist rate (a light handle, a force that changes with
  // the phase) reverses its velocity every tick, so the measured velocity predicts the wrong
  // direction and the springs pay out energy. The mean of the last two twists is zero for such a
  // chatter and within O(T) of the twist for a smooth motion.
  if (!has_prev_twist_) prev_twist_D_ = in.twist_D;
  const Vec6 mean_twist = 0.5 * (in.twist_D + prev_twist_D_);
  prev_twist_D_ = in.twist_D;
  has_prev_twist_ = true;
  const Vec3 v = mean_twist.head<3>();
  const Vec3 omega = mean_twist.tail<3>();

  // (a) centring NLPD about the device centre, velocity mode only.
  centring_switch_.request(in.mode == link::TeleopMode::kVelocity);
  out.centring_weight = centring_switch_.update();
  if (out.centring_weight > 0.0) {
    if (!centring_live_) {
      centring_.reset();  // starts afresh: its storage is the spring at the current displacement
      centring_live_ = true;
    }
    const Vec3 phi = math::quatLog(q);
    Vec6 error, rate;
    error << -p, -phi;
    rate << -v, -rotationVectorRate(phi, omega);
    out.centring_D =
        out.centring_weight * centring_.update(error, rate, in.twist_D);  // damping: raw
  } else {
    centring_live_ = false;
  }

  // (b) workspace boundary: FIC spring on the penetration beyond the onset radius.
  if (params_.boundary_enabled) {
    const double r = p.norm();
    const double r0 = params_.boundary_onset_m;
    Vec3 error = Vec3::Zero(), rate = Vec3::Zero();
    if (r > r0) {
      const Vec3 n = p / r;
      error = -(p - r0 * n);
      rate = -(v - (r0 / r) * (v - n * n.dot(v)));
    }
    out.boundary_D.head<3>() = boundary_.update(error, rate);
  }

  out.damping_D << -params_.damping_linear * in.twist_D.head<3>(),
      -params_.damping_angular * in.twist_D.tail<3>();

  // Feedback-driven terms: h_limit and K_H·h_e, faded by staleness and by the teleop ramp.
  haptic_switch_.request(in.teleoperating);
  out.haptic_ramp = haptic_switch_.update();
  bool feedback_ok = in.h_e_W.allFinite() && in.lag_p_W.allFinite() && in.lag_r_W.allFinite() &&
                     in.anchor_p_W.allFinite() && in.command_p_W.allFinite() &&
                     in.measured_p_W.allFinite() && !std::isnan(in.feedback_age_s);
  if (in.has_feedback && !feedback_ok) ++counters_.feedback_faults;
  feedback_ok = feedback_ok && in.has_feedback;
  out.feedback_weight = feedback_ok ? feedbackWeight(params_.fade, in.feedback_age_s) : 0.0;
  out.k_h = in.haptic_feedback ? hapticGain(params_.k_h, in.grasp) : 0.0;

  const Mat3 R_DW = R_WD_.transpose();
  Vec6 h_e_D = Vec6::Zero();
  Vec6 limit_D = Vec6::Zero();
  const bool from_nlpd = params_.source == FeedbackSource::kReplicaNlpd;
  if (feedback_ok) {
    out.source_force_W = in.h_e_W.head<3>();
    Vec3 lag_p = in.lag_p_W;
    bool render_lag = in.replica_at_limit;
    if (from_nlpd && in.anchor_valid) {
      lag_p = in.anchor_p_W - in.measured_p_W;
      // Pressing on something the replica senses: the reaction its spring meets, −F_r(x_0 − x),
      // stands in for h_e (pointing from the command back to the tool, as h_e does when a surface
      // holds the tool short of the command). Otherwise the lag is motion not yet caught up with,
      // a limit or an unknown load: rendered as the bounded h_limit, which depends on what the
      // replica did, not on where the handle is now (a spring to the stale tool position would
      // couple the handle to the replica's position across the delay).
      const bool sensed = in.h_e_W.head<3>().norm() >= params_.local_model.contact_onset_n;
      const double n = lag_p.norm();
      out.source_force_W = sensed && n > 0.0 ? Vec3(-params_.replica_nlpd.force(n) * (lag_p / n))
                                             : Vec3(Vec3::Zero());
      render_lag = !sensed;
    }
    h_e_D << R_DW * out.source_force_W, R_DW * in.h_e_W.tail<3>();
    if (params_.method == FeedbackMethod::kLocalModel) {
      out.local_model = local_model_.update(out.source_force_W, in.measured_p_W, in.anchor_valid,
                                            in.anchor_p_W, in.command_p_W);
    }
    if (render_lag && in.replica_limit_feedback) {
      limit_D << R_DW * lagForce(params_.replica_limit_linear, lag_p, 1.0 / scale_,
                                 params_.replica_limit_deadzone_m),
          R_DW * lagForce(params_.replica_limit_angular, in.lag_r_W, 1.0,
                          params_.replica_limit_deadzone_rad);
    }
  }
  if (!feedback_ok) local_model_.reset();
  h_e_filtered_D_ += lowPassAlpha(params_.h_e_filter_s, params_.dt) * (h_e_D - h_e_filtered_D_);
  limit_filtered_D_ +=
      lowPassAlpha(params_.replica_limit_filter_s, params_.dt) * (limit_D - limit_filtered_D_);
  const double w = out.haptic_ramp * out.feedback_weight;
  out.replica_limit_D = w * limit_filtered_D_;
  // The model's spring must act without lag: it bypasses the h_e filter (its own update filter
  // smooths the plane instead).
  const Vec3 force_D = params_.method == FeedbackMethod::kLocalModel && feedback_ok
                           ? Vec3(R_DW * out.local_model.force_W)
                           : Vec3(h_e_filtered_D_.head<3>());
  out.haptic_D << (w * out.k_h * params_.force_scale) * force_D,
      (w * out.k_h * params_.torque_scale) * h_e_filtered_D_.tail<3>();
  if (params_.method == FeedbackMethod::kTdpa || params_.method == FeedbackMethod::kTank) {
    // The passivity layer watches the force it renders against the handle's velocity.
    out.haptic_D.head<3>() = passivity_.update(out.haptic_D.head<3>(), in.twist_D.head<3>());
  }
  // The channel peers see the command rate ẋ_d (W, replica units) as their flow.
  Vec3 v_c = Vec3::Zero();
  if (params_.method == FeedbackMethod::kTdpaTwoPort || params_.method == FeedbackMethod::kWave) {
    const Vec3 x_c = in.command_p_W.allFinite() ? in.command_p_W : prev_command_p_W_;
    if (has_prev_command_) v_c = (x_c - prev_command_p_W_) / params_.dt;
    prev_command_p_W_ = x_c;
    has_prev_command_ = true;
  }
  if (params_.method == FeedbackMethod::kTdpaTwoPort) {
    // The channel's port: the force it delivers against the command rate, booked at the gain the
    // hand feels it with (two_port_tdpa.h).
    const Vec3 f_c = R_WD_ * h_e_filtered_D_.head<3>();
    const double gain = w * out.k_h * params_.force_scale / scale_;
    const Vec3 f = two_port_.update(f_c, v_c, gain, in.remote_channel_energy_j);
    out.haptic_D.head<3>() = (w * out.k_h * params_.force_scale) * (R_DW * f);
  } else if (params_.method == FeedbackMethod::kWave) {
    if (in.wave_fresh) wave_rx_.receive(in.wave_send_time_s, in.wave_integral_W);
    const Vec3 v_m = wave_rx_.play(params_.dt);
    const double b = params_.wave_impedance;
    const Vec3 f = std::sqrt(2.0 * b) * v_m - b * v_c;  // on the operator: −F_m
    const Vec3 u_m = std::sqrt(2.0 * b) * v_c - v_m;
    wave_integral_ += u_m * params_.dt;
    wave_energy_out_ += 0.5 * u_m.squaredNorm() * params_.dt;
    out.haptic_D.head<3>() = (w * out.k_h * params_.force_scale) * (R_DW * f);
  }
  out.wave_integral_W = wave_integral_;

  const Vec6 sum =
      out.centring_D + out.boundary_D + out.damping_D + out.replica_limit_D + out.haptic_D;
  out.wrench_D.head<3>() = math::clampNorm(sum.head<3>(), limits_.max_force_N);
  out.wrench_D.tail<3>() = math::clampNorm(sum.tail<3>(), limits_.max_torque_Nm);
  out.saturated =
      sum.head<3>().norm() > limits_.max_force_N || sum.tail<3>().norm() > limits_.max_torque_Nm;
  if (out.saturated) ++counters_.saturations;
}

}  // namespace fictel::master
