// Internal: the report's plots as gnuplot scripts, and drawing them with gnuplot.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace mbm::report_detail {

/// One plot: NAME.gp draws NAME.png (cairo) and NAME.svg from NAME.dat.
struct Plot {
  std::string name;    // file stem, unique in a report
  std::string title;
  std::string script;  // the whole gnuplot script
  std::string data;    // NAME.dat
  int width = 800, height = 480;
};

/// A value for a tab-separated data file (tabs, line breaks and double quotes replaced).
std::string tsvField(const std::string& s);

/// Bars with error bars: rows "index \t name \t value \t lo \t hi"; y from 0 to ymax (0: auto).
Plot bars(const std::string& name, const std::string& title, const std::string& ylabel, const std::string& rows,
          std::size_t n, double ymax);
/// Box plots, one per series: rows "name \t value"; `limit` > 0 draws a dashed line there.
Plot boxPlot(const std::string& name, const std::string& title, const std::string& ylabel, const std::string& rows,
             std::size_t n, bool log_y, double limit);
/// Clustered bars: a header row "category \t series...", then a row per category; NaN: none.
Plot clusteredBars(const std::string& name, const std::string& title, const std::string& ylabel,
                   const std::string& table, std::size_t nseries, bool log_y, int width, double ymin, double ymax);
/// Curves with error bars against a parameter: a header row "parameter \t (curve \t lo \t hi)...",
/// then a row per value.
Plot sweepPlot(const std::string& name, const std::string& title, const std::string& xlabel,
               const std::string& ylabel, const std::string& table, std::size_t ncurves, bool log_y);
/// Median and band over time: blocks "t \t median \t lo \t hi", one per name, separated by two
/// blank lines.
Plot progressPlot(const std::string& name, const std::string& title, const std::string& blocks,
                  const std::vector<std::string>& names);

/// Points: blocks "x \t y", one per name, separated by two blank lines.
Plot scatter(const std::string& name, const std::string& title, const std::string& xlabel, const std::string& ylabel,
             const std::string& blocks, const std::vector<std::string>& names, bool log_y);

/// Writes every plot's script and data and runs `gnuplot` on them (`jobs` processes at once; 0:
/// one per core, at most 4) in a temporary folder beside `dir`, then moves NAME.{gp,dat,png,svg}
/// into `dir` (created). Throws InputError when gnuplot is missing or fails (its message).
void drawPlots(const std::vector<Plot>& plots, const std::filesystem::path& dir, const std::string& gnuplot,
               int jobs);

}  // namespace mbm::report_detail
