// mbm slurm: the sbatch scripts of a job array of shards and its merge, and a job's progress
// read from its outputs.
#include <mbm/benchmark.h>
#include <mbm/benchmark_results.h>
#include <mbm/cluster.h>
#include <mbm/error.h>
#include <mbm/generator.h>
#include <mbm/paths.h>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <tuple>

namespace fs = std::filesystem;

namespace mbm {

std::string shellQuote(const std::string& word) {
  const bool bare = !word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                            "0123456789_-.,/:=+@%") == std::string::npos;
  if (bare) return word;
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

fs::path shardFolder(const fs::path& work, int index, int count) {
  const int digits = static_cast<int>(std::to_string(count).size());
  char buf[32];
  std::snprintf(buf, sizeof buf, "shard-%0*d", std::max(3, digits), index);
  return work / buf;
}

namespace {

// The shard folder of the running task, in the script ($SLURM_ARRAY_TASK_ID, zero-padded as
// shardFolder pads it).
std::string shardFolderExpression(const fs::path& work, int count) {
  const int digits = std::max(3, static_cast<int>(std::to_string(count).size()));
  return shellQuote((work / "shard-").string()) + "$(printf %0" + std::to_string(digits) + "d \"$SLURM_ARRAY_TASK_ID\")";
}

std::string directives(const SlurmSpec& s, const std::string& name) {
  std::string d;
  d += "#SBATCH --job-name=" + name + "\n";
  if (!s.partition.empty()) d += "#SBATCH --partition=" + s.partition + "\n";
  if (!s.time.empty()) d += "#SBATCH --time=" + s.time + "\n";
  if (!s.mem.empty()) d += "#SBATCH --mem=" + s.mem + "\n";
  return d;
}

void checkDirectiveValue(const std::string& flag, const std::string& v) {
  if (v.find_first_of(" \t\n\r'\"\\$`") != std::string::npos)
    throw InputError(flag, "", "'" + v + "': expected a Slurm value without spaces or quotes");
}

}  // namespace

SlurmJob writeSlurmJob(const SlurmSpec& spec) {
  if (spec.command != "generate" && spec.command != "benchmark" && spec.command != "suite")
    throw InputError("mbm slurm", "", "unknown command '" + spec.command + "' (expected generate, benchmark or suite)");
  if (spec.count < 1 || spec.count > kMaxShards)
    throw InputError("--array", "", "expected a number of tasks from 1 to " + std::to_string(kMaxShards));
  if (spec.cpus_per_task < 1 || spec.cpus_per_task > 4096)
    throw InputError("--cpus-per-task", "", "expected a number of cores from 1 to 4096");
  if (spec.out.empty()) throw InputError("--out", "", "required: the merged output folder");
  for (const std::string& a : spec.args)
    if (a == "--out" || a.rfind("--out=", 0) == 0 || a == "--shard" || a.rfind("--shard=", 0) == 0 || a == "-j" ||
        a == "--jobs")
      throw InputError("mbm slurm", a, "set by mbm slurm itself (--out is the merged output; the shards and -j come from the array)");
  checkDirectiveValue("--partition", spec.partition);
  checkDirectiveValue("--time", spec.time);
  checkDirectiveValue("--mem", spec.mem);
  const std::string name = spec.job_name.empty() ? "mbm-" + spec.command : spec.job_name;
  checkDirectiveValue("--job-name", name);

  const fs::path work = fs::absolute(spec.work.empty() ? fs::path(spec.out.string() + ".slurm") : spec.work);
  const fs::path out = fs::absolute(spec.out);
  std::error_code ec;
  fs::create_directories(work / "logs", ec);
  if (ec) throw InputError(work.string(), "", "cannot create the folder: " + ec.message());
  fs::create_directories(work / "exit", ec);

  std::string command = shellQuote(spec.mbm.string()) + " " + (spec.command == "suite" ? "suite generate" : spec.command);
  for (const std::string& a : spec.args) command += " " + shellQuote(a);
  command += " --out \"$shard\" --shard \"$SLURM_ARRAY_TASK_ID/" + std::to_string(spec.count) + "\"";
  command += " -j \"${SLURM_CPUS_PER_TASK:-1}\"";
  if (spec.command == "benchmark" && std::find(spec.args.begin(), spec.args.end(), "--resume") == spec.args.end())
    command += " --resume";

  SlurmJob job;
  job.array_script = work / "array.sbatch";
  job.merge_script = work / "merge.sbatch";
  job.manifest = work / "slurm.json";
  const std::string exit_dir = shellQuote((work / "exit").string());
  job.array_text = "#!/bin/bash\n"
                   "# mbm slurm " + spec.command + ": task i of the array makes shard i/" + std::to_string(spec.count) +
                   " in " + (work / "shard-NNN").string() + ".\n"
                   "# A requeued or resubmitted task continues where it stopped (finished work is kept).\n" +
                   directives(spec, name) +
                   "#SBATCH --array=1-" + std::to_string(spec.count) + "\n"
                   "#SBATCH --cpus-per-task=" + std::to_string(spec.cpus_per_task) + "\n"
                   "#SBATCH --output=" + (work / "logs" / "shard-%a.log").string() + "\n"
                   "#SBATCH --requeue\n"
                   "#SBATCH --chdir=" + fs::current_path().string() + "\n"
                   "set -u\n"
                   "shard=" + shardFolderExpression(work, spec.count) + "\n"
                   "rm -f " + exit_dir + "/\"$SLURM_ARRAY_TASK_ID\"\n" +
                   command + "\n"
                   "status=$?\n"
                   "echo \"$status\" > " + exit_dir + "/\"$SLURM_ARRAY_TASK_ID\"\n"
                   "exit \"$status\"\n";
  job.merge_text = "#!/bin/bash\n"
                   "# mbm slurm " + spec.command + ": the merge, after every task of the array has ended.\n" +
                   directives(spec, name + "-merge") +
                   "#SBATCH --cpus-per-task=1\n"
                   "#SBATCH --output=" + (work / "logs" / "merge.log").string() + "\n"
                   "set -u\n"
                   "rm -f " + exit_dir + "/merge\n" +
                   shellQuote(spec.mbm.string()) + " merge " + shellQuote(out.string()) + " " +
                   shellQuote((work / "shard-").string()) + "*\n"
                   "status=$?\n"
                   "echo \"$status\" > " + exit_dir + "/merge\n"
                   "exit \"$status\"\n";
  nlohmann::ordered_json m;
  m["command"] = spec.command;
  m["args"] = spec.args;
  m["out"] = out.string();
  m["array"] = spec.count;
  m["mbm"] = spec.mbm.string();
  writeFileAtomic(job.array_script, job.array_text);
  writeFileAtomic(job.merge_script, job.merge_text);
  writeFileAtomic(job.manifest, m.dump(2) + "\n");
  return job;
}

namespace {

std::optional<int> exitCode(const fs::path& file) {
  std::ifstream in(file);
  int code = 0;
  if (in >> code) return code;
  return std::nullopt;
}

// Done and total problems of a dataset shard folder.
std::pair<std::uint64_t, std::uint64_t> datasetProgress(const fs::path& dir, const Shard& shard) {
  std::uint64_t done = 0, total = 0;
  if (!fs::exists(dir / "config.yaml")) return {0, 0};
  try {
    const YAML::Node m = YAML::LoadFile((dir / "config.yaml").string());
    const int samples = m["mbm"]["samples"].as<int>();
    total = shard.share(static_cast<std::uint64_t>(std::max(0, samples)));
    for (int k = shard.index; k <= samples; k += shard.count)
      done += fs::exists(dir / numbered("request", k, ".yaml")) ? 1 : 0;
  } catch (const YAML::Exception& e) {
    throw InputError((dir / "config.yaml").string(), "mbm.samples", std::string("expected a dataset manifest: ") + e.what());
  }
  return {done, total};
}

std::pair<std::uint64_t, std::uint64_t> benchmarkProgress(const fs::path& dir) {
  const auto m = loadBenchmarkManifest(dir);
  if (!m || !fs::exists(dir / "results.db")) return {0, 0};
  const ResultsDatabase db(dir / "results.db");
  return {db.runCount(), m->shard.share(m->tasks())};
}

}  // namespace

SlurmStatus readSlurmStatus(const fs::path& work_in) {
  fs::path work = work_in;
  if (!fs::exists(work / "slurm.json") && fs::exists(fs::path(work_in.string() + ".slurm") / "slurm.json"))
    work = work_in.string() + ".slurm";  // the merged output's folder given: its job's
  const fs::path file = work / "slurm.json";
  if (!fs::exists(file))
    throw InputError(work_in.string(), "", "no slurm.json: not the folder of an mbm slurm job (OUT.slurm)");
  SlurmStatus st;
  st.work = work;
  int count = 0;
  try {
    const nlohmann::json j = nlohmann::json::parse(readTextFile(file));
    const std::string command = j.at("command").get<std::string>();
    st.kind = command == "benchmark" ? ShardKind::Benchmark : command == "suite" ? ShardKind::Suite : ShardKind::Dataset;
    st.out = j.at("out").get<std::string>();
    count = j.at("array").get<int>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), "", std::string("expected mbm slurm's job manifest: ") + e.what());
  }
  if (count < 1 || count > kMaxShards) throw InputError(file.string(), "array", "expected 1 to " + std::to_string(kMaxShards));
  for (int i = 1; i <= count; ++i) {
    ShardStatus s;
    s.index = i;
    s.log = (work / "logs" / ("shard-" + std::to_string(i) + ".log")).string();
    const fs::path dir = shardFolder(work, i, count);
    const Shard shard{i, count};
    std::uint64_t done = 0, total = 0;
    if (st.kind == ShardKind::Benchmark) {
      std::tie(done, total) = benchmarkProgress(dir);
    } else if (st.kind == ShardKind::Dataset) {
      std::tie(done, total) = datasetProgress(dir, shard);
    } else if (fs::is_directory(dir)) {  // a suite: its datasets started so far
      for (const fs::directory_entry& e : fs::directory_iterator(dir))
        if (e.is_directory()) {
          const auto [d, t] = datasetProgress(e.path(), shard);
          done += d;
          total += t;
        }
    }
    s.done = done;
    s.total = total;
    const std::optional<int> code = exitCode(work / "exit" / std::to_string(i));
    if (code) {
      s.exit_code = *code;
      s.state = *code == 0 ? ShardStatus::Done : ShardStatus::Failed;
    } else {
      s.state = fs::exists(dir) || fs::exists(s.log) ? ShardStatus::Running : ShardStatus::NotStarted;
    }
    st.shards.push_back(s);
  }
  const std::optional<int> merge = exitCode(work / "exit" / "merge");
  st.merged = merge && *merge == 0;
  return st;
}

}  // namespace mbm
