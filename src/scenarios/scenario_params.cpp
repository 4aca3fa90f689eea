#include <utility>

#include <fictel/config/declared_params.h>
#include <fictel/config/param_loader.h>
#include <fictel/robot/mujoco_model_mismatch.h>
#include <fictel/scenarios/scenario_params.h>
#include <fictel/scenarios/teleop_rig.h>
#include <fictel/sim/arm_plant.h>

namespace fictel::scenarios {
namespace {

template <class Struct>
void listSection(const config::Config& c, const char* prefix, Struct& p,
                 std::vector<params::TableRow>& rows) {
  config::loadDeclared(c, prefix, p);
  params::TableWriter table(prefix);
  describeParams(std::as_const(p), table);
  rows.insert(rows.end(), table.rows().begin(), table.rows().end());
}

}  // namespace

std::vector<params::TableRow> scenarioParameters(const config::Config& c) {
  std::vector<params::TableRow> rows = config::gainParameters(c);
  master::MasterParams master;
  LinkConfig link;
  if (c.has("master")) listSection(c, "master", master, rows);
  if (c.has("link")) listSection(c, "link", link, rows);
  sim::SensorNoise sensors;
  sim::CollisionReflex collision;
  robot::InertiaMismatch mismatch;
  if (c.has("plant.model_mismatch")) listSection(c, "plant.model_mismatch", mismatch, rows);
  if (c.has("plant.sensors")) listSection(c, "plant.sensors", sensors, rows);
  if (c.has("plant.collision")) listSection(c, "plant.collision", collision, rows);
  return rows;
}

}  // namespace fictel::scenarios
