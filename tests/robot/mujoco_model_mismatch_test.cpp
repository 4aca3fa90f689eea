// The controller's imperfect model: perturbArmInertia changes the arm's masses and CoMs within the
// stated bounds, leaves the world alone, and is reproducible.
#include <cmath>

#include <gtest/gtest.h>

#include <fictel/robot/mujoco_arm_joints.h>
#include <fictel/robot/mujoco_model_mismatch.h>

namespace fictel::robot {
namespace {

TEST(ModelMismatch, ScalesEveryArmBodyWithinTheBoundAndOnlyThem) {
  MjModelPtr plant = loadMjModel(FICTEL_SOURCE_DIR "/models/scenes/contact.xml");
  MjModelPtr ctrl = copyMjModel(*plant);
  const int root = plant->body_rootid[mj_name2id(plant.get(), mjOBJ_BODY, "link1")];
  const double largest = perturbArmInertia(*ctrl, root, {.mass = 0.1, .com = 0.1, .seed = 3});
  EXPECT_GT(largest, 0.01);
  EXPECT_LE(largest, 0.1);
  int changed = 0;
  for (int b = 0; b < plant->nbody; ++b) {
    const double ratio = ctrl->body_mass[b] / plant->body_mass[b];
    if (plant->body_rootid[b] != root) {
      EXPECT_EQ(ctrl->body_mass[b], plant->body_mass[b]) << "body " << b;
      continue;
    }
    EXPECT_LE(std::abs(ratio - 1.0), 0.1 + 1e-12) << "body " << b;
    for (int i = 0; i < 3; ++i) {
      const double c0 = plant->body_ipos[3 * b + i], c1 = ctrl->body_ipos[3 * b + i];
      EXPECT_LE(std::abs(c1 - c0), 0.1 * std::abs(c0) + 1e-15);
    }
    changed += std::abs(ratio - 1.0) > 1e-3;
  }
  EXPECT_GE(changed, 5);
  // Derived quantities follow: the subtree mass of the base equals the sum of the new masses.
  double sum = 0.0;
  for (int b = 0; b < ctrl->nbody; ++b)
    sum += ctrl->body_rootid[b] == root ? ctrl->body_mass[b] : 0.0;
  EXPECT_NEAR(ctrl->body_subtreemass[root], sum, 1e-9);
}

TEST(ModelMismatch, IsReproducibleAndValidated) {
  MjModelPtr plant = loadMjModel(FICTEL_SOURCE_DIR "/models/panda.xml");
  MjModelPtr a = copyMjModel(*plant), b = copyMjModel(*plant), c = copyMjModel(*plant);
  const int root = 1;
  perturbArmInertia(*a, root, {.mass = 0.1, .com = 0.1, .seed = 7});
  perturbArmInertia(*b, root, {.mass = 0.1, .com = 0.1, .seed = 7});
  perturbArmInertia(*c, root, {.mass = 0.1, .com = 0.1, .seed = 8});
  bool differs = false;
  for (int i = 0; i < plant->nbody; ++i) {
    EXPECT_EQ(a->body_mass[i], b->body_mass[i]);
    differs = differs || a->body_mass[i] != c->body_mass[i];
  }
  EXPECT_TRUE(differs);
  EXPECT_NE(InertiaMismatch{.mass = 0.7}.validate("m").find("m.mass"), std::string::npos);
  EXPECT_NE(InertiaMismatch{.com = -0.1}.validate("m").find("m.com"), std::string::npos);
  const InertiaMismatch ok{.mass = 0.1, .com = 0.1};
  EXPECT_EQ(ok.validate(), "");
}

}  // namespace
}  // namespace fictel::robot
