// Shared rules of OMPL's benchmark log and of ompl_benchmark_statistics' reading of it.
#include "ompl_format.h"

#include <mbm/error.h>

#include <algorithm>
#include <cctype>
#include <locale>
#include <numeric>
#include <sstream>

namespace mbm::ompl_format {

namespace {

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::string word;
  for (char c : text) {
    if (isSpace(c)) {
      if (!word.empty()) out.push_back(std::move(word));
      word.clear();
    } else {
      word += c;
    }
  }
  if (!word.empty()) out.push_back(std::move(word));
  return out;
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}

// A type is one word (the parser takes the last word of "name TYPE" as the type and puts it
// into SQL unquoted); OMPL's are REAL, INTEGER, BOOLEAN, ENUM and TEXT.
void checkType(const std::string& name, const std::string& type) {
  MBM_ASSERT(!type.empty());
  MBM_ASSERT(std::all_of(type.begin(), type.end(),
                         [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }));
  MBM_ASSERT(!words(name).empty());
}

}  // namespace

std::string formatNumber(double x) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << x;
  return out.str();
}

std::string oneWord(const std::string& text) { return join(words(text), "_"); }

std::string singleSpaced(const std::string& text) { return join(words(text), " "); }

std::string oneLine(const std::string& text) {
  std::string out = text;
  std::replace(out.begin(), out.end(), '\n', ' ');
  std::replace(out.begin(), out.end(), '\r', ' ');
  return out;
}

std::string logVersionWord(const std::string& version) {
  std::string v = version;
  const std::string prefix = "OMPL ";
  if (v.compare(0, prefix.size(), prefix) == 0) v = v.substr(prefix.size());
  return oneWord(v);
}

std::string databaseVersion(const std::string& version) {
  // ompl_benchmark_statistics: library = first word when the second is "version", else
  // "OMPL"; version = last word of the line (so "OMPL version " alone gives "OMPL version").
  const std::vector<std::string> w = words("OMPL version " + logVersionWord(version));
  return w[0] + " " + w.back();
}

std::string logBlock(const std::string& text) {
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    out += (line.compare(0, 4, "|>>>") == 0 ? " " : "") + line + "\n";
    start = end + 1;
  }
  return out;
}

std::string propertyKey(const std::string& name, const std::string& type) {
  return name + " " + type;
}

std::vector<std::size_t> sortedUnique(const std::vector<std::string>& keys) {
  std::vector<std::size_t> order(keys.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  order.erase(std::unique(order.begin(), order.end(),
                          [&](std::size_t a, std::size_t b) { return keys[a] == keys[b]; }),
              order.end());
  return order;
}

std::vector<std::size_t> loggedParameters(const ExperimentRecord& experiment) {
  std::vector<std::string> keys;
  for (const Property& p : experiment.parameters) {
    checkType(p.name, p.type);
    keys.push_back(propertyKey(p.name, p.type));
  }
  std::vector<std::size_t> out;
  for (std::size_t i : sortedUnique(keys))
    if (!words(oneLine(experiment.parameters[i].value)).empty()) out.push_back(i);
  return out;
}

std::vector<std::pair<std::string, std::string>> sortedSettings(const PlannerRecord& planner) {
  std::vector<std::string> keys;
  for (const auto& s : planner.settings) keys.push_back(s.first);
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t i : sortedUnique(keys)) out.push_back(planner.settings[i]);
  return out;
}

std::vector<PropertyColumn> runPropertyColumns(const PlannerRecord& planner) {
  std::vector<std::string> keys;
  std::vector<PropertyColumn> all;
  for (const RunRecord& run : planner.runs)
    for (const Property& p : run.properties) {
      checkType(p.name, p.type);
      keys.push_back(propertyKey(p.name, p.type));
      all.push_back({p.name, p.type});
    }
  std::vector<PropertyColumn> out;
  for (std::size_t i : sortedUnique(keys)) out.push_back(all[i]);
  return out;
}

std::vector<std::pair<PropertyColumn, std::size_t>> progressColumns(const PlannerRecord& planner) {
  std::vector<std::string> keys;
  for (const auto& [name, type] : planner.progress_properties) {
    checkType(name, type);
    keys.push_back(propertyKey(name, type));
  }
  std::vector<std::pair<PropertyColumn, std::size_t>> out;
  for (std::size_t i : sortedUnique(keys))
    out.push_back(
        {{planner.progress_properties[i].first, planner.progress_properties[i].second}, i});
  return out;
}

std::string settingsText(const PlannerRecord& planner) {
  std::string out;
  for (const auto& [name, value] : sortedSettings(planner))
    out += oneLine(name) + " = " + oneLine(value) + "\n;";
  return out;
}

std::string runColumnName(const std::string& name) { return join(words(name), "_"); }

std::string parameterColumnName(const std::string& name) {
  std::string out;
  for (char c : name)
    if (c != ' ') out += c == '-' ? '_' : c;
  return out;
}

bool isNullValue(const std::string& value) {
  std::string v;
  for (char c : value) v += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!v.empty() && (v[0] == '-' || v[0] == '+')) v = v.substr(1);
  return v.empty() || v == "nan" || v == "inf" || v == "infinity";
}

}  // namespace mbm::ompl_format
