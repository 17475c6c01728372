// The figures: scripts/plots run with Debian's Python and matplotlib.
//
// foothold computes every number in C++ and writes it to CSV/JSON; the PNG
// figures are drawn by the Python script scripts/plots from those files.
// The experiments find the script (an explicit path, else the environment
// variable FOOTHOLD_PLOTS, else scripts/plots in the source tree foothold
// was built from) and the interpreter (FOOTHOLD_PYTHON, else
// /usr/bin/python3), check once that matplotlib imports, and run one
// subcommand per figure. A missing interpreter, script or matplotlib is
// reported in words and the numbers are written all the same.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace foothold {

/// The interpreter and the script.
struct PlotTool {
  std::filesystem::path python = "/usr/bin/python3";
  std::filesystem::path script;
};

/// Where the figures come from, or why they cannot be drawn.
struct PlotToolStatus {
  std::optional<PlotTool> tool;  ///< set when the script, python and matplotlib work
  std::string problem;           ///< otherwise: what is missing, in words
};

/// Locates and checks the tool (see the header comment); `script` overrides
/// the search. Runs the interpreter once to import matplotlib.
[[nodiscard]] PlotToolStatus findPlotTool(const std::optional<std::filesystem::path>& script = {});

/// Runs `python script args…`; returns an empty string on success, else
/// the exit status and the last lines of the script's error output.
[[nodiscard]] std::string runPlot(const PlotTool& tool, const std::vector<std::string>& args);

}  // namespace foothold
