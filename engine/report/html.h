// Internal: the report's HTML page, self-contained (styles inline, plots embedded as SVG data).
#pragma once

#include "gnuplot.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace mbm::report_detail {

/// Text escaped for HTML.
std::string esc(const std::string& s);

class Html {
 public:
  void begin(const std::string& title);
  /// A section with a heading (listed in the contents) and its HTML body.
  void section(const std::string& heading, const std::string& id, const std::string& body);
  /// A figure of plot p (its image is filled in by finish(), once drawn) with links to its files.
  std::string plot(const Plot& p) const;
  /// The whole page: the plots' SVGs (read from `dir`) embedded.
  std::string finish(const std::vector<Plot>& plots, const std::filesystem::path& dir) const;

 private:
  std::string title_;
  std::vector<std::pair<std::string, std::string>> contents_;  // heading, id
  std::string body_;
};

}  // namespace mbm::report_detail
