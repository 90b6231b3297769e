// OMPL benchmark logs, as ompl::tools::Benchmark::saveResultsToStream (OMPL 1.5.2) writes them.
#include <mbm/benchmark_results.h>
#include <mbm/paths.h>

#include "ompl_format.h"

#include <algorithm>
#include <sstream>

namespace mbm {

namespace of = ompl_format;

const std::vector<std::string>& plannerStatusNames() {
  // ompl::base::PlannerStatus::asString for 0 .. TYPE_COUNT-1; OMPL 1.5.2 has no text for
  // ABORT (8), so it prints "Unknown status" twice.
  static const std::vector<std::string> names = {
      "Unknown status",       "Invalid start",  "Invalid goal", "Unrecognized goal type", "Timeout",
      "Approximate solution", "Exact solution", "Crash",        "Unknown status"};
  return names;
}

namespace {

// A run value on the run's line, where "; " separates values.
std::string runValue(const std::string& value) {
  std::string v = of::oneLine(value);
  std::replace(v.begin(), v.end(), ';', ',');
  return v;
}

// A progress value, where ',' separates values and ';' samples.
std::string progressValue(const std::string& value) {
  std::string v = of::oneLine(value);
  std::replace(v.begin(), v.end(), ';', ' ');
  std::replace(v.begin(), v.end(), ',', ' ');
  return v;
}

void writePlanner(std::ostream& out, const PlannerRecord& planner) {
  out << of::oneLine(planner.name) << '\n';

  const auto settings = of::sortedSettings(planner);
  out << settings.size() << " common properties\n";
  for (const auto& [name, value] : settings)
    out << of::oneLine(name) << " = " << of::oneLine(value) << '\n';

  const std::vector<of::PropertyColumn> columns = of::runPropertyColumns(planner);
  out << columns.size() << " properties for each run\n";
  for (const auto& c : columns) out << of::oneLine(c.name) << ' ' << c.type << '\n';
  out << planner.runs.size() << " runs\n";
  for (const RunRecord& run : planner.runs) {
    for (const auto& c : columns) {
      const auto it =
          std::find_if(run.properties.begin(), run.properties.end(),
                       [&](const Property& p) { return p.name == c.name && p.type == c.type; });
      if (it != run.properties.end()) out << runValue(it->value);
      out << "; ";
    }
    out << '\n';
  }

  // OMPL writes progress data only when the planner reported some.
  const auto progress = of::progressColumns(planner);
  if (!progress.empty()) {
    out << progress.size() << " progress properties for each run\n";
    for (const auto& [c, index] : progress) out << of::oneLine(c.name) << ' ' << c.type << '\n';
    out << planner.runs.size() << " runs\n";
    for (const RunRecord& run : planner.runs) {
      for (const std::vector<std::string>& sample : run.progress) {
        for (const auto& [c, index] : progress) {
          if (index < sample.size()) out << progressValue(sample[index]);
          out << ',';
        }
        out << ';';
      }
      out << '\n';
    }
  }
  out << ".\n";
}

}  // namespace

void writeOmplLog(const ExperimentRecord& e, const std::filesystem::path& file) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << "OMPL version " << of::logVersionWord(e.version) << '\n';
  out << "Experiment " << (e.name.empty() ? "NO_NAME" : of::oneWord(e.name)) << '\n';

  // OMPL keys experiment parameters by "name TYPE" in a std::map.
  const std::vector<std::size_t> parameters = of::loggedParameters(e);
  out << parameters.size() << " experiment properties\n";
  for (std::size_t i : parameters) {
    const Property& p = e.parameters[i];
    out << of::oneLine(of::propertyKey(p.name, p.type)) << " = " << of::oneLine(p.value) << '\n';
  }

  out << "Running on " << (e.host.empty() ? "UNKNOWN" : of::oneWord(e.host)) << '\n';
  out << "Starting at " << of::oneLine(e.start_date) << '\n';
  out << "<<<|\n" << of::logBlock(e.setup_info) << "|>>>\n";
  out << "<<<|\n" << of::logBlock(e.cpu_info) << "|>>>\n";
  out << e.seed << " is the random seed\n";
  out << of::formatNumber(e.time_limit) << " seconds per run\n";
  out << of::formatNumber(e.memory_limit) << " MB per run\n";
  out << e.run_count << " runs per planner\n";
  out << of::formatNumber(e.total_time) << " seconds spent to collect the data\n";

  out << "1 enum type\n";
  out << "status";
  for (const std::string& s : plannerStatusNames()) out << '|' << s;
  out << '\n';

  out << e.planners.size() << " planners\n";
  for (const PlannerRecord& planner : e.planners) writePlanner(out, planner);

  writeFileAtomic(file, out.str());
}

}  // namespace mbm
