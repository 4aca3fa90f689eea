#include <algorithm>
#include <cstdio>

#include <fictel/config/gains.h>
#include <fictel/robot/panda_limits.h>

namespace fictel::config {
namespace {

fic::FicProfile readProfile(const Config& c, const std::string& key) {
  fic::FicProfile p;
  p.k0 = c.positive(key + ".stiffness");
  p.linear_limit = c.positive(key + ".linear_limit");
  p.saturation = c.positive(key + ".saturation");
  p.max_force = c.positive(key + ".max_force");
  // Report with the YAML key names (the struct's own names differ slightly).
  if (!(p.saturation > p.linear_limit)) {
    throw ConfigError("config field '" + key + ".saturation' must be greater than '" + key +
                      ".linear_limit'");
  }
  if (!(p.max_force > p.k0 * p.linear_limit)) {
    throw ConfigError("config field '" + key + ".max_force' must exceed stiffness × linear_limit");
  }
  return p;
}

}  // namespace

InteractionConfig readInteraction(const Config& c, double dt) {
  const std::string s = "interaction";
  InteractionConfig out;
  replica::InteractionParams& p = out.params;
  p.dt = dt;
  p.control_site = c.text(s + ".control_site");
  p.flange_site = c.text(s + ".flange_site");
  p.switch_ramp_s = c.nonNegative(s + ".switch_ramp_s");

  p.nlpd.linear = readProfile(c, s + ".nlpd.linear");
  p.nlpd.angular = readProfile(c, s + ".nlpd.angular");
  p.nlpd.damping_linear = c.nonNegative(s + ".nlpd.linear_damping");
  p.nlpd.damping_angular = c.nonNegative(s + ".nlpd.angular_damping");
  p.nlpd.sample_period = dt;
  p.nlpd.deadband_linear = c.positive(s + ".nlpd.rate_deadband_linear");
  p.nlpd.deadband_angular = c.positive(s + ".nlpd.rate_deadband_angular");

  out.initial_switches.load_compensation = c.flag(s + ".load_compensation.enabled");
  p.load.include_arm = c.flag(s + ".load_compensation.include_arm");
  p.load.payload_mass = c.nonNegative(s + ".load_compensation.payload_mass");
  p.load.payload_com_flange = c.vec3(s + ".load_compensation.payload_com");
  // A scenario's tool declares what it weighs (section `tool`): a tool, not a gain.
  if (c.has("tool.payload_mass")) p.load.payload_mass = c.nonNegative("tool.payload_mass");
  if (c.has("tool.payload_com")) p.load.payload_com_flange = c.vec3("tool.payload_com");

  out.initial_switches.postural = c.flag(s + ".postural.enabled");
  p.posture.stiffness = c.joints(s + ".postural.stiffness");
  p.posture.damping = c.joints(s + ".postural.damping");
  out.initial_switches.dynamics_compensation = c.flag(s + ".dynamics_compensation.enabled");

  p.shaper.tau_max = c.joints(s + ".torque.max");
  p.shaper.tau_rate_max = c.positive(s + ".torque.rate_max");
  p.shaper.dt = dt;
  p.speed_guard.onset_ratio = c.inRange(s + ".speed_guard.onset_ratio", 0.0, 1.0);
  p.speed_guard.full_ratio = c.inRange(s + ".speed_guard.full_ratio", 0.0, 1.0);
  p.speed_guard.tau_max = p.shaper.tau_max;
  p.speed_guard.qd_max = robot::panda::kQdMax;
  p.limit_guard.zone = c.positive(s + ".limit_guard.zone");
  p.limit_guard.damping = c.joints(s + ".limit_guard.damping");
  p.limit_guard.tau_max = p.shaper.tau_max;
  p.limit_guard.q_min = robot::panda::kQMin;
  p.limit_guard.q_max = robot::panda::kQMax;

  for (int i = 0; i < kArmDof; ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    if (p.posture.stiffness[i] < 0.0) {
      throw ConfigError("config field '" + s + ".postural.stiffness" + idx + "' must be >= 0");
    }
    if (p.posture.damping[i] < 0.0) {
      throw ConfigError("config field '" + s + ".postural.damping" + idx + "' must be >= 0");
    }
    if (!(p.shaper.tau_max[i] > 0.0)) {
      throw ConfigError("config field '" + s + ".torque.max" + idx + "' must be > 0");
    }
  }
  // Anything the checks above missed is caught by the controller's own validation.
  if (auto err = p.validate(s); !err.empty()) throw ConfigError("config: " + err);
  return out;
}

replica::MotionAdaptationParams readMotionAdaptation(const Config& c,
                                                     const replica::InteractionParams& ic) {
  const std::string s = "retarget";
  replica::MotionAdaptationParams p;
  p.dt = ic.dt;
  p.control_site = ic.control_site;
  p.flange_site = ic.flange_site;
  p.position_weight = c.positive(s + ".position_weight");
  p.rotation_weight = c.positive(s + ".rotation_weight");
  p.position_clamp = c.positive(s + ".position_clamp");
  p.rotation_clamp = c.positive(s + ".rotation_clamp");
  p.posture_weight = c.nonNegative(s + ".posture_weight");
  p.posture_clamp = c.positive(s + ".posture_clamp");
  p.step_weight = c.positive(s + ".step_weight");
  p.torque_weight = c.nonNegative(s + ".torque_weight");
  p.null_space_damping = c.nonNegative(s + ".null_space_damping");
  p.reference_radius_position = c.positive(s + ".reference_radius_position");
  p.reference_radius_rotation = c.positive(s + ".reference_radius_rotation");
  p.joint_limit_fraction = c.inRange(s + ".joint_limit_fraction", 1e-6, 1.0);
  p.joint_limit_margin = c.nonNegative(s + ".joint_limit_margin");
  p.velocity_factor = c.inRange(s + ".velocity_factor", 1e-6, 1.0);
  p.torque_factor = c.inRange(s + ".torque_factor", 1e-6, 1.0);
  if (auto err = p.validate(s); !err.empty()) throw ConfigError("config: " + err);
  return p;
}

replica::WorkspaceEnvelope readWorkspaceEnvelope(const Config& c) {
  replica::WorkspaceEnvelope env;
  env.box = c.flag("safety.workspace.enabled");
  env.box_min = c.vec3("safety.workspace.min");
  env.box_max = c.vec3("safety.workspace.max");
  for (const auto& row : c.rows("safety.forbidden_spheres", 4)) {
    env.forbidden.push_back({Vec3(row[0], row[1], row[2]), row[3]});
  }
  if (auto err = env.validate("safety"); !err.empty()) throw ConfigError("config: " + err);
  return env;
}

double readContactForceLimit(const Config& c, const fic::FicProfile& ic_linear) {
  const double limit = c.nonNegative("safety.max_contact_force_n");
  if (limit == 0.0 || limit >= ic_linear.max_force) return ic_linear.max_force;  // none binding
  if (limit <= ic_linear.k0 * ic_linear.linear_limit) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "config field 'safety.max_contact_force_n' (%g N) must be 0 (none) or above the "
                  "IC's linear-range force K0·x̃0 = %g N: below it the ceiling would change the "
                  "IC's stiffness, a gain",
                  limit, ic_linear.k0 * ic_linear.linear_limit);
    throw ConfigError(msg);
  }
  return limit;
}

ArmControllerConfig readArmController(const Config& c, double dt) {
  InteractionConfig ic = readInteraction(c, dt);
  if (c.has("safety")) {
    // The per-patient ceiling lowers the FIC's Fmax (never raises it): a profile with a lower
    // saturation force, passive like the configured one.
    fic::FicProfile& lin = ic.params.nlpd.linear;
    lin.max_force = readContactForceLimit(c, lin);
  }
  ArmControllerConfig out;
  out.params.ic = ic.params;
  out.params.ma = readMotionAdaptation(c, ic.params);
  if (c.has("safety")) out.params.ma.envelope = readWorkspaceEnvelope(c);
  out.params.ma_enabled = c.flag("retarget.enabled");
  out.initial_switches = ic.initial_switches;
  if (auto err = out.params.validate(); !err.empty()) throw ConfigError("config: " + err);
  return out;
}

}  // namespace fictel::config
