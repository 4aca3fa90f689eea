// Figures like the paper's: stacked panels of logged signals over time, rendered by gnuplot
// (pngcairo) from a run's CSV. The gnuplot script is kept beside the PNG so a figure can be
// redrawn.
#pragma once

#include <string>
#include <vector>

namespace fictel::scenarios {

struct PlotSeries {
  std::string column;  ///< CSV column name
  std::string title;   ///< legend entry
};

struct PlotPanel {
  std::string ylabel;
  std::vector<PlotSeries> series;
};

struct PlotSpec {
  std::string title;
  std::string x_column = "time";
  std::string x_label = "time [s]";
  std::vector<PlotPanel> panels;
};

/// Writes `<png_path minus .png>.gp` and runs gnuplot on it. Returns an empty string on success,
/// otherwise why no PNG was made (gnuplot missing, unknown column, gnuplot error).
std::string plotCsv(const std::string& csv_path, const std::vector<std::string>& header,
                    const std::string& png_path, const PlotSpec& spec);

/// One heat map: values[r * cols.size() + c] for row r, column c.
struct HeatMap {
  std::string title;
  std::vector<std::string> rows, cols;
  std::vector<double> values;
};

struct HeatMapSpec {
  std::string title;
  std::string x_label, y_label;
  double lo = 0.0, hi = 1.0;         ///< colour range
  const char* cell_format = "%.0f";  ///< gnuplot sprintf format of the number printed in a cell
  std::vector<HeatMap> maps;         ///< laid out two per row
  /// Optional: per map, the numbers printed in the cells (default: the values that set the colour).
  std::vector<std::vector<double>> labels;
};

/// Writes `<png_path minus .png>.gp` (the data inline) and runs gnuplot on it; "" on success.
std::string plotHeatMaps(const std::string& png_path, const HeatMapSpec& spec);

/// Polylines in a plane seen from above (e.g. incisions on a pad), equal axes, each labelled at
/// its start.
struct PathPlotSpec {
  std::string title;
  std::string x_label, y_label;
  double x_lo = 0.0, x_hi = 1.0, y_lo = 0.0, y_hi = 1.0;  ///< the view (and outline) [units]
  std::vector<std::vector<std::pair<double, double>>> paths;
  std::vector<std::string> labels;  ///< per path (optional)
};

/// Writes `<png_path minus .png>.gp` (the data inline) and runs gnuplot on it; "" on success.
std::string plotPaths(const std::string& png_path, const PathPlotSpec& spec);

}  // namespace fictel::scenarios
