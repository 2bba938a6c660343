// Plots of CSV columns as PNG, drawn by gnuplot (pngcairo): the figure's data stays in the CSV,
// a small script is written next to the PNG (so a user can re-run or edit it), and gnuplot is
// run on it. A figure is a column of panels sharing the x axis, each with one or more series.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "formats/result.h"

namespace fvss::report {

struct Series {
  std::string column;  // CSV column name
  std::string label;   // legend
};

struct Panel {
  std::string y_label;
  std::vector<Series> series;
};

struct Figure {
  std::string title;
  std::string x_column;
  std::string x_label;
  std::vector<Panel> panels;
  int width = 1000, height = 900;  // pixels
};

// The gnuplot script drawing `figure` from `csv` into `png` (both paths quoted in it).
std::string gnuplot_script(const Figure& figure, const std::filesystem::path& csv, const std::filesystem::path& png);

// Writes PNG.gp next to `png` and runs gnuplot on it; the PNG appears only when gnuplot succeeded.
// Column names must exist in the CSV's header (checked, so a typo is an error, not a blank plot).
Status plot_png(const Figure& figure, const std::filesystem::path& csv, const std::filesystem::path& png);

// Any figure: `script(output)` is a gnuplot script writing its PNG to `output`. It is kept as
// PNG.gp naming `png`, and run writing a partial file renamed to `png` only when gnuplot succeeded.
Status plot_script_png(const std::function<std::string(const std::filesystem::path& output)>& script,
                       const std::filesystem::path& png);

}  // namespace fvss::report
