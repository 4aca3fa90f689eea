#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include <fictel/config/config.h>
#include <fictel/scenarios/delay_sweep.h>
#include <fictel/scenarios/feedback_peers.h>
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
                                    "tracking_rms_undelayed_m", "force_tracking_rms_n",
                                    "force_tracking_rel",       "final_error_m",
                                    "max_device_force_n",       "force_feedback_rms_n",
                                    "max_contact_force_n",      "max_contact_force_after_impact_n",
                                    "contact_episodes",         "holds",
                                    "bounces_during_hold",      "oscillation_index",
                                    "hold_min_within_band",     "steady_force_error_n",
                                    "steady_force_error_rel",   "still_speed_rms_m_s",
                                    "limit_violations"};

std::string csvHeader() {
  std::string h = "method,k_h,delay_s,feedback_hz,loss,verdict,stable";
  for (const char* m : kMetrics) h += std::string(",") + m;
  return h;
}

// The grid values of a row, as csvRow writes them (the method only when the grid names one).
std::string pointKey(const std::string& method, const std::string& k_h, const std::string& delay,
                     const std::string& feedback, const std::string& loss) {
  return method + ',' + k_h + ',' + delay + ',' + feedback + ',' + loss;
}

std::string pointKey(const GridPoint& g, const std::string& method) {
  return pointKey(method, g.k_h >= 0.0 ? num(g.k_h) : "grasp", num(g.delay_s), num(g.feedback_hz),
                  num(g.loss));
}

// The peer the grid names (a peer may be more than a feedback method: "linear", "nlpd"), else
// the method the scenario ran with.
std::string methodName(const GridPoint& g, const nlohmann::json& s) {
  return g.method.empty() ? s.value("feedback_method", std::string()) : g.method;
}

std::string csvRow(const GridPoint& g, const nlohmann::json& s) {
  std::string row = pointKey(g, methodName(g, s)) + ',' + s.value("verdict", std::string("?")) +
                    ',' + (s.value("stable", false) ? "1" : "0");
  for (const char* m : kMetrics) row += ',' + num(get(s, m));
  return row;
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  return cells;
}

// The points an interrupted sweep finished: the rows of its sweep.csv. A torn last line (no
// newline: a kill while appending) is cut off the file. A finished point's summary is its run's
// summary.json, or, if that is gone, the row's values.
void readFinishedPoints(const std::string& path, const std::string& header,
                        const std::vector<GridPoint>& grid, const std::filesystem::path& dir,
                        std::vector<nlohmann::json>& summaries, std::vector<bool>& done) {
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  const std::size_t complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  if (complete < text.size()) {
    text.resize(complete);
    std::filesystem::resize_file(path, complete);
  }
  std::stringstream lines(text);
  std::string line;
  if (!std::getline(lines, line) || line != header) {
    throw OutputDirError("sweep --resume: '" + path +
                         "' is not a sweep.csv of this version (other columns); use another --out, "
                         "or --force to start over");
  }
  const std::vector<std::string> header_cells = splitCsv(header);
  while (std::getline(lines, line)) {
    const std::vector<std::string> cells = splitCsv(line);
    if (cells.size() != header_cells.size()) continue;
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const GridPoint& g = grid[i];
      // Without a method axis the row's method is the scenario's, whichever it is.
      if (done[i] || pointKey(g, g.method.empty() ? cells[0] : g.method) !=
                         pointKey(cells[0], cells[1], cells[2], cells[3], cells[4])) {
        continue;
      }
      nlohmann::json s;
      std::ifstream in(dir / g.tag() / "summary.json");
      if (in) s = nlohmann::json::parse(in, nullptr, false);
      if (!s.is_object() || s.value("interrupted", false)) {
        s = nlohmann::json{
            {"feedback_method", cells[0]}, {"verdict", cells[5]}, {"stable", cells[6] == "1"}};
        for (std::size_t m = 0; m < std::size(kMetrics); ++m) {
          s[kMetrics[m]] = std::strtod(cells[7 + m].c_str(), nullptr);
        }
      }
      summaries[i] = s;
      done[i] = true;
      break;
    }
  }
}

}  // namespace

nlohmann::json runDelaySweep(const DelaySweepSpec& spec, const std::string& out_dir,
                             bool progress) {
  if (spec.delays_s.empty() || spec.feedback_hz.empty() || spec.loss.empty()) {
    throw config::ConfigError("sweep: every axis (delays, feedback, loss) needs a value");
  }
  for (double k : spec.k_h) {
    if (!(k >= 0.0 && k <= 1.0)) throw config::ConfigError("sweep: every K_H must be in [0, 1]");
  }
  // The grid's link values against the resource limits, before any run (docs/logs.md).
  for (double d : spec.delays_s) {
    if (!(d >= 0.0 && d <= kMaxLinkDelay_s)) {
      throw config::ConfigError("sweep: --delays value " + num(d) + " is outside [0, " +
                                num(kMaxLinkDelay_s) + "] s (the longest one-way delay)");
    }
  }
  for (double f : spec.feedback_hz) {
    if (!(f >= kMinFeedbackRate_hz)) {
      throw config::ConfigError("sweep: --feedback value " + num(f) + " is below " +
                                num(kMinFeedbackRate_hz) + " Hz (the lowest feedback rate)");
    }
  }
  std::vector<GridPoint> grid;
  const std::vector<std::string> methods =
      spec.methods.empty() ? std::vector<std::string>{""} : spec.methods;
  const std::vector<double> khs = spec.k_h.empty() ? std::vector<double>{-1.0} : spec.k_h;
  for (const std::string& m : methods) {
    if (!m.empty()) feedbackPeerOverrides(m);  // an unknown method fails now, by name
    for (double k : khs) {
      for (double d : spec.delays_s) {
        for (double fb : spec.feedback_hz) {
          for (double l : spec.loss) grid.push_back({m, k, d, fb, l});
        }
      }
    }
  }
  const std::filesystem::path dir(out_dir);
  const std::filesystem::path csv_path = dir / "sweep.csv";
  // A bad scenario or value fails here, once, before any thread starts or anything is written.
  checkResourceLimits(loadScenarioConfig(spec.scenario, spec.overrides, spec.config_files));

  const std::string csv_header = csvHeader();
  const nlohmann::json spec_json{{"scenario", spec.scenario},
                                 {"overrides", spec.overrides},
                                 {"config_files", spec.config_files}};
  std::vector<nlohmann::json> summaries(grid.size());
  std::vector<bool> done(grid.size(), false);
  const bool resuming = spec.resume && std::filesystem::exists(csv_path);
  if (resuming) {
    const std::filesystem::path spec_path = dir / "sweep_spec.json";
    if (std::filesystem::exists(spec_path)) {
      std::ifstream in(spec_path);
      const nlohmann::json old = nlohmann::json::parse(in, nullptr, false);
      if (old != spec_json) {
        throw OutputDirError("sweep --resume: '" + out_dir +
                             "' holds a sweep of another scenario or other --set/--config "
                             "values; use another --out, or --force to start over");
      }
    }
    readFinishedPoints(csv_path.string(), csv_header, grid, dir, summaries, done);
  } else {
    prepareOutDir(out_dir, spec.force ? OutDirPolicy::kClear : OutDirPolicy::kRefuse);
    writeFileAtomically((dir / "sweep_spec.json").string(), spec_json.dump(2) + "\n");
    writeFileAtomically(csv_path.string(), csv_header + "\n");
  }
  // Rows are appended as runs finish, each with one write, so an interrupted sweep keeps every
  // finished point (and at worst a torn last line, which --resume drops).
  std::unique_ptr<FILE, int (*)(FILE*)> csv(std::fopen(csv_path.string().c_str(), "ab"),
                                            &std::fclose);
  if (!csv) throw std::runtime_error("cannot write '" + csv_path.string() + "'");
  std::setvbuf(csv.get(), nullptr, _IONBF, 0);

  std::vector<std::string> errors(grid.size());
  std::atomic<std::size_t> next{0};
  std::mutex print;
  std::size_t finished = static_cast<std::size_t>(std::count(done.begin(), done.end(), true));
  const std::size_t resumed = finished;
  const auto worker = [&] {
    for (std::size_t i = next++; i < grid.size(); i = next++) {
      if (done[i]) continue;
      if (stopRequested()) return;
      const GridPoint& g = grid[i];
      std::vector<std::string> o = spec.overrides;
      if (!g.method.empty()) {
        for (std::string& peer : feedbackPeerOverrides(g.method)) o.push_back(std::move(peer));
      }
      if (g.k_h >= 0.0) {
        o.push_back("master.feedback.k_h.from_grasp=false");
        o.push_back("master.feedback.k_h.fixed=" + num(g.k_h));
      }
      o.push_back("link.delay_s=" + num(g.delay_s));
      o.push_back("link.feedback_hz=" + num(g.feedback_hz));
      o.push_back("link.loss=" + num(g.loss));
      nlohmann::json summary;
      try {
        // The point's own directory: cleared if an interrupted sweep left a partial run there.
        summary = runScenario(spec.scenario, o,
                              {.out_dir = (dir / g.tag()).string(),
                               .progress = false,
                               .out_dir_policy = OutDirPolicy::kClear,
                               .plot = spec.run_plots,
                               .log_every = spec.run_log_every,
                               .snapshots = spec.run_snapshots},
                              spec.config_files);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
      // A run that threw has no summary (null): its error is reported after the pool joins.
      const bool interrupted = summary.is_object() && summary.value("interrupted", false);
      const std::lock_guard<std::mutex> lock(print);
      if (errors[i].empty() && !interrupted) {
        summaries[i] = summary;
        done[i] = true;
        ++finished;
        const std::string row = csvRow(g, summary) + "\n";
        if (std::fwrite(row.data(), 1, row.size(), csv.get()) != row.size()) {
          errors[i] = "cannot append to '" + csv_path.string() + "'";
        }
      }
      if (progress) {
        std::fprintf(stderr, "[sweep %zu/%zu] %s: %s\n", finished, grid.size(), g.tag().c_str(),
                     !errors[i].empty() ? errors[i].c_str()
                     : interrupted      ? "interrupted"
                                        : summary.value("verdict", std::string("?")).c_str());
      }
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const auto jobs = static_cast<std::size_t>(spec.jobs > 0 ? spec.jobs : static_cast<int>(cores));
  std::vector<std::thread> pool;
  for (std::size_t j = 0; j < std::min(jobs, grid.size()); ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  csv.reset();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!errors[i].empty())
      throw config::ConfigError("sweep run " + grid[i].tag() + ": " + errors[i]);
  }
  nlohmann::json out;
  if (finished < grid.size()) {  // stopped by a signal: the finished points are in sweep.csv
    out["interrupted"] = true;
    out["points_done"] = finished;
    out["points_resumed"] = resumed;
    out["points"] = grid.size();
    out["all_stable"] = false;
    return out;
  }

  // Every point done: sweep.csv in grid order (atomically), as a sweep run in one go writes it.
  std::string table = csv_header + "\n";
  out["runs"] = nlohmann::json::array();
  out["points_resumed"] = resumed;
  bool all_stable = true;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const GridPoint& g = grid[i];
    const nlohmann::json& s = summaries[i];
    const bool stable = s.value("stable", false);
    all_stable = all_stable && stable;
    table += csvRow(g, s) + "\n";
    nlohmann::json r{{"method", methodName(g, s)},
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
  writeFileAtomically(csv_path.string(), table);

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
  writeFileAtomically((dir / "sweep.json").string(), out.dump(2) + "\n");
  return out;
}

}  // namespace fictel::scenarios
