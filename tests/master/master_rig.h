// The master side in a loop for tests: simulated device + operator hand + MasterController, one
// tick = master update (reads the device, writes the wrench) then the hand acts and the device
// steps.
#pragma once

#include <gtest/gtest.h>

#include <fictel/master/master_controller.h>
#include <fictel/sim/haptic_device_sim.h>
#include <fictel/sim/operator_hand.h>

namespace fictel::master::test {

struct MasterRig {
  sim::HapticDeviceSim device;
  sim::OperatorHand hand;
  MasterController master{device};
  sim::OperatorIntent intent;

  explicit MasterRig(const MasterParams& params = {},
                     const math::Pose& x_d0 = {Vec3(0.4, 0.0, 0.3), Quat::Identity()}) {
    EXPECT_TRUE(master.configure(params).ok());
    EXPECT_TRUE(master.reset(x_d0).ok());
  }

  MasterStatus tick(const link::Feedback* fb = nullptr, double age_s = 0.0) {
    const MasterStatus s = master.update(fb, age_s);
    HapticDeviceState st;
    device.read(st);
    device.step(hand.update(intent, st));
    return s;
  }
  void run(int ticks, const link::Feedback* fb = nullptr, double age_s = 0.0) {
    for (int k = 0; k < ticks; ++k) tick(fb, age_s);
  }
  /// The engage gesture: grasp closed and the engage button pressed, then both released.
  void engage() {
    intent.grasp = 1.0;
    run(300);
    intent.buttons = kButtonEngage;
    run(50);
    intent.buttons = 0;
    intent.grasp = 0.0;
    run(300);
  }
  double time() const { return device.time(); }
};

}  // namespace fictel::master::test
