#include <cmath>

#include <fictel/link/message_conversions.h>
#include <fictel/master/master_controller.h>
#include <fictel/sim/haptic_device_sim.h>
#include <fictel/sim/operator_hand.h>

#include "latency_stats.h"

namespace fictel::bench {
namespace {

// One MasterController tick (read the simulated device → state machine → T_M → C_M → write the
// wrench → command) while teleoperating in position mode with every C_M term live: the hand
// traces a circle that reaches into the workspace boundary, and a 10 Hz feedback carries a replica
// wrench and an "at its limits" flag (so the echoed-target lookup runs too). The device step and
// the hand are outside the timed call. The replica wrench (≈ 6 N) is a contact: with the
// local-model method the contact plane is live.
void runMasterUpdate(benchmark::State& state, link::TeleopMode mode,
                     master::FeedbackMethod method) {
  sim::HapticDeviceSim device;
  sim::OperatorHand hand;
  master::MasterController master(device);
  master::MasterParams params;
  params.initial_switches.mode = mode;
  params.feedback.method = method;
  if (!master.configure(params).ok()) {
    state.SkipWithError("bad master parameters");
    return;
  }
  if (!master.reset(math::Pose{Vec3(0.4, 0.0, 0.3), Quat::Identity()}).ok()) {
    state.SkipWithError("master reset refused");
    return;
  }
  sim::OperatorIntent intent;
  const auto step = [&] {
    master::HapticDeviceState s;
    device.read(s);
    device.step(hand.update(intent, s));
  };
  // Engage: grasp closed, then the engage button.
  intent.grasp = 1.0;
  for (int k = 0; k < 300; ++k) master.update(), step();
  intent.buttons = master::kButtonEngage;
  for (int k = 0; k < 50; ++k) master.update(), step();
  intent.buttons = 0;
  if (master.state() != link::OperatorState::kEnabled) {
    state.SkipWithError("the master did not engage");
    return;
  }
  link::Feedback fb;
  fb.status = link::kReplicaCommandReceived;
  fb.arms[0].status = link::kArmMaInfeasible;
  std::uint64_t tick = 0;
  LatencyStats stats;
  for (auto _ : state) {
    const double t = device.time();
    intent.pose_D.p = Vec3(0.066 * std::cos(2.0 * t), 0.066 * std::sin(2.0 * t), 0.0);
    intent.grasp = 0.5 + 0.5 * std::sin(0.5 * t);
    if (tick % 100 == 0) {
      fb.header.sequence = tick / 100 + 1;
      fb.header.send_time_s = t;
      fb.last_command_send_time_s = std::max(0.0, t - 0.05);
      fb.arms[0].h_e_W = {3.0 * std::sin(t), 0.0, -5.0, 0.1, 0.0, 0.0};
      // The channel peers' running totals (two-port TDPA energy, wave integral) grow as they do.
      fb.arms[0].channel_energy_j = 0.002 * static_cast<double>(tick / 100);
      fb.arms[0].wave_integral = {1e-3 * std::sin(t), 0.0, -2e-3 * t};
      link::setMeasuredPose(fb.arms[0], master.mapping().desired(0));
    }
    const double age = static_cast<double>(tick % 100) * 1e-3;
    master::MasterStatus status;
    stats.add(timeUs([&] { status = master.update(&fb, age); }));
    benchmark::DoNotOptimize(status);
    step();
    ++tick;
  }
  stats.report(state);
  if (master.state() != link::OperatorState::kEnabled) {
    state.SkipWithError("teleoperation stopped during the benchmark");
  }
}
// The scenarios' feedback method (local-model), and direct feedback for comparison.
void BM_MasterUpdate(benchmark::State& state) {
  runMasterUpdate(state, link::TeleopMode::kPosition, master::FeedbackMethod::kLocalModel);
}
BENCHMARK(BM_MasterUpdate)->Name("master_update");
void BM_MasterUpdateDirect(benchmark::State& state) {
  runMasterUpdate(state, link::TeleopMode::kPosition, master::FeedbackMethod::kDirect);
}
BENCHMARK(BM_MasterUpdateDirect)->Name("master_update_direct");
// The channel peers: two-port TDPA and wave variables.
void BM_MasterUpdateTdpaTwoPort(benchmark::State& state) {
  runMasterUpdate(state, link::TeleopMode::kPosition, master::FeedbackMethod::kTdpaTwoPort);
}
BENCHMARK(BM_MasterUpdateTdpaTwoPort)->Name("master_update_tdpa2");
void BM_MasterUpdateWave(benchmark::State& state) {
  runMasterUpdate(state, link::TeleopMode::kPosition, master::FeedbackMethod::kWave);
}
BENCHMARK(BM_MasterUpdateWave)->Name("master_update_wave");

// The same in velocity mode: the centring NLPD runs as well.
void BM_MasterUpdateVelocity(benchmark::State& state) {
  runMasterUpdate(state, link::TeleopMode::kVelocity, master::FeedbackMethod::kLocalModel);
}
BENCHMARK(BM_MasterUpdateVelocity)->Name("master_update_velocity");

// One tick of the simulated Sigma.7 with the operator's hand (what a scenario adds per tick).
void BM_HapticDeviceStep(benchmark::State& state) {
  sim::HapticDeviceSim device;
  sim::OperatorHand hand;
  sim::OperatorIntent intent;
  master::HapticDeviceCommand cmd;
  LatencyStats stats;
  for (auto _ : state) {
    const double t = device.time();
    intent.pose_D.p = Vec3(0.08 * std::cos(3.0 * t), 0.02, 0.08 * std::sin(3.0 * t));
    intent.pose_D.q = math::quatExp(Vec3(0.3 * std::sin(t), 0.0, 0.2));
    cmd.wrench_D << -40.0 * device.pose().p, -0.05 * math::quatLog(device.pose().q);
    stats.add(timeUs([&] {
      master::HapticDeviceState s;
      device.read(s);
      device.write(cmd);
      device.step(hand.update(intent, s));
    }));
    benchmark::DoNotOptimize(device.pose());
  }
  stats.report(state);
}
BENCHMARK(BM_HapticDeviceStep)->Name("haptic_device_step");

}  // namespace
}  // namespace fictel::bench
