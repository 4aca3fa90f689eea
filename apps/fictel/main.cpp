// The `fictel` command line: run scenarios and benchmarks on the embedded simulated setup.
#include <algorithm>
#include <cstdio>
#include <malloc.h>
#include <memory>
#include <signal.h>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <fictel/config/config.h>
#include <fictel/config/declared_params.h>
#include <fictel/console/console_run.h>
#include <fictel/console/live_console.h>
#include <fictel/robot/model_error.h>
#include <fictel/scenarios/delay_sweep.h>
#include <fictel/scenarios/feedback_peers.h>
#include <fictel/scenarios/node_runs.h>
#include <fictel/scenarios/provenance.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/scenario_params.h>
#include <fictel/scenarios/scenario_source.h>
#include <fictel/sim/sim_error.h>

#include "exit_codes.h"

#ifdef FICTEL_WITH_BENCH
#include "bench_runner.h"
#endif

namespace {

using namespace fictel::cli;  // the exit codes

// SIGINT / SIGTERM: the run stops at its next cycle and writes what ran ("completed": false).
// The handler only sets a lock-free atomic flag (async-signal-safe). It is installed whatever the
// signal's disposition was, so a run started in the background of a script (SIGINT ignored) stops
// on SIGINT too; SA_RESETHAND: a second signal kills at once.
extern "C" void onStopSignal(int /*signal*/) {
  fictel::scenarios::requestStop();
}

void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = &onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// A scenario's parameters as their structs declare them: docs/parameters.md is this output.
int paramsCommand(const std::string& scenario, const std::vector<std::string>& overrides,
                  const std::vector<std::string>& config_files) {
  const fictel::config::Config c =
      fictel::scenarios::loadScenarioConfig(scenario, overrides, config_files);
  const std::string table =
      fictel::config::parametersMarkdown(fictel::scenarios::scenarioParameters(c));
  std::printf("%s", table.c_str());
  return kExitOk;
}

// What a run wrote, as its summary lists it: the log, the summary, the config, the plot and its
// script when drawn, the snapshots and B-mode images taken.
std::string writtenFiles(const nlohmann::json& summary) {
  std::string files = "log.csv,summary.json,config.yaml";
  const std::string plot = summary.value("plot", std::string());
  if (!plot.empty()) {  // the figure and the gnuplot script that drew it (to re-plot by hand)
    files += "," + plot.substr(0, plot.size() - std::string(".png").size()) + ".gp," + plot;
  }
  if (summary.contains("files") && summary["files"].is_array()) {  // a scenario's own outputs
    for (const auto& f : summary["files"]) {
      if (f.is_string()) files += "," + f.get<std::string>();
    }
  }
  for (const char* list : {"snapshots", "bmode_images"}) {
    if (!summary.contains(list) || !summary[list].is_array()) continue;
    for (const auto& item : summary[list]) {
      if (item.is_object() && item.contains("file") && item["file"].is_string()) {
        files += "," + item["file"].get<std::string>();
      }
    }
  }
  return files;
}

// An --operator-from file holds the operator and nothing else: a recording that changed gains or
// the link would not compare methods on the same footing (the link changes the operator made at
// the console are in the keyframes, operator_controls.h).
void checkOperatorFile(const std::string& path) {
  const fictel::config::Config f = fictel::config::Config::loadFile(path);
  for (const std::string& key : f.leafKeys()) {
    if (key.rfind("teleop.keyframes", 0) != 0 && key != "teleop.duration") {
      throw fictel::config::ConfigError("--operator-from '" + path + "': key '" + key +
                                        "' is not the operator's (teleop.keyframes, "
                                        "teleop.duration)");
    }
  }
  if (!f.has("teleop.keyframes")) {
    throw fictel::config::ConfigError("--operator-from '" + path + "': no 'teleop.keyframes'");
  }
}

void printConsoleUrl(const std::string& url) {
  std::printf("console: %s\n", url.c_str());
  std::fflush(stdout);
}

// `--console` of `fictel run`: the page the scripted run is shown in, or none.
struct RunConsoleOptions {
  bool on = false;
  fictel::console::ConsoleServerOptions server;
};

int runCommand(const std::string& name, const std::string& out_dir,
               const std::vector<std::string>& config_files,
               const std::vector<std::string>& overrides, bool quiet, bool force,
               const RunConsoleOptions& live) {
  const fictel::scenarios::ScenarioSource source = fictel::scenarios::resolveScenarioSource(name);
  fictel::scenarios::ScenarioContext ctx;
  std::unique_ptr<fictel::console::LiveConsole> console;
  if (live.on) {
    const auto ok = fictel::console::liveScenarios();
    if (std::find(ok.begin(), ok.end(), source.base) == ok.end()) {
      std::string known;
      for (const std::string& k : ok) known += (known.empty() ? "" : ", ") + k;
      throw fictel::config::ConfigError("--console: scenario '" + name +
                                        "' is not one the console shows (" + known + ")");
    }
    console =
        std::make_unique<fictel::console::LiveConsole>(live.server, source.label, printConsoleUrl);
    ctx.live = console.get();
  }
  ctx.out_dir = out_dir.empty() ? "runs/" + source.label : out_dir;
  ctx.progress = !quiet;
  ctx.snapshots = true;  // a run writes the scene's snapshots (sweeps opt in with --snapshots)
  ctx.out_dir_policy =
      force ? fictel::scenarios::OutDirPolicy::kClear : fictel::scenarios::OutDirPolicy::kRefuse;
  nlohmann::json summary = fictel::scenarios::runScenario(name, overrides, ctx, config_files);
  if (console) {
    nlohmann::json c;
    console->writeTo(c);
    summary["console"] = c;
    if (!console->error().empty()) std::fprintf(stderr, "console: %s\n", console->error().c_str());
  }
  std::printf("%s\n", summary.dump(2).c_str());
  std::fprintf(stderr, "wrote %s/{%s}\n", ctx.out_dir.c_str(), writtenFiles(summary).c_str());
  if (summary.value("interrupted", false)) {
    std::fprintf(stderr, "interrupted at t = %g s: the outputs hold what ran\n",
                 summary.value("sim_seconds", 0.0));
  }
  return summary.value("completed", false) ? kExitOk : kExitRunFailed;
}

// `fictel master|replica`: one side of a teleoperation over DDS, on the wall clock.
int nodeCommand(fictel::scenarios::NodeRole role, const std::string& name,
                const std::string& out_dir, const std::vector<std::string>& config_files,
                const std::vector<std::string>& overrides, bool quiet, bool force) {
  const bool master = role == fictel::scenarios::NodeRole::kMaster;
  const fictel::scenarios::ScenarioSource source = fictel::scenarios::resolveScenarioSource(name);
  fictel::scenarios::ScenarioContext ctx;
  ctx.out_dir =
      out_dir.empty() ? "runs/" + source.label + (master ? "-master" : "-replica") : out_dir;
  ctx.progress = !quiet;
  ctx.out_dir_policy =
      force ? fictel::scenarios::OutDirPolicy::kClear : fictel::scenarios::OutDirPolicy::kRefuse;
  const nlohmann::json summary =
      fictel::scenarios::runNode(role, name, overrides, ctx, config_files);
  std::printf("%s\n", summary.dump(2).c_str());
  std::fprintf(stderr, "wrote %s/{log.csv,summary.json,config.yaml}\n", ctx.out_dir.c_str());
  return summary.value("completed", false) ? kExitOk : kExitRunFailed;
}

// Exit code of a sweep: interrupted (what finished is in sweep.csv), or a run is not stable.
int sweepResult(const nlohmann::json& r, const std::string& dir) {
  if (r.value("interrupted", false)) {
    std::fprintf(stderr,
                 "interrupted: %zu of %zu points in %s/sweep.csv; run the same command with "
                 "--resume to finish\n",
                 r.value("points_done", std::size_t{0}), r.value("points", std::size_t{0}),
                 dir.c_str());
    return kExitRunFailed;
  }
  std::fprintf(stderr, "wrote %s/{sweep.csv,sweep_by_delay.csv,sweep.json,sweep.png}\n",
               dir.c_str());
  return r.value("all_stable", false) ? kExitOk : kExitUnstable;
}

int sweepCommand(const fictel::scenarios::DelaySweepSpec& spec, const std::string& out_dir,
                 bool quiet) {
  const std::string dir = out_dir.empty() ? "runs/sweep-delay" : out_dir;
  return sweepResult(fictel::scenarios::runDelaySweep(spec, dir, !quiet), dir);
}

// `fictel sweep peers`: every feedback method on free space and held contact, on a grid sized to
// run in minutes (any axis can be given explicitly).
int peersCommand(fictel::scenarios::DelaySweepSpec spec, bool scenario_given, bool grid_given,
                 const std::string& out_dir, bool quiet) {
  if (spec.methods.empty()) {
    for (const auto& peer : fictel::scenarios::feedbackPeers()) spec.methods.push_back(peer.name);
  }
  if (!grid_given) {
    spec.delays_s = {0.0, 0.1, 0.5, 1.0, 2.0};
    spec.feedback_hz = {10.0};
    spec.loss = {0.0, 0.2};
    if (spec.k_h.empty()) spec.k_h = {0.5, 1.0};
  }
  const std::vector<std::string> scenarios =
      scenario_given ? std::vector<std::string>{spec.scenario}
                     : std::vector<std::string>{"free-space", "contact-hold"};
  const std::string dir = out_dir.empty() ? "runs/sweep-peers" : out_dir;
  int code = kExitOk;
  for (const std::string& s : scenarios) {
    spec.scenario = s;
    const int c =
        sweepResult(fictel::scenarios::runDelaySweep(spec, dir + "/" + s, !quiet), dir + "/" + s);
    if (c == kExitRunFailed) return c;
    code = std::max(code, c);
  }
  return code;
}

// `fictel console`: the operator console in the browser, until Ctrl-C.
int consoleCommand(fictel::console::ConsoleRunOptions o) {
  o.on_listening = printConsoleUrl;
  const nlohmann::json summary = fictel::console::runConsole(o);
  std::printf("%s\n", summary.dump(2).c_str());
  return summary.value("completed", false) ? kExitOk : kExitRunFailed;
}

#ifdef FICTEL_WITH_BENCH
void printBench(const std::string& group, bool json, double min_time) {
  const auto rows = fictel::bench::runBenchmarks(group, min_time);
  std::fputs((json ? fictel::bench::formatJson(rows) : fictel::bench::formatTable(rows)).c_str(),
             stdout);
  if (json) return;
  // The QP goal is relative: ours against the ALGLIB oracle on the same problems.
  const fictel::bench::BenchRow *ours = nullptr, *alglib = nullptr;
  for (const auto& r : rows) {
    if (r.name == "qp_ours") ours = &r;
    if (r.name == "qp_alglib") alglib = &r;
  }
  if (ours && alglib && ours->median_us > 0.0) {
    std::printf("qp_alglib / qp_ours: %.1fx at the median, %.1fx at p99\n",
                alglib->median_us / ours->median_us, alglib->p99_us / ours->p99_us);
  }
}
#endif

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fictel — bilateral teleoperation with Fractal Impedance Control (simulated setup)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("fictel ") + fictel::scenarios::fictelVersion() +
                                        " (git " + fictel::scenarios::fictelGitRevision() + ")");

  auto* run = app.add_subcommand("run", "Run a scenario on the simulated setup");
  std::string scenario, out_dir;
  std::vector<std::string> overrides, config_files;
  bool quiet = false;
  run->add_option("scenario", scenario,
                  "Scenario: " + fictel::scenarios::scenarioNames() +
                      ", or a YAML file whose `scenario:` key names the one it is written over")
      ->required();
  run->add_option("--out", out_dir, "Output directory (default runs/<scenario>)");
  run->add_option("--config", config_files,
                  "A YAML file written over the scenario's config before --set (repeatable)")
      ->check(CLI::ExistingFile);
  run->add_option("--set", overrides, "Override a config value: key=value (repeatable)");
  run->add_flag("--quiet", quiet, "No progress line");
  bool force = false;
  run->add_flag("--force", force,
                "Clear an output directory that holds another run's outputs (else refused)");
  std::string operator_from;
  run->add_option("--operator-from", operator_from,
                  "Replay an operator recorded by `fictel console --record` (a teleop.keyframes "
                  "file) instead of the scenario's script")
      ->check(CLI::ExistingFile);
  RunConsoleOptions run_console;
  run->add_flag("--console", run_console.on,
                "Run on the wall clock and show it live in a web page (one-arm teleoperation)");
  run->add_option("--port", run_console.server.port, "With --console: the page's TCP port")
      ->capture_default_str();
  run->add_option("--bind", run_console.server.bind,
                  "With --console: the address; other than loopback it needs --token")
      ->capture_default_str();
  run->add_option("--token", run_console.server.token,
                  "With --console: a secret every request must carry (?token=...)");

  auto* sweep = app.add_subcommand(
      "sweep", "Run a teleoperation scenario over a grid of link delays, feedback rates, losses");
  std::string sweep_what, sweep_out;
  fictel::scenarios::DelaySweepSpec sweep_spec;
  bool sweep_quiet = false;
  sweep
      ->add_option("what", sweep_what,
                   "What to sweep: delay (one scenario), peers (every feedback method on "
                   "free-space and contact-hold)")
      ->required()
      ->check(CLI::IsMember({"delay", "peers"}));
  auto* scenario_opt =
      sweep->add_option("--scenario", sweep_spec.scenario, "Scenario (default free-space)");
  auto* delays_opt =
      sweep->add_option("--delays", sweep_spec.delays_s, "One-way delays [s]")->delimiter(',');
  auto* feedback_opt =
      sweep->add_option("--feedback", sweep_spec.feedback_hz, "Feedback rates [Hz]")
          ->delimiter(',');
  auto* loss_opt =
      sweep->add_option("--loss", sweep_spec.loss, "Loss probabilities")->delimiter(',');
  sweep->add_option("--kh", sweep_spec.k_h, "Fixed K_H values (default: the scenario's grasp)")
      ->delimiter(',');
  sweep
      ->add_option(
          "--methods", sweep_spec.methods,
          "Feedback methods (peers): local-model, nlpd, direct, linear, tdpa, tank, tdpa-2port, "
          "wave (default: the scenario's; sweep peers: all)")
      ->delimiter(',');
  sweep->add_option("--jobs", sweep_spec.jobs, "Parallel runs (default: one per core)");
  sweep
      ->add_option("--config", sweep_spec.config_files,
                   "A YAML file written over the scenario's config in every run (repeatable)")
      ->check(CLI::ExistingFile);
  sweep->add_option("--set", sweep_spec.overrides, "Override a config value for every run");
  sweep->add_option("--out", sweep_out, "Output directory (default runs/sweep-delay)");
  sweep->add_flag("--quiet", sweep_quiet, "No progress lines");
  sweep->add_flag("--resume", sweep_spec.resume,
                  "Continue an interrupted sweep in --out: skip the points already in sweep.csv");
  sweep->add_flag("--force", sweep_spec.force,
                  "Clear an output directory that holds another run's outputs (else refused)");
  sweep->add_flag("--run-plots", sweep_spec.run_plots,
                  "Draw every run's own figure too (slower: gnuplot per run)");
  sweep->add_flag("--snapshots", sweep_spec.run_snapshots,
                  "Write every run's scene snapshots too (slower: offscreen rendering per run)");
  sweep
      ->add_option("--run-log-every", sweep_spec.run_log_every,
                   "Each run's log.csv keeps every N-th 1 ms cycle (default 10: 100 Hz; 1: all)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000}));

  // The two sides of a teleoperation as two processes (two hosts) over DDS: the same options.
  struct NodeOptions {
    std::string scenario, out_dir;
    std::vector<std::string> overrides, config_files;
    bool quiet = false, force = false, secure = false;
  };
  NodeOptions node_opts[2];
  CLI::App* node_cmds[2] = {
      app.add_subcommand("master",
                         "Run the operator's side (device, operator, master) over DDS, real time"),
      app.add_subcommand("replica",
                         "Run the patient's side (watchdog, arm, plant) over DDS, real time")};
  for (int i = 0; i < 2; ++i) {
    CLI::App* cmd = node_cmds[i];
    NodeOptions& o = node_opts[i];
    cmd->add_option("scenario", o.scenario,
                    "Scenario: free-space, contact, contact-hold, or a YAML file over one")
        ->required();
    cmd->add_option("--out", o.out_dir,
                    std::string("Output directory (default runs/<scenario>-") +
                        (i == 0 ? "master)" : "replica)"));
    cmd->add_option("--config", o.config_files, "A YAML file written over the config (repeatable)")
        ->check(CLI::ExistingFile);
    cmd->add_option("--set", o.overrides, "Override a config value: key=value (repeatable)");
    cmd->add_flag("--quiet", o.quiet, "No progress line");
    cmd->add_flag("--force", o.force, "Clear an output directory that holds another run's outputs");
    cmd->add_flag("--secure", o.secure,
                  "DDS Security: authenticated, access-controlled, encrypted, with the files in "
                  "dds.security.dir (scripts/make_test_security.sh writes a test set)");
  }

  auto* console = app.add_subcommand(
      "console",
      "Teleoperate the simulation by hand from a web page (keyboard, mouse, gamepad, space "
      "mouse)");
  fictel::console::ConsoleRunOptions console_opts;
  console->add_option("scenario", console_opts.scenario,
                      "Scenario: free-space, contact (default), contact-hold, bimanual-teleop (one "
                      "device, two arms), or a YAML file over one");
  console->add_option("--port", console_opts.server.port, "TCP port of the page (0: any free one)")
      ->capture_default_str();
  console
      ->add_option("--bind", console_opts.server.bind,
                   "Address to listen on; other than loopback it needs --token")
      ->capture_default_str();
  console->add_option("--token", console_opts.server.token,
                      "A secret every request must carry (?token=...); needed off loopback");
  console
      ->add_option("--duration", console_opts.duration_s,
                   "Stop after this many seconds (0: at Ctrl-C)")
      ->check(CLI::Range(0.0, fictel::scenarios::kMaxDuration_s));
  console
      ->add_option("--config", console_opts.config_files,
                   "A YAML file written over the config (repeatable)")
      ->check(CLI::ExistingFile);
  console->add_option("--set", console_opts.overrides,
                      "Override a config value: key=value (repeatable)");
  console
      ->add_option("--max-delay", console_opts.max_delay_s,
                   "Longest one-way link delay [s] the page may set (sizes the link's queues)")
      ->check(CLI::Range(0.0, fictel::scenarios::kMaxLinkDelay_s))
      ->capture_default_str();
  console->add_option("--record", console_opts.record_path,
                      "Record the operator's hand to FILE (replay: fictel run SCENARIO "
                      "--operator-from FILE)");
  console->add_flag("--spacemouse", console_opts.space_mouse,
                    "A 3Dconnexion space mouse drives the hand too (through spacenavd)");
  console
      ->add_option("--spacemouse-socket", console_opts.space_mouse_params.socket,
                   "spacenavd's socket (default: $SPNAV_SOCKET, else /var/run/spnav.sock)")
      ->needs("--spacemouse");
  console
      ->add_option("--spacemouse-full-scale", console_opts.space_mouse_params.full_scale,
                   "The space mouse's count at full deflection")
      ->check(CLI::PositiveNumber)
      ->needs("--spacemouse")
      ->capture_default_str();

  auto* list = app.add_subcommand("list", "List the scenarios `fictel run` knows");
  auto* params = app.add_subcommand(
      "params",
      "Print a scenario's declared parameters (key, unit, allowed values, value, meaning) as "
      "Markdown: docs/parameters.md is `fictel params`");
  std::string params_scenario = fictel::scenarios::kParametersDocScenario;
  std::vector<std::string> params_overrides, params_files;
  params->add_option("scenario", params_scenario, "Scenario (default contact-hold) or a YAML file");
  params->add_option("--config", params_files, "A YAML file written over it (repeatable)")
      ->check(CLI::ExistingFile);
  params->add_option("--set", params_overrides, "Apply key=value first (repeatable)");

#ifdef FICTEL_WITH_BENCH
  auto* bench = app.add_subcommand("bench", "Run the latency benchmarks and print a table");
  std::string bench_group;
  bool bench_json = false;
  double bench_min_time = 0.5;
  bench->add_option("group", bench_group, "Only benchmarks whose name matches this regex");
  bench->add_flag("--json", bench_json, "Print JSON instead of a table");
  bench->add_option("--min-time", bench_min_time, "Minimum seconds per benchmark");
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // app.exit prints --help, --version or the error; CLI11's own codes (105, 106, 109...) are
    // folded into ours.
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  if (sweep_spec.resume && sweep_spec.force) {
    std::fprintf(stderr, "error: --resume and --force exclude each other\n");
    return kExitUsage;
  }
  installStopHandlers();
  // A fixed mmap threshold: glibc otherwise raises it when a large block (a YAML document, the
  // model) is freed, and later large buffers then stay on the heap; peak RSS was 9 MB higher with
  // any --set than without, whatever the run's length (docs/logs.md).
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
  try {
    if (*params) return paramsCommand(params_scenario, params_overrides, params_files);
    if (*list) {
      for (const auto& s : fictel::scenarios::registeredScenarios()) {
        std::printf("%-14s %s\n", s.name, s.description);
      }
      return kExitOk;
    }
    if (*console) return consoleCommand(console_opts);
    if (*run) {
      if (!operator_from.empty()) {
        checkOperatorFile(operator_from);
        config_files.push_back(operator_from);  // over the scenario, before the other --config
      }
      return runCommand(scenario, out_dir, config_files, overrides, quiet, force, run_console);
    }
    for (int i = 0; i < 2; ++i) {
      if (!*node_cmds[i]) continue;
      NodeOptions o = node_opts[i];
      // --secure is dds.secure=true, before the user's own --set (which may name the files).
      if (o.secure) o.overrides.insert(o.overrides.begin(), "dds.secure=true");
      return nodeCommand(
          i == 0 ? fictel::scenarios::NodeRole::kMaster : fictel::scenarios::NodeRole::kReplica,
          o.scenario, o.out_dir, o.config_files, o.overrides, o.quiet, o.force);
    }
    if (*sweep && sweep_what == "peers") {
      return peersCommand(sweep_spec, scenario_opt->count() > 0,
                          delays_opt->count() + feedback_opt->count() + loss_opt->count() > 0,
                          sweep_out, sweep_quiet);
    }
    if (*sweep) return sweepCommand(sweep_spec, sweep_out, sweep_quiet);
#ifdef FICTEL_WITH_BENCH
    if (*bench) printBench(bench_group, bench_json, bench_min_time);
  } catch (const fictel::bench::BenchFilterError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitUsage;
#endif
  } catch (const fictel::config::ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitUsage;
  } catch (const fictel::console::ConsoleServerError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitUsage;
  } catch (const fictel::sim::SimError& e) {  // the simulated set-up refused a value or a model
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitUsage;
  } catch (const fictel::robot::ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitRunFailed;
  }
  return kExitOk;
}
