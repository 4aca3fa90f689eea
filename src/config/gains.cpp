#include <algorithm>
#include <cstdio>

#include <fictel/config/gains.h>
#include <fictel/config/param_loader.h>
#include <fictel/robot/panda_limits.h>

namespace fictel::config {
namespace {

// The IC's fields that are not parameters: the period, and the robot's limits in the guards.
void setFromRobot(replica::InteractionParams& p, double dt) {
  p.dt = dt;
  p.nlpd.sample_period = dt;
  p.shaper.dt = dt;
  p.speed_guard.tau_max = p.shaper.tau_max;
  p.speed_guard.qd_max = robot::panda::kQdMax;
  p.limit_guard.tau_max = p.shaper.tau_max;
  p.limit_guard.q_min = robot::panda::kQMin;
  p.limit_guard.q_max = robot::panda::kQMax;
}

// A scenario's tool declares what it weighs (section `tool`): a tool, not a gain.
void applyTool(const Config& c, replica::LoadParams& load) {
  if (c.has("tool.payload_mass")) load.payload_mass = c.nonNegative("tool.payload_mass");
  if (c.has("tool.payload_com")) load.payload_com_flange = c.vec3("tool.payload_com");
}

// The MA acts at the IC's sites and period.
void followIc(replica::MotionAdaptationParams& ma, const replica::InteractionParams& ic) {
  ma.dt = ic.dt;
  ma.control_site = ic.control_site;
  ma.flange_site = ic.flange_site;
}

void throwIfInvalid(const std::string& err) {
  if (!err.empty()) throw ConfigError("config: " + err);
}

}  // namespace

InteractionConfig readInteraction(const Config& c, double dt) {
  InteractionConfig out;
  loadDeclared(c, "interaction", out.params);
  loadDeclared(c, "interaction", out.initial_switches);
  applyTool(c, out.params.load);
  setFromRobot(out.params, dt);
  // The relations between keys (x̃b > x̃0, onset < full, …) are the controller's own checks.
  throwIfInvalid(out.params.validate("interaction"));
  return out;
}

replica::MotionAdaptationParams readMotionAdaptation(const Config& c,
                                                     const replica::InteractionParams& ic) {
  replica::MotionAdaptationParams p;
  loadDeclared(c, "motion_adaptation", p);
  followIc(p, ic);
  throwIfInvalid(p.validate("motion_adaptation"));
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
  if (c.has("safety.max_tool_speed_m_s")) {
    env.max_speed = c.nonNegative("safety.max_tool_speed_m_s");
  }
  if (c.has("safety.max_tool_angular_speed_rad_s")) {
    env.max_angular_speed = c.nonNegative("safety.max_tool_angular_speed_rad_s");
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
  ArmControllerConfig out;
  replica::ArmControllerParams& p = out.params;
  loadDeclared(c, "", p);  // sections interaction and motion_adaptation
  loadDeclared(c, "interaction", out.initial_switches);
  applyTool(c, p.ic.load);
  setFromRobot(p.ic, dt);
  if (c.has("safety")) {
    // The per-patient ceiling lowers the FIC's Fmax (never raises it): a profile with a lower
    // saturation force, passive like the configured one.
    fic::FicProfile& lin = p.ic.nlpd.linear;
    throwIfInvalid(lin.validate("interaction.nlpd.linear"));
    lin.max_force = readContactForceLimit(c, lin);
    p.ma.envelope = readWorkspaceEnvelope(c);
  }
  followIc(p.ma, p.ic);
  throwIfInvalid(p.validate());
  return out;
}

}  // namespace fictel::config
