// The `fictel` command line: run scenarios, sweeps and benchmarks on the simulated setup.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#ifdef FICTEL_WITH_BENCH
#include "bench_runner.h"
#endif

int main(int argc, char** argv) {
  CLI::App app{"fictel — Fractal Impedance Control teleoperation stack"};
  app.require_subcommand(1);

#ifdef FICTEL_WITH_BENCH
  auto* bench = app.add_subcommand("bench", "Run the latency benchmarks and print a table");
  std::string bench_group;
  bool bench_json = false;
  double bench_min_time = 0.5;
  bench->add_option("group", bench_group, "Only benchmarks whose name matches this regex");
  bench->add_flag("--json", bench_json, "Print JSON instead of a table");
  bench->add_option("--min-time", bench_min_time, "Minimum seconds per benchmark");
  bench->callback([&] {
    const auto rows = fictel::bench::runBenchmarks(bench_group, bench_min_time);
    std::fputs((bench_json ? fictel::bench::formatJson(rows) : fictel::bench::formatTable(rows)).c_str(),
               stdout);
  });
#endif

  CLI11_PARSE(app, argc, argv);
  return 0;
}
