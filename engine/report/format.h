// Internal: number formats and names shared by the report's pages (report.cpp, profile.cpp).
#pragma once

#include "gnuplot.h"
#include "html.h"

#include <mbm/report.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace mbm::report_detail {

/// Seconds as "1.23 ms", "45.6 µs", "2.1 s"; "–" for NaN.
inline std::string fmtTime(double s) {
  if (std::isnan(s)) return "–";
  char buf[64];
  if (s >= 1.0)
    std::snprintf(buf, sizeof buf, "%.3g s", s);
  else if (s >= 1e-3)
    std::snprintf(buf, sizeof buf, "%.3g ms", s * 1e3);
  else
    std::snprintf(buf, sizeof buf, "%.3g µs", s * 1e6);
  return buf;
}

inline std::string fmt(double v, const char* f = "%.3g") {
  if (std::isnan(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

inline std::string fmtP(double p) {
  if (std::isnan(p)) return "–";
  if (p < 1e-4) return "< 0.0001";
  return fmt(p, "%.4f");
}

inline std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out;
}

/// The profile's section of a page (a table, plots appended to `plots`; with a reference, each
/// measure against it), and its CSV.
/// `stem` names its plots (stem-clearance, ...).
std::string profileSection(const DatasetProfile& profile, const DatasetProfile* reference, const std::string& stem,
                           std::vector<Plot>& plots, const Html& html);
std::string profileCsv(const DatasetProfile& profile);

}  // namespace mbm::report_detail
