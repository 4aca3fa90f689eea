// What the one-arm and the two-arm console runs share (console_run.cpp,
// two_arm_console_run.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include <fictel/console/console_run.h>
#include <fictel/console/console_server.h>
#include <fictel/console/session_recorder.h>
#include <fictel/console/space_mouse.h>
#include <fictel/scenarios/realtime_loop.h>
#include <fictel/scenarios/scenario_source.h>

namespace fictel::console::detail {

/// The summary every console run prints: how it ended, the loop's and the server's counters.
nlohmann::json consoleSummary(const std::string& scenario, double sim_seconds, bool faulted,
                              std::uint64_t inputs, const ConsoleServer& server,
                              const scenarios::RealtimeLoop& loop);

/// The session's recorder (none without --record), opened before the server: a path that cannot
/// be written is a usage error (config::ConfigError), said before anything is served.
std::unique_ptr<SessionRecorder> openRecorder(const ConsoleRunOptions& o, const std::string& label);
/// The space mouse (none without --spacemouse); no daemon is a usage error, said before serving.
std::unique_ptr<SpaceMouse> openSpaceMouse(const ConsoleRunOptions& o);
/// The summary's `space_mouse` and `recording` sections for those that were open.
void writeDevices(const SpaceMouse* space_mouse, const SessionRecorder* recorder,
                  nlohmann::json& summary);

/// `fictel console bimanual-teleop` (or a file over it): one device, two arms.
nlohmann::json runTwoArmConsole(const ConsoleRunOptions& o,
                                const scenarios::ScenarioSource& source);

/// Publish every this many 1 ms cycles: twice the page's frame rate, so each frame it sends is
/// at most half a frame old.
int publishEvery(double frame_hz, double period_s);

}  // namespace fictel::console::detail
