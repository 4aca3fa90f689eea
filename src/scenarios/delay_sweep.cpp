#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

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

struct GridPoint {
  std::string method;  // "" = the scenario's
  double k_h = -1.0;   // < 0 = the scenario's
  double delay_s = 0.0, feedback_hz = 0.0, loss = 0.0;

  std::string group() const {  // method and gain: one line of the figure
    std::string s = method.empty() ? "scenario" : method;
    return k_h >= 0.0 ? s + "_kh" + num(k_h) : s;
  }
  std::string tag() const {
    std::string s = method.empty() ? "" : method + "_";
    if (k_h >= 0.0) s += "kh" + num(k_h) + "_";
    return s + "d" + num(1e3 * delay_s) + "_f" + num(feedback_hz) + "_l" + num(100.0 * loss);
  }
};

double get(const nlohmann::json& s, const char* key) {
  return s.contains(key) && s[key].is_number() ? s[key].get<double>() : 0.0;
}

// The per-run columns of sweep.csv, in order, read from each run's summary.
constexpr const char* kMetrics[] = {"energy_growth_ratio",      "tracking_rms_m",
                                    "tracking_rms_undelayed_m", "final_error_m",
                                    "max_device_force_n",       "force_feedback_rms_n",
                                    "max_contact_force_n",      "max_contact_force_after_impact_n",
                                    "contact_episodes",         "holds",
                                    "bounces_during_hold",      "oscillation_index",
                                    "hold_min_within_band",     "steady_force_error_n",
                                    "steady_force_error_rel",   "still_speed_rms_m_s",
                                    "limit_violations"};

}  // namespace

nlohmann::json runDelaySweep(const DelaySweepSpec& spec, const std::string& out_dir,
                             bool progress) {
  if (spec.delays_s.empty() || spec.feedback_hz.empty() || spec.loss.empty()) {
    throw config::ConfigError("sweep: every axis (delays, feedback, loss) needs a value");
  }
  for (double k : spec.k_h) {
    if (!(k >= 0.0 && k <= 1.0)) throw config::ConfigError("sweep: every K_H must be in [0, 1]");
  }
  std::vector<GridPoint> grid;
  const std::vector<std::string> methods =
      spec.methods.empty() ? std::vector<std::string>{""} : spec.methods;
  const std::vector<double> khs = spec.k_h.empty() ? std::vector<double>{-1.0} : spec.k_h;
  for (const std::string& m : methods) {
    for (double k : khs) {
      for (double d : spec.delays_s) {
        for (double fb : spec.feedback_hz) {
          for (double l : spec.loss) grid.push_back({m, k, d, fb, l});
        }
      }
    }
  }
  const std::filesystem::path dir(out_dir);
  std::filesystem::create_directories(dir);
  // A bad scenario or value fails here, once, before any thread starts.
  loadScenarioConfig(spec.scenario, spec.overrides, spec.config_files);

  std::vector<nlohmann::json> summaries(grid.size());
  std::vector<std::string> errors(grid.size());
  std::atomic<std::size_t> next{0};
  std::mutex print;
  const auto worker = [&] {
    for (std::size_t i = next++; i < grid.size(); i = next++) {
      const GridPoint& g = grid[i];
      std::vector<std::string> o = spec.overrides;
      if (!g.method.empty()) o.push_back("master.feedback.method=" + g.method);
      if (g.k_h >= 0.0) {
        o.push_back("master.feedback.k_h.from_grasp=false");
        o.push_back("master.feedback.k_h.fixed=" + num(g.k_h));
      }
      o.push_back("link.delay_s=" + num(g.delay_s));
      o.push_back("link.feedback_hz=" + num(g.feedback_hz));
      o.push_back("link.loss=" + num(g.loss));
      try {
        summaries[i] =
            runScenario(spec.scenario, o, {.out_dir = (dir / g.tag()).string(), .progress = false},
                        spec.config_files);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
      if (progress) {
        const std::lock_guard<std::mutex> lock(print);
        const nlohmann::json& s = summaries[i];
        std::fprintf(
            stderr, "[sweep %zu/%zu] %s: %s\n", i + 1, grid.size(), g.tag().c_str(),
            errors[i].empty() ? s.value("verdict", std::string("?")).c_str() : errors[i].c_str());
      }
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const auto jobs = static_cast<std::size_t>(spec.jobs > 0 ? spec.jobs : static_cast<int>(cores));
  std::vector<std::thread> pool;
  for (std::size_t j = 0; j < std::min(jobs, grid.size()); ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!errors[i].empty())
      throw config::ConfigError("sweep run " + grid[i].tag() + ": " + errors[i]);
  }

  std::ofstream runs_csv(dir / "sweep.csv");
  runs_csv << "method,k_h,delay_s,feedback_hz,loss,verdict,stable";
  for (const char* m : kMetrics) runs_csv << ',' << m;
  runs_csv << '\n';
  nlohmann::json out;
  out["runs"] = nlohmann::json::array();
  bool all_stable = true;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const GridPoint& g = grid[i];
    const nlohmann::json& s = summaries[i];
    const bool stable = s.value("stable", false);
    all_stable = all_stable && stable;
    const std::string method = s.value("feedback_method", g.method);
    runs_csv << method << ',' << (g.k_h >= 0.0 ? num(g.k_h) : "grasp") << ',' << num(g.delay_s)
             << ',' << num(g.feedback_hz) << ',' << num(g.loss) << ','
             << s.value("verdict", std::string("?")) << ',' << (stable ? 1 : 0);
    for (const char* m : kMetrics) runs_csv << ',' << num(get(s, m));
    runs_csv << '\n';
    nlohmann::json r{{"method", method},
                     {"k_h", g.k_h},
                     {"delay_s", g.delay_s},
                     {"feedback_hz", g.feedback_hz},
                     {"loss", g.loss},
                     {"dir", g.tag()},
                     {"verdict", s.value("verdict", std::string("?"))},
                     {"stable", stable}};
    for (const char* m : kMetrics) r[m] = get(s, m);
    out["runs"].push_back(r);
  }

  // Wide table for the figure: one row per delay; per (method, K_H) the share of stable runs and
  // the worst of each metric over the feedback rates and losses (a line per method and gain stays
  // readable; sweep.csv has every run).
  std::vector<std::string> groups;
  for (const GridPoint& g : grid) {
    if (std::find(groups.begin(), groups.end(), g.group()) == groups.end()) {
      groups.push_back(g.group());
    }
  }
  std::vector<std::string> header{"delay_s"};
  for (const std::string& c : groups) {
    for (const char* m :
         {"stable_share_", "worst_peak_n_", "worst_felt_error_pct_", "worst_tracking_mm_"}) {
      header.push_back(m + c);
    }
  }
  const std::string wide_path = (dir / "sweep_by_delay.csv").string();
  {
    std::ofstream w(wide_path);
    for (std::size_t i = 0; i < header.size(); ++i) w << (i ? "," : "") << header[i];
    w << '\n';
    for (double d : spec.delays_s) {
      w << num(d);
      for (const std::string& c : groups) {
        double stable = 0.0, n = 0.0, peak = 0.0, felt = 0.0, track = 0.0;
        for (std::size_t i = 0; i < grid.size(); ++i) {
          if (grid[i].delay_s != d || grid[i].group() != c) continue;
          const nlohmann::json& s = summaries[i];
          stable += s.value("stable", false) ? 1.0 : 0.0;
          n += 1.0;
          peak = std::max(peak, get(s, "max_contact_force_after_impact_n"));
          felt = std::max(felt, 100.0 * get(s, "steady_force_error_rel"));
          track = std::max(track, 1e3 * get(s, "tracking_rms_m"));
        }
        w << ',' << num(n > 0.0 ? stable / n : 0.0) << ',' << num(peak) << ',' << num(felt) << ','
          << num(track);
      }
      w << '\n';
    }
  }
  PlotSpec p;
  p.title = "fictel sweep delay (" + spec.scenario + "): worst case over feedback rates and losses";
  p.x_column = "delay_s";
  p.x_label = "one-way delay [s]";
  PlotPanel stable{"share of stable runs", {}}, peak{"contact force peak after impact [N]", {}},
      felt{"felt vs K_H|h_e| in holds [%]", {}}, track{"tracking RMS (delayed command) [mm]", {}};
  for (const std::string& c : groups) {
    stable.series.push_back({"stable_share_" + c, c});
    peak.series.push_back({"worst_peak_n_" + c, c});
    felt.series.push_back({"worst_felt_error_pct_" + c, c});
    track.series.push_back({"worst_tracking_mm_" + c, c});
  }
  p.panels = {stable, peak, felt, track};
  const std::string err = plotCsv(wide_path, header, (dir / "sweep.png").string(), p);
  // Per-cell heat maps, one map per (method, K_H), rows (feedback, loss), columns delay.
  const auto matrix = [&](const std::string& group, auto value) {
    HeatMap m;
    m.title = group;
    for (double d : spec.delays_s) m.cols.push_back(num(d));
    for (double fb : spec.feedback_hz) {
      for (double l : spec.loss) {
        m.rows.push_back(num(fb) + " Hz, " + num(100.0 * l) + " %");
        for (double d : spec.delays_s) {
          for (std::size_t i = 0; i < grid.size(); ++i) {
            const GridPoint& g = grid[i];
            if (g.group() == group && g.delay_s == d && g.feedback_hz == fb && g.loss == l) {
              m.values.push_back(value(summaries[i]));
            }
          }
        }
      }
    }
    return m;
  };
  const auto verdict_colour = [](const nlohmann::json& s) {
    const std::string v = s.value("verdict", std::string("?"));
    return v == "stable" ? 1.0 : v == "too short" ? 0.5 : 0.0;
  };
  const auto peak_force = [](const nlohmann::json& s) {
    return get(s, "max_contact_force_after_impact_n");
  };
  const auto felt_pct = [](const nlohmann::json& s) {
    return 100.0 * get(s, "steady_force_error_rel");
  };
  const auto felt_colour = [&](const nlohmann::json& s) {  // blue at ≤ 20 %, red at 100 %
    return std::clamp(1.0 - (felt_pct(s) - 20.0) / 80.0, 0.0, 1.0);
  };
  HeatMapSpec cells, felt_cells;
  cells.title = "fictel sweep " + spec.scenario +
                ": verdict per cell (blue stable, red not), number = peak contact force after the "
                "first impact [N]";
  felt_cells.title =
      "fictel sweep " + spec.scenario + ": felt vs K_H|h_e| in holds [%] (blue <= 20 %, red 100 %)";
  for (HeatMapSpec* h : {&cells, &felt_cells}) {
    h->x_label = "one-way delay [s]";
    h->y_label = "feedback, loss";
  }
  for (const std::string& group : groups) {
    cells.maps.push_back(matrix(group, verdict_colour));
    cells.labels.push_back(matrix(group, peak_force).values);
    felt_cells.maps.push_back(matrix(group, felt_colour));
    felt_cells.labels.push_back(matrix(group, felt_pct).values);
  }
  if (auto e = plotHeatMaps((dir / "cells_verdict.png").string(), cells); !e.empty()) {
    out["cells_plot_error"] = e;
  }
  if (auto e = plotHeatMaps((dir / "cells_felt_error.png").string(), felt_cells); !e.empty()) {
    out["felt_plot_error"] = e;
  }
  out["all_stable"] = all_stable;
  out["plot"] = err.empty() ? "sweep.png" : "";
  if (!err.empty()) out["plot_error"] = err;
  std::ofstream(dir / "sweep.json") << out.dump(2) << '\n';
  return out;
}

}  // namespace fictel::scenarios
