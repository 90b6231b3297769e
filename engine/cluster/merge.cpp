// mbm merge: shard outputs joined into what one machine makes.
#include <mbm/benchmark.h>
#include <mbm/benchmark_results.h>
#include <mbm/cluster.h>
#include <mbm/error.h>
#include <mbm/generator.h>
#include <mbm/paths.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace mbm {

namespace {

using Clock = std::chrono::steady_clock;

// "1, 2, 5 and 3 more" for messages.
template <class T>
std::string someOf(const std::vector<T>& items, std::size_t shown = 5) {
  std::ostringstream s;
  for (std::size_t i = 0; i < items.size() && i < shown; ++i) s << (i ? ", " : "") << items[i];
  if (items.size() > shown) s << " and " << items.size() - shown << " more";
  return s.str();
}

// The first line where two texts differ, for "shards of different settings".
std::string firstDifference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ea = !std::getline(sa, la), eb = !std::getline(sb, lb);
    if (ea && eb) return "";
    if (ea) la = "(end of file)";
    if (eb) lb = "(end of file)";
    if (ea || eb || la != lb) return "line " + std::to_string(line) + ": '" + lb + "' against '" + la + "'";
  }
}

// The shards given: each index once, every index of 1..N.
void checkShardSet(const std::vector<Shard>& shards, const std::vector<fs::path>& dirs) {
  const int n = shards.front().count;
  std::map<int, std::size_t> seen;
  for (std::size_t s = 0; s < shards.size(); ++s) {
    if (shards[s].count != n)
      throw InputError(dirs[s].string(), "shard",
                       "is shard " + shards[s].text() + " of another division than " + dirs.front().string() + " (" +
                           shards.front().text() + "): shards of one run have the same N");
    if (const auto it = seen.find(shards[s].index); it != seen.end())
      throw InputError(dirs[s].string(), "shard",
                       "shard " + shards[s].text() + " given twice (also " + dirs[it->second].string() + ")");
    seen[shards[s].index] = s;
  }
  std::vector<std::string> missing;
  for (int i = 1; i <= n; ++i)
    if (!seen.count(i)) missing.push_back(std::to_string(i) + "/" + std::to_string(n));
  if (!missing.empty())
    throw InputError("mbm merge", "", "shard(s) " + someOf(missing) + " missing: give all " + std::to_string(n) +
                                          " shard folders of the run");
}

// Whether `file` must get `from`'s bytes: false when it holds them already. An output file
// holding other bytes is refused (before anything is written).
bool needsCopy(const fs::path& from, const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return true;
  if (fs::file_size(file, ec) == fs::file_size(from, ec) && readTextFile(file) == readTextFile(from)) return false;
  throw InputError(file.string(), "",
                   "already exists with other content than " + from.string() +
                       ": the folder holds another dataset or benchmark; choose another output folder");
}

// ---- datasets ---------------------------------------------------------------------------

// "scene0003.yaml" -> 3 ("scene_sensed0003.yaml", "path0003.yaml", "scene0003.png" ...).
std::optional<int> problemIndexOf(const std::string& name) {
  const auto dot = name.find('.');
  const std::string stem = name.substr(0, dot);
  std::size_t d = stem.size();
  while (d > 0 && std::isdigit(static_cast<unsigned char>(stem[d - 1]))) --d;
  if (d == stem.size() || stem.size() - d < 4 || d == 0) return std::nullopt;
  return std::stoi(stem.substr(d));
}

// A dataset's merge, checked whole: the files to copy (each problem's request last), nothing
// written yet.
struct DatasetPlan {
  fs::path out;
  std::vector<std::pair<fs::path, fs::path>> copies;  // from, to; config.yaml first
  std::size_t problems = 0;
  int shards = 0;
};

DatasetPlan planDataset(const fs::path& out, const std::vector<fs::path>& dirs) {
  std::vector<Shard> shards;
  std::vector<std::string> manifests;
  for (const fs::path& d : dirs) {
    if (!fs::exists(d / "shard.yaml"))
      throw InputError(d.string(), "", "not a shard: it has no shard.yaml (made by mbm generate --shard i/N)");
    shards.push_back(datasetShard(d));
    manifests.push_back(readTextFile(d / "config.yaml"));
  }
  for (std::size_t s = 1; s < dirs.size(); ++s)
    if (manifests[s] != manifests.front())
      throw InputError((dirs[s] / "config.yaml").string(), "",
                       "differs from " + (dirs.front() / "config.yaml").string() + " at " +
                           firstDifference(manifests.front(), manifests[s]) +
                           ": shards of different configs, robots, seeds or settings do not merge");
  checkShardSet(shards, dirs);
  int samples = 0;
  try {
    const YAML::Node m = YAML::Load(manifests.front());
    samples = m["mbm"]["samples"].as<int>();
  } catch (const YAML::Exception& e) {
    throw InputError((dirs.front() / "config.yaml").string(), "mbm.samples",
                     std::string("expected a generated dataset's manifest: ") + e.what());
  }

  // Every problem file of every shard: its own problems only, and each complete (the request,
  // written last, is there).
  std::map<int, std::vector<fs::path>> files;  // problem -> its files (request last)
  std::vector<std::string> missing;
  for (std::size_t s = 0; s < dirs.size(); ++s) {
    for (const fs::directory_entry& e : fs::directory_iterator(dirs[s])) {
      if (!e.is_regular_file()) continue;
      const std::string name = e.path().filename().string();
      if (name == "config.yaml" || name == "shard.yaml" || name.find(".tmp") != std::string::npos) continue;
      const std::optional<int> k = problemIndexOf(name);
      if (!k) continue;  // not a problem's file
      if (*k < 1 || *k > samples || !shards[s].owns(static_cast<std::uint64_t>(*k - 1)))
        throw InputError(e.path().string(), "",
                         "problem " + std::to_string(*k) + " is not shard " + shards[s].text() +
                             "'s (of a dataset of " + std::to_string(samples) + "): a folder of another run");
      files[*k].push_back(e.path());
    }
    for (int k = static_cast<int>(shards[s].index); k <= samples; k += shards[s].count)
      if (!fs::exists(dirs[s] / numbered("request", k, ".yaml")))
        missing.push_back(std::to_string(k) + " (shard " + shards[s].text() + ", " + dirs[s].string() + ")");
  }
  if (!missing.empty())
    throw InputError("mbm merge", "",
                     "problem(s) " + someOf(missing, 4) +
                         " missing: continue those shards with the same mbm generate command (it resumes), or see "
                         "why they gave up in their logs");
  for (auto& [k, list] : files)
    std::stable_sort(list.begin(), list.end(), [](const fs::path& a, const fs::path& b) {
      const bool ra = a.filename().string().rfind("request", 0) == 0, rb = b.filename().string().rfind("request", 0) == 0;
      return ra != rb ? rb : a.filename() < b.filename();
    });

  // Refused before anything is written: an output holding something else.
  if (fs::exists(out / "shard.yaml")) throw InputError(out.string(), "", "is a shard folder: choose another output folder");
  DatasetPlan plan;
  plan.out = out;
  if (needsCopy(dirs.front() / "config.yaml", out / "config.yaml"))
    plan.copies.emplace_back(dirs.front() / "config.yaml", out / "config.yaml");
  for (const auto& [k, list] : files)
    for (const fs::path& f : list)
      if (needsCopy(f, out / f.filename())) plan.copies.emplace_back(f, out / f.filename());
  plan.problems = files.size();
  plan.shards = static_cast<int>(dirs.size());
  return plan;
}

// Writes the planned copies (each atomically, in order); the files written.
std::size_t apply(const DatasetPlan& plan) {
  std::error_code ec;
  fs::create_directories(plan.out, ec);
  if (ec) throw InputError(plan.out.string(), "", "cannot create the folder: " + ec.message());
  for (const auto& [from, to] : plan.copies) writeFileAtomic(to, readTextFile(from));
  return plan.copies.size();
}

MergeSummary mergeDatasets(const fs::path& out, const std::vector<fs::path>& dirs) {
  const DatasetPlan plan = planDataset(out, dirs);
  MergeSummary summary;
  summary.kind = ShardKind::Dataset;
  summary.written = apply(plan);
  summary.items = plan.problems;
  summary.shards = plan.shards;
  return summary;
}

// ---- benchmarks ---------------------------------------------------------------------------

struct FoundRun {
  std::size_t shard = 0;
  const PlannerRecord* planner = nullptr;
  const RunRecord* run = nullptr;
};

MergeSummary mergeBenchmarks(const fs::path& out, const std::vector<fs::path>& dirs) {
  MergeSummary summary;
  summary.kind = ShardKind::Benchmark;
  std::vector<BenchmarkManifest> manifests;
  std::vector<Shard> shards;
  for (const fs::path& d : dirs) {
    std::optional<BenchmarkManifest> m = loadBenchmarkManifest(d);
    if (!m) throw InputError(d.string(), "", "not a benchmark shard: it has no benchmark.json");
    if (m->shard.whole())
      throw InputError((d / "benchmark.json").string(), "shard", "not a shard (made by mbm benchmark --shard i/N)");
    if (!fs::exists(d / "results.db")) throw InputError(d.string(), "", "has no results.db");
    shards.push_back(m->shard);
    manifests.push_back(std::move(*m));
  }
  const BenchmarkManifest& first = manifests.front();
  for (std::size_t s = 1; s < dirs.size(); ++s)
    if (manifests[s].json(false, false) != first.json(false, false))
      throw InputError((dirs[s] / "benchmark.json").string(), "",
                       "differs from " + (dirs.front() / "benchmark.json").string() + " at " +
                           firstDifference(first.json(false, false), manifests[s].json(false, false)) +
                           ": shards of different benchmarks do not merge");
  checkShardSet(shards, dirs);

  const std::size_t P = first.planners.size();
  const auto R = static_cast<std::uint64_t>(first.runs);
  std::map<std::string, std::size_t> problem_index, planner_index;
  for (std::size_t i = 0; i < first.problems.size(); ++i) problem_index[first.problems[i]] = i;
  for (std::size_t j = 0; j < P; ++j) planner_index[first.planners[j]] = j;

  // Every shard's experiments and runs, each run placed at its task index.
  std::vector<std::vector<ExperimentRecord>> experiments(dirs.size());  // shard -> problem
  std::vector<std::vector<std::vector<PlannerRecord>>> runs(dirs.size());  // shard -> problem -> planners
  std::vector<FoundRun> found(first.tasks());
  for (std::size_t s = 0; s < dirs.size(); ++s) {
    const fs::path db_file = dirs[s] / "results.db";
    const ResultsDatabase db(db_file);
    const auto list = db.experiments();
    if (list.size() != first.problems.size())
      throw InputError(db_file.string(), "experiments",
                       "holds " + std::to_string(list.size()) + " experiments where benchmark.json names " +
                           std::to_string(first.problems.size()) + " (an older mbm's, or another benchmark's)");
    experiments[s].resize(first.problems.size());
    runs[s].resize(first.problems.size());
    for (const auto& [id, e] : list) {
      const auto pi = problem_index.find(e.name);
      if (pi == problem_index.end())
        throw InputError(db_file.string(), "experiments", "experiment '" + e.name + "' is not in benchmark.json");
      experiments[s][pi->second] = e;
      runs[s][pi->second] = db.loadRuns(id);
    }
    for (std::size_t i = 0; i < first.problems.size(); ++i)
      for (const PlannerRecord& p : runs[s][i]) {
        const auto pj = planner_index.find(p.name);
        if (pj == planner_index.end())
          throw InputError(db_file.string(), "runs", "planner '" + p.name + "' is not in benchmark.json");
        for (const RunRecord& r : p.runs) {
          const std::uint64_t t = (i * P + pj->second) * R + static_cast<std::uint64_t>(r.run_index);
          const std::string what = first.problems[i] + " " + p.name + " run " + std::to_string(r.run_index);
          if (r.run_index < 0 || static_cast<std::uint64_t>(r.run_index) >= R || !shards[s].owns(t))
            throw InputError(db_file.string(), "runs", what + " is not shard " + shards[s].text() + "'s");
          if (found[t].run)
            throw InputError(db_file.string(), "runs", what + " is recorded twice (also in " +
                                                           (dirs[found[t].shard] / "results.db").string() + ")");
          found[t] = {s, &p, &r};
        }
      }
  }
  std::vector<std::string> missing;
  for (std::uint64_t t = 0; t < found.size(); ++t)
    if (!found[t].run) {
      const std::size_t i = t / (P * R), j = (t / R) % P;
      Shard owner{static_cast<int>(t % static_cast<std::uint64_t>(first.shard.count)) + 1, first.shard.count};
      missing.push_back(first.problems[i] + " " + first.planners[j] + " run " + std::to_string(t % R) + " (shard " +
                        owner.text() + ")");
    }
  if (!missing.empty())
    throw InputError("mbm merge", "",
                     std::to_string(missing.size()) + " run(s) missing: " + someOf(missing, 3) +
                         ": continue those shards with the same mbm benchmark command and --resume");

  // The output: refused if it holds another benchmark; else built anew (the same inputs give
  // the same database).
  BenchmarkManifest merged = first;
  merged.shard = Shard{};
  const std::string manifest_text = merged.json();
  if (const auto old = loadBenchmarkManifest(out); old && old->json(false, false) != merged.json(false, false))
    throw InputError((out / "benchmark.json").string(), "",
                     "holds another benchmark: choose another output folder");
  if (!loadBenchmarkManifest(out) && fs::exists(out / "results.db"))
    throw InputError((out / "results.db").string(), "", "already exists: choose another output folder");
  std::error_code ec;
  fs::create_directories(out / "logs", ec);
  if (ec) throw InputError(out.string(), "", "cannot create the folder: " + ec.message());

  const fs::path db_file = out / "results.db", tmp = out / "results.db.merging";
  fs::remove(tmp, ec);
  fs::remove(fs::path(tmp.string() + "-journal"), ec);
  std::vector<ExperimentRecord> records;
  {
    ResultsDatabase db(tmp);
    std::vector<int> ids;
    for (std::size_t i = 0; i < first.problems.size(); ++i) {
      ExperimentRecord e = experiments[0][i];
      for (std::size_t s = 0; s < dirs.size(); ++s)  // timings: the slowest shard's
        e.total_time = std::max(e.total_time, experiments[s][i].total_time);
      e.run_count = first.runs;
      ids.push_back(db.addExperiment(e));
      records.push_back(std::move(e));
    }
    for (std::uint64_t t = 0; t < found.size(); ++t) db.addRun(ids[t / (P * R)], *found[t].planner, *found[t].run);
    for (std::size_t i = 0; i < records.size(); ++i) {
      db.finishExperiment(ids[i], records[i].total_time, first.runs);
      records[i].planners = db.loadRuns(ids[i]);
    }
  }
  fs::rename(tmp, db_file, ec);
  if (ec) throw InputError(db_file.string(), "", "cannot write: " + ec.message());
  summary.written = 1;
  for (const ExperimentRecord& e : records) {
    writeOmplLog(e, out / "logs" / logFileName(e.name));
    ++summary.written;
  }
  writeRunsCsv(records, out / "summary.csv");
  const bool same_manifest = fs::exists(out / "benchmark.json", ec) && readTextFile(out / "benchmark.json") == manifest_text;
  if (!same_manifest) writeFileAtomic(out / "benchmark.json", manifest_text);
  summary.written += 1 + (same_manifest ? 0 : 1);
  summary.items = found.size();
  summary.shards = static_cast<int>(dirs.size());
  return summary;
}

// A suite's shards: every dataset folder merged on its own, into OUT/NAME.
bool isSuiteShard(const fs::path& d) {
  for (const fs::directory_entry& e : fs::directory_iterator(d))
    if (e.is_directory() && fs::exists(e.path() / "shard.yaml")) return true;
  return false;
}

MergeSummary mergeSuites(const fs::path& out, const std::vector<fs::path>& dirs) {
  std::set<std::string> names;
  for (const fs::path& d : dirs)
    for (const fs::directory_entry& e : fs::directory_iterator(d))
      if (e.is_directory() && fs::exists(e.path() / "config.yaml")) names.insert(e.path().filename().string());
  for (const std::string& name : names)
    for (const fs::path& d : dirs)
      if (!fs::exists(d / name / "config.yaml"))
        throw InputError((d / name).string(), "",
                         "missing: the shard has not started dataset " + name + " (continue it with the same mbm suite "
                         "generate command)");
  // Every dataset checked before any is written.
  std::vector<DatasetPlan> plans;
  for (const std::string& name : names) {
    std::vector<fs::path> parts;
    for (const fs::path& d : dirs) parts.push_back(d / name);
    plans.push_back(planDataset(out / name, parts));
  }
  MergeSummary summary;
  summary.kind = ShardKind::Suite;
  for (const DatasetPlan& plan : plans) {
    summary.written += apply(plan);
    summary.items += plan.problems;
    summary.shards = plan.shards;
    ++summary.datasets;
  }
  return summary;
}

}  // namespace

MergeSummary mergeShards(const fs::path& out, const std::vector<fs::path>& dirs) {
  const auto t0 = Clock::now();
  if (dirs.empty()) throw InputError("mbm merge", "", "expected shard folders after the output folder");
  std::optional<ShardKind> kind;
  std::error_code ec;
  for (const fs::path& d : dirs) {
    if (!fs::is_directory(d, ec)) throw InputError(d.string(), "", "no such folder (expected a shard's output folder)");
    if (fs::equivalent(d, out, ec)) throw InputError(d.string(), "", "is the output folder too: merge into another folder");
    ShardKind k;
    if (fs::exists(d / "benchmark.json") || fs::exists(d / "results.db")) k = ShardKind::Benchmark;
    else if (fs::exists(d / "config.yaml")) k = ShardKind::Dataset;
    else if (isSuiteShard(d)) k = ShardKind::Suite;
    else throw InputError(d.string(), "", "neither a dataset shard (config.yaml, shard.yaml), a benchmark shard "
                                          "(benchmark.json, results.db) nor a suite shard (dataset shard folders)");
    if (kind && *kind != k) {
      const char* names[] = {"dataset", "benchmark", "suite"};
      throw InputError(d.string(), "", std::string("is a ") + names[static_cast<int>(k)] + " shard, " +
                                           dirs.front().string() + " is not: merge one run's shards at a time");
    }
    kind = k;
  }
  MergeSummary s = *kind == ShardKind::Dataset   ? mergeDatasets(out, dirs)
                   : *kind == ShardKind::Benchmark ? mergeBenchmarks(out, dirs)
                                                   : mergeSuites(out, dirs);
  s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return s;
}

}  // namespace mbm
