// What the three writers share: how OMPL's log format and ompl_benchmark_statistics turn
// names and values into log text and database columns. Private to the benchmark component.
#pragma once

#include <mbm/benchmark_results.h>

#include <string>
#include <vector>

namespace mbm::ompl_format {

/// A double as OMPL's log prints it (`std::ostream << double`: 6 significant digits).
std::string formatNumber(double x);

/// `text` as one word: whitespace runs become '_'. ompl_benchmark_statistics keeps only the
/// last word of the "Experiment", "Running on" and "OMPL version" lines.
std::string oneWord(const std::string& text);

/// `text`'s words joined by single spaces.
std::string singleSpaced(const std::string& text);

/// `text` on one line: CR and LF become spaces.
std::string oneLine(const std::string& text);

/// The version word of the log's first line, "OMPL version WORD": `version` without a leading
/// "OMPL " and as one word, so that the parser reads all of it.
std::string logVersionWord(const std::string& version);

/// What ompl_benchmark_statistics stores in experiments.version for our log's first line.
std::string databaseVersion(const std::string& version);

/// A free-text block between "<<<|" and "|>>>": ends with a newline (the parser reads lines
/// up to one starting with "|>>>"), and no line of it starts with "|>>>".
std::string logBlock(const std::string& text);

/// A property as OMPL keys it: "name TYPE".
std::string propertyKey(const std::string& name, const std::string& type);

/// The indices of `keys` in OMPL's order (std::map over the keys: sorted, first of equal
/// keys kept).
std::vector<std::size_t> sortedUnique(const std::vector<std::string>& keys);

/// The experiment parameters the log lists, in its order (sorted by "name TYPE", first of
/// equal keys). Parameters with an empty value are left out: the parser cannot read the
/// line "name TYPE = " (it strips the line, then finds no " = ").
std::vector<std::size_t> loggedParameters(const ExperimentRecord& experiment);

/// The planner settings sorted by name (OMPL keeps them in a std::map), first of equal names.
std::vector<std::pair<std::string, std::string>> sortedSettings(const PlannerRecord& planner);

/// The run property keys of all runs of `planner` ("name TYPE", sorted, unique) and for each
/// its name and type: the columns of the log's run table.
struct PropertyColumn {
  std::string name;
  std::string type;
};
std::vector<PropertyColumn> runPropertyColumns(const PlannerRecord& planner);

/// The progress properties in OMPL's order and, for each, its index in the record's order.
std::vector<std::pair<PropertyColumn, std::size_t>> progressColumns(const PlannerRecord& planner);

/// plannerConfigs.settings as ompl_benchmark_statistics builds it: "name = value\n;" each.
std::string settingsText(const PlannerRecord& planner);

/// A run-property column name as the parser makes it: the name's words joined by '_'.
std::string runColumnName(const std::string& name);

/// An experiment-parameter column name as the parser makes it: spaces removed, '-' -> '_'.
std::string parameterColumnName(const std::string& name);

/// True for values the database stores as NULL: empty, nan and inf (the parser's rule; any
/// sign and case here, since the text would otherwise land in a REAL column).
bool isNullValue(const std::string& value);

}  // namespace mbm::ompl_format
