#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>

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

}  // namespace

std::string plotCsv(const std::string& csv_path, const std::vector<std::string>& header,
                    const std::string& png_path, const PlotSpec& spec) {
  if (spec.panels.empty()) return "plot has no panels";
  const int xcol = columnNumber(header, spec.x_column);
  if (xcol < 0) return "plot: no column '" + spec.x_column + "'";
  std::string script_path = png_path;
  if (script_path.size() > 4 && script_path.substr(script_path.size() - 4) == ".png") {
    script_path.resize(script_path.size() - 4);
  }
  script_path += ".gp";

  std::ofstream gp(script_path);
  if (!gp) return "cannot write '" + script_path + "'";
  const int height = 260 * static_cast<int>(spec.panels.size()) + 60;
  gp << "set terminal pngcairo size 1100," << height << " font 'Sans,10'\n";
  gp << "set termoption noenhanced\n";  // names with '_' stay literal
  gp << "set output \"" << png_path << "\"\n";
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
      gp << (s ? ", " : "") << "\"" << csv_path << "\" every ::1 using " << xcol << ":" << col
         << " with lines lw 1.5 title \"" << escape(panel.series[s].title) << "\"";
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  gp.close();

  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    return "gnuplot is not installed (scripts/setup.sh installs gnuplot-nox); script left at " +
           script_path;
  }
  const std::string cmd = "gnuplot \"" + script_path + "\" 2> \"" + script_path + ".log\"";
  if (std::system(cmd.c_str()) != 0) return "gnuplot failed, see " + script_path + ".log";
  std::remove((script_path + ".log").c_str());
  return {};
}

}  // namespace fictel::scenarios
