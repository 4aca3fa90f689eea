#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fictel/scenarios/plot.h>

namespace fictel::scenarios {
namespace {

int columnNumber(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin()) + 1;  // gnuplot: 1-based
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

// A file name as a gnuplot string: single-quoted strings are literal except '' for one quote, so
// any path (quotes, backslashes, $, spaces) reaches gnuplot unchanged.
std::string gnuplotPath(const std::string& path) {
  std::string out = "'";
  for (char c : path) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

// Tic labels are format strings to gnuplot: a literal '%' must be doubled.
std::string ticLabel(const std::string& s) {
  std::string out;
  for (char c : escape(s)) {
    out += c;
    if (c == '%') out += '%';
  }
  return out;
}

std::string scriptPathFor(const std::string& png_path) {
  std::string script_path = png_path;
  if (script_path.size() > 4 && script_path.substr(script_path.size() - 4) == ".png") {
    script_path.resize(script_path.size() - 4);
  }
  return script_path + ".gp";
}

// No shell: gnuplot is started with its argument vector (a path is never parsed as a command),
// its stderr into <script>.log, which is removed on success.
std::string runGnuplot(const std::string& script_path) {
  const std::string log_path = script_path + ".log";
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::string program = "gnuplot", script = script_path;
  char* argv[] = {program.data(), script.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &files, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&files);
  if (rc == ENOENT) {
    std::remove(log_path.c_str());
    return "gnuplot is not installed (scripts/setup.sh installs gnuplot-nox); script left at " +
           script_path;
  }
  if (rc != 0) return std::string("cannot start gnuplot: ") + std::strerror(rc);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return std::string("waiting for gnuplot: ") + std::strerror(errno);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return "gnuplot failed, see " + log_path;
  std::remove(log_path.c_str());
  return {};
}

}  // namespace

std::string plotCsv(const std::string& csv_path, const std::vector<std::string>& header,
                    const std::string& png_path, const PlotSpec& spec) {
  if (spec.panels.empty()) return "plot has no panels";
  const int xcol = columnNumber(header, spec.x_column);
  if (xcol < 0) return "plot: no column '" + spec.x_column + "'";
  const std::string script_path = scriptPathFor(png_path);
  std::ofstream gp(script_path);
  if (!gp) return "cannot write '" + script_path + "'";
  const int height = 260 * static_cast<int>(spec.panels.size()) + 60;
  gp << "set terminal pngcairo size 1100," << height << " font 'Sans,10'\n";
  gp << "set termoption noenhanced\n";  // names with '_' stay literal
  gp << "set output " << gnuplotPath(png_path) << "\n";
  gp << "set datafile separator ','\n";
  gp << "set grid\nset key outside right top\n";
  gp << "set multiplot layout " << spec.panels.size() << ",1 title \"" << escape(spec.title)
     << "\"\n";
  for (std::size_t p = 0; p < spec.panels.size(); ++p) {
    const PlotPanel& panel = spec.panels[p];
    gp << "set ylabel \"" << escape(panel.ylabel) << "\"\n";
    gp << (p + 1 == spec.panels.size() ? "set xlabel \"" + escape(spec.x_label) + "\"\n"
                                       : "unset xlabel\n");
    gp << "plot ";
    for (std::size_t s = 0; s < panel.series.size(); ++s) {
      const int col = columnNumber(header, panel.series[s].column);
      if (col < 0) return "plot: no column '" + panel.series[s].column + "'";
      gp << (s ? ", " : "") << gnuplotPath(csv_path) << " every ::1 using " << xcol << ":" << col
         << " with lines lw 1.5 title \"" << escape(panel.series[s].title) << "\"";
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  gp.close();
  return runGnuplot(script_path);
}

std::string plotHeatMaps(const std::string& png_path, const HeatMapSpec& spec) {
  if (spec.maps.empty()) return "heat map has no maps";
  for (const HeatMap& m : spec.maps) {
    if (m.rows.empty() || m.cols.empty() || m.values.size() != m.rows.size() * m.cols.size()) {
      return "heat map '" + m.title + "': values do not match its rows and columns";
    }
  }
  const std::string script_path = scriptPathFor(png_path);
  std::ofstream gp(script_path);
  if (!gp) return "cannot write '" + script_path + "'";
  const std::size_t layout_rows = (spec.maps.size() + 1) / 2;
  gp << "set terminal pngcairo size 1200," << 300 * layout_rows + 60 << " font 'Sans,9'\n";
  gp << "set termoption noenhanced\n";
  gp << "set output " << gnuplotPath(png_path) << "\n";
  gp << "set cbrange [" << spec.lo << ":" << spec.hi << "]\n";
  gp << "set palette defined (0 '#b2182b', 0.5 '#fddbc7', 1 '#2166ac')\n";
  gp << "set multiplot layout " << layout_rows << ",2 title \"" << escape(spec.title) << "\"\n";
  for (std::size_t i = 0; i < spec.maps.size(); ++i) {
    const HeatMap& m = spec.maps[i];
    const std::vector<double>& text =
        i < spec.labels.size() && spec.labels[i].size() == m.values.size() ? spec.labels[i]
                                                                           : m.values;
    gp << "$M" << i << " << EOD\n";
    for (std::size_t r = 0; r < m.rows.size(); ++r) {
      for (std::size_t c = 0; c < m.cols.size(); ++c) {
        gp << (c ? " " : "") << m.values[r * m.cols.size() + c];
      }
      gp << "\n";
    }
    gp << "EOD\n$L" << i << " << EOD\n";
    for (std::size_t r = 0; r < m.rows.size(); ++r) {
      for (std::size_t c = 0; c < m.cols.size(); ++c) {
        gp << (c ? " " : "") << text[r * m.cols.size() + c];
      }
      gp << "\n";
    }
    gp << "EOD\n";
    gp << "set title \"" << escape(m.title) << "\"\nset xlabel \"" << escape(spec.x_label)
       << "\"\nset ylabel \"" << escape(spec.y_label) << "\"\n";
    gp << "set xtics (";
    for (std::size_t c = 0; c < m.cols.size(); ++c) {
      gp << (c ? ", " : "") << "\"" << ticLabel(m.cols[c]) << "\" " << c;
    }
    gp << ")\nset ytics (";
    for (std::size_t r = 0; r < m.rows.size(); ++r) {
      gp << (r ? ", " : "") << "\"" << ticLabel(m.rows[r]) << "\" " << r;
    }
    gp << ")\n";
    gp << "set xrange [-0.5:" << m.cols.size() - 0.5
       << "]\nset yrange [-0.5:" << m.rows.size() - 0.5 << "]\n";
    gp << "plot $M" << i << " matrix with image notitle, $L" << i << " matrix using 1:2:(sprintf('"
       << spec.cell_format << "', $3)) with labels notitle\n";
  }
  gp << "unset multiplot\n";
  gp.close();
  return runGnuplot(script_path);
}

std::string plotPaths(const std::string& png_path, const PathPlotSpec& spec) {
  if (!(spec.x_hi > spec.x_lo) || !(spec.y_hi > spec.y_lo)) return "path plot: empty view";
  const std::string script_path = scriptPathFor(png_path);
  std::ofstream gp(script_path);
  if (!gp) return "cannot write '" + script_path + "'";
  gp << "set terminal pngcairo size 900,900 font 'Sans,10'\n";
  gp << "set termoption noenhanced\n";
  gp << "set output " << gnuplotPath(png_path) << "\n";
  gp << "set title \"" << escape(spec.title) << "\"\nset xlabel \"" << escape(spec.x_label)
     << "\"\nset ylabel \"" << escape(spec.y_label) << "\"\n";
  gp << "set size ratio -1\nset grid\nunset key\n";
  gp << "set xrange [" << spec.x_lo << ":" << spec.x_hi << "]\nset yrange [" << spec.y_lo << ":"
     << spec.y_hi << "]\n";
  gp << "set object 1 rect from " << spec.x_lo << "," << spec.y_lo << " to " << spec.x_hi << ","
     << spec.y_hi << " fc rgb '#f3d8cc' fs solid 0.6 behind\n";
  for (std::size_t i = 0; i < spec.paths.size(); ++i) {
    gp << "$P" << i << " << EOD\n";
    for (const auto& [x, y] : spec.paths[i]) gp << x << " " << y << "\n";
    gp << "EOD\n";
    if (i < spec.labels.size() && !spec.paths[i].empty()) {
      gp << "set label " << i + 2 << " \"" << escape(spec.labels[i]) << "\" at "
         << spec.paths[i].front().first << "," << spec.paths[i].front().second
         << " offset -1.2,0.4 font 'Sans,8'\n";
    }
  }
  if (spec.paths.empty()) {
    gp << "plot NaN notitle\n";
  } else {
    gp << "plot ";
    for (std::size_t i = 0; i < spec.paths.size(); ++i) {
      gp << (i ? ", " : "") << "$P" << i << " with lines lw 1.5 lc rgb '#7a1f1f'";
    }
    gp << "\n";
  }
  gp.close();
  return runGnuplot(script_path);
}

}  // namespace fictel::scenarios
