// A console session recorded as keyframes replays the same hand: at every 1 ms cycle the keyframe
// script gives the position, grasp and buttons the console's operator gave (random sessions),
// and through the whole closed loop (the contact scene) the replayed tool follows the recorded
// one.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/config/config.h>
#include <fictel/console/console_operator.h>
#include <fictel/console/rig_view.h>
#include <fictel/console/session_recorder.h>
#include <fictel/master/haptic_device.h>
#include <fictel/scenarios/operator_controls.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/teleop_operator.h>
#include <fictel/scenarios/teleop_rig.h>

#include "console_test_inputs.h"

namespace fictel::console {
namespace {

constexpr double kDt = 1e-3;

sim::IntentKeyframe toScript(const RecordedKeyframe& k) {
  sim::IntentKeyframe f;
  f.time_s = k.time_s;
  f.pose_D.p = Vec3(k.x, k.y, k.z);
  f.pose_D.q = Quat(Eigen::AngleAxisd(k.yaw_rad, Vec3::UnitZ()));
  f.grasp = k.grasp;
  f.buttons = k.buttons;
  return f;
}

// A random operator: every 20–400 ms a new drive (translation, a heading rate), a grasp, a button.
ConsoleInput randomInput(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ConsoleInput in;
  switch (rng() % 5) {
    case 0:
    case 1:
      in.kind = InputKind::kDrive;
      in.v = {u(rng), u(rng), (rng() % 3 == 0) ? 0.0 : u(rng)};
      in.w = {0.0, 0.0, (rng() % 2 == 0) ? 0.0 : u(rng)};
      break;
    case 2:
      in.kind = InputKind::kGrasp;
      in.value = 0.5 * (u(rng) + 1.0);
      break;
    case 3:
      in.kind = InputKind::kButton;
      in.button = ConsoleButton::kClutch;
      in.on = rng() % 2 == 0;
      break;
    default:
      in.kind = InputKind::kButton;
      in.button = ConsoleButton::kEngage;
      in.on = true;
      break;
  }
  return in;
}

TEST(ConsoleKeyframeTrace, TheScriptOfARandomSessionGivesTheSameIntentEveryCycle) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    ConsoleOperatorParams p;
    p.workspace_radius_m = 0.06;  // reached often: sliding along it keeps a keyframe per cycle
    ConsoleOperator op(p);
    KeyframeTrace trace;
    std::vector<sim::IntentKeyframe> frames;
    std::vector<sim::OperatorIntent> intents;
    std::array<RecordedKeyframe, 2> kfs;
    int next_input = 0;
    for (int k = 0; k < 8000; ++k) {
      const double t = k * kDt;
      if (k == next_input) {
        op.apply(randomInput(rng), t);
        next_input += 20 + static_cast<int>(rng() % 380);
      }
      const sim::OperatorIntent in = op.intent(t, kDt);
      intents.push_back(in);
      const int n = trace.observe(t, in, {}, kfs);
      for (int i = 0; i < n; ++i) frames.push_back(toScript(kfs[static_cast<std::size_t>(i)]));
    }
    for (int i = 0, n = trace.finish(kfs); i < n; ++i) frames.push_back(toScript(kfs[0]));
    EXPECT_FALSE(trace.tiltSeen());
    const sim::KeyframeScript script(frames);
    for (std::size_t k = 0; k < intents.size(); ++k) {
      const sim::OperatorIntent r = script.at(static_cast<double>(k) * kDt);
      ASSERT_LT((r.pose_D.p - intents[k].pose_D.p).norm(), 1e-12)
          << "seed " << seed << " cycle " << k;
      ASSERT_LT(r.pose_D.q.angularDistance(intents[k].pose_D.q), 1e-9)
          << "seed " << seed << " cycle " << k;
      ASSERT_NEAR(r.grasp, intents[k].grasp, 1e-12) << "seed " << seed << " cycle " << k;
      ASSERT_EQ(r.buttons, intents[k].buttons) << "seed " << seed << " cycle " << k;
    }
  }
}

TEST(ConsoleKeyframeTrace, ARollOrPitchIsReportedAsNotRecorded) {
  KeyframeTrace trace;
  std::array<RecordedKeyframe, 2> kfs;
  sim::OperatorIntent in;
  in.pose_D.q = Quat(Eigen::AngleAxisd(0.2, Vec3::UnitX()));
  (void)trace.observe(0.0, in, {}, kfs);
  EXPECT_TRUE(trace.tiltSeen());
}

TEST(ConsoleSessionRecorder, ARecordedConsoleSessionReplaysThroughTheClosedLoop) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("fictel_session_" + std::to_string(::getpid()) + ".yaml"))
                               .string();
  const config::Config c = scenarios::loadScenarioConfig("contact", {});
  scenarios::TeleopRig live(c);
  ConsoleOperator op = test::operatorFor(live.device());
  // The session: engage, move over the table, press down on it, a grasp change, lift, a heading.
  struct Step {
    double t;
    ConsoleInput in;
  };
  const auto drive = [](double x, double y, double z, double wz = 0.0) {
    ConsoleInput in;
    in.v = {x, y, z};
    in.w = {0.0, 0.0, wz};
    return in;
  };
  const ConsoleInput engage = test::pressed(ConsoleButton::kEngage);
  ConsoleInput grasp;
  grasp.kind = InputKind::kGrasp;
  grasp.value = 0.8;
  const std::vector<Step> steps = {
      {0.2, engage}, {1.0, drive(0, -0.9, 0)},   {2.0, drive(0, 0, -1)}, {3.2, drive(0, 0, 0)},
      {3.5, grasp},  {4.0, drive(0, 0, 1, 0.4)}, {5.0, drive(0, 0, 0)}};
  std::vector<Vec3> tool;
  std::vector<sim::OperatorIntent> intents;
  const int cycles = 6000;
  {
    SessionRecorder rec(path, "contact");
    std::size_t next = 0;
    for (int k = 0; k < cycles; ++k) {
      const double t = live.time();
      for (; next < steps.size() && steps[next].t <= t; ++next) op.apply(steps[next].in, t);
      const sim::OperatorIntent in = op.intent(t, kDt);
      rec.record(t, in, scenarios::controlsOf(live));
      intents.push_back(in);
      ASSERT_TRUE(live.tick(in));
      tool.push_back(live.replicaPose().p);
    }
    rec.finish(live.time());
    EXPECT_EQ(rec.lost(), 0u);
    EXPECT_GT(rec.keyframes(), 10u);
    EXPECT_LT(rec.keyframes(), static_cast<std::uint64_t>(cycles / 50)) << "kept where it changes";
  }
  ASSERT_EQ(live.master().state(), link::OperatorState::kEnabled);
  double deepest = 0.0;
  for (const Vec3& x : tool) deepest = std::min(deepest, x.z() - tool.front().z());
  EXPECT_LT(deepest, -0.015) << "the session pressed down";

  // The replay: the recording over the same scenario, its operator the keyframe script.
  const config::Config r = scenarios::loadScenarioConfig("contact", {}, {path});
  EXPECT_NEAR(r.number("teleop.duration"), cycles * kDt, 1e-9);
  scenarios::TeleopRig replay(r);
  scenarios::TeleopOperator scripted(r, kDt);
  double worst_tool = 0.0;
  for (int k = 0; k < cycles; ++k) {
    const sim::OperatorIntent in = scripted.intent(replay.time(), replay);
    const auto kk = static_cast<std::size_t>(k);
    ASSERT_LT((in.pose_D.p - intents[kk].pose_D.p).norm(), 1e-12) << "cycle " << k;
    ASSERT_EQ(in.buttons, intents[kk].buttons) << "cycle " << k;
    ASSERT_TRUE(replay.tick(in));
    worst_tool = std::max(worst_tool, (replay.replicaPose().p - tool[kk]).norm());
  }
  // The hand's damper sees the new rate one cycle early at each change (the script's rate is its
  // segment's): the tool's path stays within a fraction of a millimetre of the session's.
  EXPECT_LT(worst_tool, 2e-4);
  std::filesystem::remove(path);
}

// The operator's other controls ride in the keyframes: a session that switches the postural PD
// off, pushes with the FC, raises the link's delay and loss, presses STOP and then Reset replays
// each of them in the cycle the console applied it, and the replayed loop follows the live one.
TEST(ConsoleSessionRecorder, TheSwitchesStopAndLinkChangesOfASessionReplayInTheirCycles) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("fictel_controls_" + std::to_string(::getpid()) + ".yaml"))
                               .string();
  const config::Config c = scenarios::loadScenarioConfig("contact", {});
  scenarios::TeleopRig live(c, 0.3);  // the console sizes its link for the slider
  ConsoleOperator op = test::operatorFor(live.device());
  const ConsoleInput engage = test::pressed(ConsoleButton::kEngage);
  const auto toggle = [](ConsoleSwitch which, bool on) {
    ConsoleInput in;
    in.kind = InputKind::kSwitch;
    in.which = which;
    in.on = on;
    return in;
  };
  ConsoleInput down;
  down.v = {0.0, 0.0, -0.5};
  ConsoleInput still;
  // What the console's loop does with each kind of input (console_run.cpp).
  std::uint32_t presses = 0;
  const auto console = [&](double t, int step) {
    switch (step) {
      case 0:
        op.apply(engage, t);
        break;
      case 1:
        ASSERT_TRUE(applySwitch(live, toggle(ConsoleSwitch::kPosturalPd, false), 15.0));
        break;
      case 2:
        op.apply(down, t);
        break;
      case 3:
        ASSERT_TRUE(applySwitch(live, toggle(ConsoleSwitch::kForceControl, true), 15.0));
        break;
      case 4:
        op.apply(still, t);
        break;
      case 5:
        ASSERT_EQ(live.setLinkImpairment(0.12, 0.1), "");
        break;
      case 6:
        live.requestStop();
        presses |= scenarios::kControlStop;
        break;
      case 7:
        live.requestStopReset();
        presses |= scenarios::kControlStopReset;
        break;
      case 8:
        ASSERT_TRUE(applySwitch(live, toggle(ConsoleSwitch::kForceControl, false), 15.0));
        break;
      default:
        ASSERT_TRUE(applySwitch(live, toggle(ConsoleSwitch::kPosturalPd, true), 15.0));
        break;
    }
  };
  const double step_times[] = {0.2, 0.8, 1.0, 1.6, 1.9, 2.2, 3.0, 3.4, 3.8, 4.1};
  const int cycles = 5000;
  std::vector<Vec3> tool;
  std::vector<scenarios::OperatorControls> applied;
  std::vector<link::OperatorState> states;
  std::vector<replica::HoldReason> holding;
  {
    SessionRecorder rec(path, "contact");
    std::size_t next = 0;
    for (int k = 0; k < cycles; ++k) {
      const double t = live.time();
      presses = 0;
      for (; next < std::size(step_times) && step_times[next] <= t; ++next) {
        console(t, static_cast<int>(next));
      }
      scenarios::OperatorControls now = scenarios::controlsOf(live);
      applied.push_back(now);
      now.bits |= presses;
      const sim::OperatorIntent in = op.intent(t, kDt);
      rec.record(t, in, now);
      ASSERT_TRUE(live.tick(in));
      tool.push_back(live.replicaPose().p);
      states.push_back(live.master().state());
      holding.push_back(live.gate().reason);
    }
    rec.finish(live.time());
    EXPECT_EQ(rec.lost(), 0u);
  }
  // The session did what it says: FC on, the stop held the replica, the link changed.
  const auto count = [&](auto pred) { return std::count_if(applied.begin(), applied.end(), pred); };
  EXPECT_GT(count([](const auto& a) { return (a.bits & scenarios::kControlForce) != 0; }), 1500);
  EXPECT_GT(count([](const auto& a) { return a.delay_s == 0.12 && a.loss == 0.1; }), 2000);
  EXPECT_GT(std::count(states.begin(), states.end(), link::OperatorState::kStopped), 300);

  const config::Config r = scenarios::loadScenarioConfig("contact", {}, {path});
  scenarios::ControlsTrack track(r);
  ASSERT_FALSE(track.empty());
  EXPECT_DOUBLE_EQ(track.maxDelay(), 0.12);
  scenarios::TeleopRig replay(r, track.maxDelay() + r.number("link.jitter_s"));
  scenarios::TeleopOperator scripted(r, kDt);
  double worst_tool = 0.0;
  for (int k = 0; k < cycles; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const double t = replay.time();
    track.apply(replay, t);
    ASSERT_EQ(scenarios::controlsOf(replay), applied[kk]) << "cycle " << k;
    ASSERT_TRUE(replay.tick(scripted.intent(t, replay)));
    ASSERT_EQ(replay.master().state(), states[kk]) << "cycle " << k;
    ASSERT_EQ(replay.gate().reason, holding[kk]) << "cycle " << k;
    worst_tool = std::max(worst_tool, (replay.replicaPose().p - tool[kk]).norm());
  }
  EXPECT_LT(worst_tool, 5e-4);
  // PD off, FC on, the link, STOP, Reset, FC off, PD on.
  EXPECT_EQ(track.changes(), 7u);

  // A replay with a link of its own (--set) keeps it until the session changed the link.
  const config::Config r2 = scenarios::loadScenarioConfig("contact", {"link.delay_s=0.2"}, {path});
  scenarios::ControlsTrack track2(r2);
  scenarios::TeleopRig replay2(r2, track2.maxDelay() + r2.number("link.jitter_s"));
  scenarios::TeleopOperator scripted2(r2, kDt);
  for (int k = 0; k < cycles; ++k) {
    const double t = replay2.time();
    track2.apply(replay2, t);
    const double expected = applied[static_cast<std::size_t>(k)].delay_s == 0.12 ? 0.12 : 0.2;
    ASSERT_EQ(replay2.linkConfig().delay_s, expected) << "cycle " << k;
    ASSERT_TRUE(replay2.tick(scripted2.intent(t, replay2)));
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace fictel::console
