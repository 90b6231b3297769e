// One CSV row per run (RFC 4180: CRLF line ends; fields with a comma, quote, CR or LF quoted,
// quotes doubled).
#include <mbm/benchmark_results.h>
#include <mbm/paths.h>

#include <algorithm>
#include <map>

namespace mbm {

namespace {

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void writeRow(std::string& out, const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + csvField(fields[i]);
  out += "\r\n";
}

}  // namespace

void writeRunsCsv(const std::vector<ExperimentRecord>& experiments,
                  const std::filesystem::path& file) {
  // Property columns in the order they are first seen.
  std::vector<std::string> names;
  std::map<std::string, std::size_t> column;
  for (const ExperimentRecord& e : experiments)
    for (const PlannerRecord& planner : e.planners)
      for (const RunRecord& run : planner.runs)
        for (const Property& p : run.properties)
          if (column.emplace(p.name, names.size()).second) names.push_back(p.name);

  std::string out;
  std::vector<std::string> header = {"experiment", "planner", "run"};
  header.insert(header.end(), names.begin(), names.end());
  writeRow(out, header);
  for (const ExperimentRecord& e : experiments)
    for (const PlannerRecord& planner : e.planners)
      for (const RunRecord& run : planner.runs) {
        std::vector<std::string> row(3 + names.size());
        row[0] = e.name;
        row[1] = planner.name;
        row[2] = std::to_string(run.run_index);
        std::vector<bool> filled(names.size(), false);
        for (const Property& p : run.properties) {
          const std::size_t c = column.at(p.name);
          if (!filled[c]) row[3 + c] = p.value;  // the first of equal names, like the log
          filled[c] = true;
        }
        writeRow(out, row);
      }
  writeFileAtomic(file, out);
}

}  // namespace mbm
