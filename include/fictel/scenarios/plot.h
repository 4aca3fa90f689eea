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

}  // namespace fictel::scenarios
