// A two-arm console session (fictel console bimanual-teleop --record) replayed: the hand, the
// arm selections, coordination and the relative term, the link, STOP and Reset ride in the
// keyframes, and
// the replayed rig applies each in the cycle the console did — both arms follow the session's
// paths.
#include <algorithm>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fictel/config/config.h>
#include <fictel/console/console_operator.h>
#include <fictel/console/rig_view.h>
#include <fictel/console/session_recorder.h>
#include <fictel/console/two_arm_rig_view.h>
#include <fictel/scenarios/operator_controls.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/teleop_script.h>
#include <fictel/scenarios/two_arm_teleop_rig.h>

#include "console_test_inputs.h"

namespace fictel::console {
namespace {

TEST(TwoArmConsoleReplay, TheSelectionsCoordinationAndStopOfASessionReplayInTheirCycles) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("fictel_two_arm_" + std::to_string(::getpid()) + ".yaml"))
                               .string();
  const config::Config c = scenarios::loadScenarioConfig("bimanual-teleop", {});
  scenarios::TwoArmTeleopRig live(c, 0.2);  // the console sizes its link for the slider
  scenarios::TwoArmReplicaInputs in;
  in.object = scenarios::readCarriedObject(c, live.replica());
  ConsoleOperator op = test::operatorFor(live.device());
  ConsoleInput move;
  const auto drive = [&](double vy, double vz, double t) {
    move.v = {0.0, vy, vz};
    op.apply(move, t);
  };
  const auto toggle = [](ConsoleSwitch which, bool on) {
    ConsoleInput s;
    s.kind = InputKind::kSwitch;
    s.which = which;
    s.on = on;
    return s;
  };
  std::uint32_t presses = 0;
  // What the console's loop does with the page's inputs (two_arm_console_run.cpp).
  const auto console = [&](double t, int step) {
    switch (step) {
      case 0:
        op.apply(test::pressed(ConsoleButton::kEngage), t);
        break;
      case 1:
        ASSERT_TRUE(applyArmSelection(live, 2));
        break;
      case 2:
        drive(-0.5, 0.0, t);  // the right hand away from the box
        break;
      case 3:
        drive(0.5, 0.0, t);  // and back
        break;
      case 4:
        drive(0.0, 0.0, t);
        break;
      case 5:
        ASSERT_TRUE(applySwitch(live, toggle(ConsoleSwitch::kCoordination, true), 10.0));
        break;
      case 6:
        ASSERT_TRUE(applySwitch(live, toggle(ConsoleSwitch::kRelativeCartesian, true), 10.0));
        break;
      case 7:
        drive(0.0, 0.5, t);  // the box up 1 cm
        break;
      case 8:
        drive(0.0, 0.0, t);
        break;
      case 9:
        ASSERT_EQ(live.setLinkImpairment(0.12, 0.05), "");
        break;
      case 10:
        live.requestStop();
        presses |= scenarios::kControlStop;
        break;
      default:
        live.requestStopReset();
        presses |= scenarios::kControlStopReset;
        break;
    }
  };
  const double step_times[] = {0.1, 1.0, 1.2, 1.7, 2.2, 2.5, 2.6, 3.4, 3.9, 4.2, 4.6, 5.0};
  const int cycles = 5500;
  std::vector<std::array<Vec3, 2>> tools;
  std::vector<scenarios::OperatorControls> applied;
  std::vector<link::OperatorState> states;
  std::vector<bool> coordinated;
  {
    SessionRecorder rec(path, "bimanual-teleop");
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
      const sim::OperatorIntent intent = op.intent(t, kConsolePeriod_s);
      rec.record(t, intent, now);
      ASSERT_TRUE(live.tick(intent, in));
      tools.push_back({live.replica().tcp(0).p, live.replica().tcp(1).p});
      states.push_back(live.master().state());
      coordinated.push_back(live.replica().output().coordinated);
    }
    rec.finish(live.time());
    EXPECT_EQ(rec.lost(), 0u);
  }
  // The session did what it says: the right arm alone, then coordinated, then stopped.
  const auto count = [&](auto pred) { return std::count_if(applied.begin(), applied.end(), pred); };
  EXPECT_GT(count([](const auto& a) {
              return (a.bits & (scenarios::kControlArmLeft | scenarios::kControlArmRight)) ==
                     scenarios::kControlArmRight;
            }),
            1000);
  EXPECT_GT(std::count(coordinated.begin(), coordinated.end(), true), 1500);
  EXPECT_GT(std::count(states.begin(), states.end(), link::OperatorState::kStopped), 300);

  const config::Config r = scenarios::loadScenarioConfig("bimanual-teleop", {}, {path});
  scenarios::ControlsTrack track(r);
  ASSERT_FALSE(track.empty());
  EXPECT_DOUBLE_EQ(track.maxDelay(), 0.12);
  // As bimanual_teleop_scenario.cpp sizes it.
  scenarios::TwoArmTeleopRig replay(r, track.maxDelay() + r.number("link.jitter_s"));
  const sim::KeyframeScript script = scenarios::readKeyframeScript(r);
  double worst = 0.0;
  for (int k = 0; k < cycles; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const double t = replay.time();
    track.apply(replay, t);
    ASSERT_EQ(scenarios::controlsOf(replay), applied[kk]) << "cycle " << k;
    ASSERT_TRUE(replay.tick(script.at(t), in));
    ASSERT_EQ(replay.master().state(), states[kk]) << "cycle " << k;
    ASSERT_EQ(replay.replica().output().coordinated, coordinated[kk]) << "cycle " << k;
    for (int h = 0; h < 2; ++h) {
      worst = std::max(worst,
                       (replay.replica().tcp(h).p - tools[kk][static_cast<std::size_t>(h)]).norm());
    }
  }
  std::printf("two-arm replay: both tools within %.3f mm of the session's, %zu control changes\n",
              1e3 * worst, track.changes());
  EXPECT_LT(worst, 5e-4);
  // Right arm, coordination (both arms), relative term, the link, STOP, Reset.
  EXPECT_EQ(track.changes(), 6u);

  // The same file through the scenario, as `fictel run bimanual-teleop --operator-from` runs it
  // (its link sized for the recorded delay and jitter; its duration long enough for the verdict).
  scenarios::ScenarioContext ctx;
  ctx.out_dir = (std::filesystem::temp_directory_path() /
                 ("fictel_two_arm_run_" + std::to_string(::getpid())))
                    .string();
  ctx.progress = false;
  ctx.plot = false;
  const nlohmann::json summary =
      scenarios::runScenario("bimanual-teleop", {"teleop.duration=9"}, ctx, {path});
  EXPECT_EQ(summary["completed"], true) << summary.dump();
  EXPECT_EQ(summary["operator_controls"]["changes"], 6) << summary.dump();
  std::filesystem::remove_all(ctx.out_dir);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace fictel::console
