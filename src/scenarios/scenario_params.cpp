#include <utility>

#include <fictel/config/declared_params.h>
#include <fictel/config/param_loader.h>
#include <fictel/robot/mujoco_model_mismatch.h>
#include <fictel/scenarios/scenario_params.h>
#include <fictel/scenarios/teleop_rig.h>
#include <fictel/scenarios/two_arm_rig.h>
#include <fictel/sim/arm_plant.h>

namespace fictel::scenarios {

std::vector<params::TableRow> scenarioParameters(const config::Config& c) {
  std::vector<params::TableRow> rows = config::gainParameters(c);
  master::MasterParams master;
  LinkConfig link;
  if (c.has("master")) config::listDeclared(c, "master", master, rows);
  if (c.has("link")) config::listDeclared(c, "link", link, rows);
  sim::SensorNoise sensors;
  sim::CollisionReflex collision;
  robot::InertiaMismatch mismatch;
  if (c.has("plant.model_mismatch"))
    config::listDeclared(c, "plant.model_mismatch", mismatch, rows);
  if (c.has("plant.sensors")) config::listDeclared(c, "plant.sensors", sensors, rows);
  if (c.has("plant.collision")) config::listDeclared(c, "plant.collision", collision, rows);
  GraspStart grasp;
  replica::GraspContactParams contact;
  if (c.has("grasp.center")) config::listDeclared(c, "grasp", grasp, rows);
  if (c.has("grasp.contact")) config::listDeclared(c, "grasp.contact", contact, rows);
  ToolsDownStart start;
  if (c.has("start")) config::listDeclared(c, "start", start, rows);
  return rows;
}

}  // namespace fictel::scenarios
