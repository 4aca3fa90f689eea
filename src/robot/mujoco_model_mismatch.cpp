#include <algorithm>
#include <cmath>
#include <random>

#include <fictel/robot/mujoco_model_mismatch.h>

namespace fictel::robot {

std::string InertiaMismatch::validate(const std::string& prefix) const {
  if (!std::isfinite(mass) || mass < 0.0 || mass > 0.5) {
    return "config field '" + prefix + ".mass' must be in [0, 0.5]";
  }
  if (!std::isfinite(com) || com < 0.0 || com > 0.5) {
    return "config field '" + prefix + ".com' must be in [0, 0.5]";
  }
  return {};
}

double perturbArmInertia(mjModel& model, int root_body, const InertiaMismatch& mismatch) {
  std::mt19937_64 rng(mismatch.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double largest = 0.0;
  for (int b = 1; b < model.nbody; ++b) {
    if (model.body_rootid[b] != root_body) continue;
    const double dm = mismatch.mass * unit(rng);
    model.body_mass[b] *= 1.0 + dm;
    for (int i = 0; i < 3; ++i) model.body_inertia[3 * b + i] *= 1.0 + dm;
    for (int i = 0; i < 3; ++i) model.body_ipos[3 * b + i] *= 1.0 + mismatch.com * unit(rng);
    largest = std::max(largest, std::abs(dm));
  }
  // Derived quantities (subtree masses, ...) follow the edited bodies.
  mjData* scratch = mj_makeData(&model);
  mj_setConst(&model, scratch);
  mj_deleteData(scratch);
  return largest;
}

}  // namespace fictel::robot
