#include <cstdio>
#include <filesystem>
#include <fstream>

#include <fictel/config/config.h>
#include <fictel/scenarios/delay_sweep.h>
#include <fictel/scenarios/plot.h>
#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string comboName(double fb, double loss) {
  return "fb" + num(fb) + "_loss" + num(loss);
}

}  // namespace

nlohmann::json runDelaySweep(const DelaySweepSpec& spec, const std::string& out_dir,
                             bool progress) {
  if (spec.delays_s.empty() || spec.feedback_hz.empty() || spec.loss.empty()) {
    throw config::ConfigError("sweep: every axis (delays, feedback, loss) needs a value");
  }
  const std::filesystem::path dir(out_dir);
  std::filesystem::create_directories(dir);
  std::ofstream runs_csv(dir / "sweep.csv");
  runs_csv << "delay_s,feedback_hz,loss,stable,energy_growth_ratio,tracking_rms_m,final_error_m,"
              "max_device_force_n,force_feedback_rms_n,max_contact_force_n,contact_episodes,limit_"
              "violations\n";

  // Wide table for the figure: one row per delay, a column per (metric, feedback, loss).
  std::vector<std::string> header{"delay_s"};
  for (double fb : spec.feedback_hz) {
    for (double l : spec.loss) {
      header.push_back("ratio_" + comboName(fb, l));
      header.push_back("tracking_mm_" + comboName(fb, l));
    }
  }
  std::vector<std::vector<double>> wide;

  nlohmann::json out;
  out["runs"] = nlohmann::json::array();
  bool all_stable = true;
  for (double d : spec.delays_s) {
    std::vector<double> row{d};
    for (double fb : spec.feedback_hz) {
      for (double l : spec.loss) {
        std::vector<std::string> o = spec.overrides;
        o.push_back("link.delay_s=" + num(d));
        o.push_back("link.feedback_hz=" + num(fb));
        o.push_back("link.loss=" + num(l));
        const std::string tag = "d" + num(1e3 * d) + "_f" + num(fb) + "_l" + num(100.0 * l);
        const nlohmann::json s =
            runScenario(spec.scenario, o, {.out_dir = (dir / tag).string(), .progress = false});
        const bool stable = s.value("stable", false);
        all_stable = all_stable && stable;
        runs_csv << num(d) << ',' << num(fb) << ',' << num(l) << ',' << (stable ? 1 : 0) << ','
                 << num(s["energy_growth_ratio"]) << ',' << num(s["tracking_rms_m"]) << ','
                 << num(s["final_error_m"]) << ',' << num(s["max_device_force_n"]) << ','
                 << num(s["force_feedback_rms_n"]) << ',' << num(s["max_contact_force_n"]) << ','
                 << s["contact_episodes"].get<int>() << ',' << s["limit_violations"].get<int>()
                 << '\n';
        row.push_back(s["energy_growth_ratio"]);
        row.push_back(1e3 * s["tracking_rms_m"].get<double>());
        out["runs"].push_back({{"delay_s", d},
                               {"feedback_hz", fb},
                               {"loss", l},
                               {"dir", tag},
                               {"stable", stable},
                               {"energy_growth_ratio", s["energy_growth_ratio"]},
                               {"tracking_rms_m", s["tracking_rms_m"]},
                               {"max_device_force_n", s["max_device_force_n"]},
                               {"max_contact_force_n", s["max_contact_force_n"]},
                               {"contact_episodes", s["contact_episodes"]}});
        if (progress) {
          std::fprintf(stderr,
                       "[sweep] delay %5.3f s  feedback %6g Hz  loss %4.2f: %s ratio %.3g\n", d, fb,
                       l, stable ? "stable  " : "UNSTABLE", s["energy_growth_ratio"].get<double>());
        }
      }
    }
    wide.push_back(std::move(row));
  }

  const std::string wide_path = (dir / "sweep_by_delay.csv").string();
  {
    std::ofstream w(wide_path);
    for (std::size_t i = 0; i < header.size(); ++i) w << (i ? "," : "") << header[i];
    w << '\n';
    for (const auto& r : wide) {
      for (std::size_t i = 0; i < r.size(); ++i) w << (i ? "," : "") << num(r[i]);
      w << '\n';
    }
  }
  PlotSpec p;
  p.title = "fictel sweep delay (" + spec.scenario + ")";
  p.x_column = "delay_s";
  p.x_label = "one-way delay [s]";
  PlotPanel ratio{"energy growth ratio (≤ 1 stable)", {}}, track{"tracking RMS [mm]", {}};
  for (double fb : spec.feedback_hz) {
    for (double l : spec.loss) {
      const std::string label = num(fb) + " Hz, loss " + num(l);
      ratio.series.push_back({"ratio_" + comboName(fb, l), label});
      track.series.push_back({"tracking_mm_" + comboName(fb, l), label});
    }
  }
  p.panels = {ratio, track};
  const std::string err = plotCsv(wide_path, header, (dir / "sweep.png").string(), p);
  out["all_stable"] = all_stable;
  out["plot"] = err.empty() ? "sweep.png" : "";
  if (!err.empty()) out["plot_error"] = err;
  std::ofstream(dir / "sweep.json") << out.dump(2) << '\n';
  return out;
}

}  // namespace fictel::scenarios
