#include <algorithm>

#include <nlohmann/json.hpp>

#include <fictel/console/scene_json.h>

namespace fictel::console {
namespace {

using nlohmann::json;

const char* geomType(int type) {
  switch (type) {
    case mjGEOM_PLANE:
      return "plane";
    case mjGEOM_SPHERE:
      return "sphere";
    case mjGEOM_CAPSULE:
      return "capsule";
    case mjGEOM_ELLIPSOID:
      return "ellipsoid";
    case mjGEOM_CYLINDER:
      return "cylinder";
    case mjGEOM_BOX:
      return "box";
    case mjGEOM_MESH:
      return "mesh";
    default:
      return nullptr;  // height fields and others: not drawn
  }
}

json triple(const mjtNum* v) {
  return json::array({v[0], v[1], v[2]});
}
json quad(const mjtNum* v) {
  return json::array({v[0], v[1], v[2], v[3]});
}
json quadf(const float* v) {
  return json::array({v[0], v[1], v[2], v[3]});
}

template <std::size_t N>
json numbers(const std::array<double, N>& a) {
  return json(a);
}

}  // namespace

std::string sceneJson(const mjModel& m, const std::string& info_json) {
  json bodies = json::array();
  for (int b = 0; b < m.nbody; ++b) {
    const char* name = mj_id2name(&m, mjOBJ_BODY, b);
    bodies.push_back(name ? name : "");
  }
  json geoms = json::array();
  std::vector<int> mesh_index(static_cast<std::size_t>(m.nmesh), -1);
  json meshes = json::array();
  for (int g = 0; g < m.ngeom; ++g) {
    const char* type = geomType(m.geom_type[g]);
    const int mat = m.geom_matid[g];
    const float* rgba = mat >= 0 ? m.mat_rgba + 4 * mat : m.geom_rgba + 4 * g;
    if (!type || m.geom_group[g] >= 3 || rgba[3] <= 0.0f) continue;
    json geom = {{"body", m.geom_bodyid[g]},
                 {"type", type},
                 {"size", triple(m.geom_size + 3 * g)},
                 {"pos", triple(m.geom_pos + 3 * g)},
                 {"quat", quad(m.geom_quat + 4 * g)},
                 {"rgba", quadf(rgba)}};
    if (const char* name = mj_id2name(&m, mjOBJ_GEOM, g)) geom["name"] = name;
    if (m.geom_type[g] == mjGEOM_MESH) {
      const int id = m.geom_dataid[g];
      if (id < 0 || id >= m.nmesh) continue;
      if (mesh_index[static_cast<std::size_t>(id)] < 0) {
        const int v0 = m.mesh_vertadr[id], nv = m.mesh_vertnum[id];
        const int f0 = m.mesh_faceadr[id], nf = m.mesh_facenum[id];
        json mesh = {
            {"vertices", std::vector<float>(m.mesh_vert + 3 * v0, m.mesh_vert + 3 * (v0 + nv))},
            {"faces", std::vector<int>(m.mesh_face + 3 * f0, m.mesh_face + 3 * (f0 + nf))}};
        mesh_index[static_cast<std::size_t>(id)] = static_cast<int>(meshes.size());
        meshes.push_back(std::move(mesh));
      }
      geom["mesh"] = mesh_index[static_cast<std::size_t>(id)];
    }
    geoms.push_back(std::move(geom));
  }
  json scene = {{"type", "scene"}, {"bodies", bodies}, {"geoms", geoms}, {"meshes", meshes}};
  scene["info"] = json::parse(info_json.empty() ? std::string("{}") : info_json);
  return scene.dump();
}

void copyBodyPoses(const mjModel& m, const mjData& d, ConsoleFrame& f) {
  f.body_count = std::min(m.nbody, kMaxConsoleBodies);
  for (int b = 0; b < f.body_count; ++b) {
    auto& out = f.bodies[static_cast<std::size_t>(b)];
    for (int i = 0; i < 3; ++i)
      out[static_cast<std::size_t>(i)] = static_cast<float>(d.xpos[3 * b + i]);
    for (int i = 0; i < 4; ++i) {
      out[static_cast<std::size_t>(3 + i)] = static_cast<float>(d.xquat[4 * b + i]);
    }
  }
}

std::string frameJson(const ConsoleFrame& f) {
  json bodies = json::array();
  for (int b = 0; b < f.body_count; ++b) {
    const auto& p = f.bodies[static_cast<std::size_t>(b)];
    bodies.push_back(json::array({p[0], p[1], p[2], p[3], p[4], p[5], p[6]}));
  }
  json j = {{"type", "frame"},
            {"cycle", f.cycle},
            {"t", f.time_s},
            {"bodies", std::move(bodies)},
            {"tcp_p", numbers(f.tcp_p)},
            {"tcp_q", numbers(f.tcp_q)},
            {"target_p", numbers(f.target_p)},
            {"target_q", numbers(f.target_q)},
            {"commanded_p", numbers(f.commanded_p)},
            {"wrench", numbers(f.wrench)},
            {"felt_force", numbers(f.felt_force)},
            {"handle_p", numbers(f.handle_p)},
            {"intent_p", numbers(f.intent_p)},
            {"fic_saturation_m", f.fic_saturation_m},
            {"fic_max_force_N", f.fic_max_force_N},
            {"tracking_error_m", f.tracking_error_m},
            {"one_way_delay_s", f.one_way_delay_s},
            {"round_trip_s", f.round_trip_s},
            {"k_h", f.k_h},
            {"grasp", f.grasp},
            {"force_target_N", f.force_target_N},
            {"link_delay_s", f.link_delay_s},
            {"link_loss", f.link_loss},
            {"link_refused", f.link_refused},
            {"operator_state", f.operator_state},
            {"hold_reason", f.hold_reason},
            {"holding", f.holding},
            {"plant_fault", f.plant_fault},
            {"replica_status", f.replica_status},
            {"arm_status", f.arm_status},
            {"replica_switches",
             {{"force_control", f.fc_active},
              {"load_compensation", f.load_compensation},
              {"postural_pd", f.postural_pd},
              {"dynamics_compensation", f.dynamics_compensation}}},
            {"master_switches",
             {{"force_control", f.fc_enabled},
              {"haptic_feedback", f.haptic_feedback},
              {"limit_feedback", f.limit_feedback},
              {"velocity_mode", f.velocity_mode}}},
            {"joint_margin", f.joint_margin},
            {"tracking_lag_s", f.tracking_lag_s},
            {"weak_direction", f.weak_direction},
            {"envelope_clearance_m", f.envelope_clearance_m},
            {"envelope_nearest", f.envelope_nearest},
            {"qp_failures", f.qp_failures},
            {"deadline_misses", f.deadline_misses},
            {"cycle_work_max_us", f.cycle_work_max_us},
            {"inputs", f.inputs},
            {"arm_count", f.arm_count}};
  if (f.arm_count == 2) {
    const ConsoleArmView& a = f.arm1;
    j["arm1"] = {{"tcp_p", numbers(a.tcp_p)},
                 {"tcp_q", numbers(a.tcp_q)},
                 {"target_p", numbers(a.target_p)},
                 {"target_q", numbers(a.target_q)},
                 {"commanded_p", numbers(a.commanded_p)},
                 {"wrench", numbers(a.wrench)},
                 {"tracking_error_m", a.tracking_error_m},
                 {"joint_margin", a.joint_margin},
                 {"tracking_lag_s", a.tracking_lag_s},
                 {"weak_direction", a.weak_direction},
                 {"envelope_clearance_m", a.envelope_clearance_m},
                 {"envelope_nearest", a.envelope_nearest},
                 {"hold_reason", a.hold_reason},
                 {"holding", a.holding},
                 {"arm_status", a.arm_status},
                 {"fc_active", a.fc_active}};
    const ConsoleTwoArmView& t = f.two_arm;
    j["two_arm"] = {{"coordinated", t.coordinated},
                    {"selected_arms", t.selected_arms},
                    {"object_target_p", numbers(t.object_target_p)},
                    {"relative_error_m", t.relative_error_m},
                    {"selection_refused", t.selection_refused}};
    j["master_switches"]["coordination"] = t.coordination;
    j["master_switches"]["relative_cartesian"] = t.relative_cartesian;
  }
  return j.dump();
}

}  // namespace fictel::console
