// mbm merge and mbm slurm: shards joined into one machine's output, and Slurm job arrays of
// shards (docs/CLUSTER.md).
#include "commands.h"

#include <mbm/cluster.h>
#include <mbm/error.h>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

namespace fs = std::filesystem;

namespace mbm::app {

namespace {

struct SlurmCli {
  std::string out, work, partition, time, mem, job_name;
  int array = 0;
  int cpus = 1;
  bool submit = false;
};

// Runs a command line through the shell; its status and what it printed (stdout and stderr).
std::pair<int, std::string> run(const std::string& line) {
  std::string text;
  FILE* p = popen((line + " 2>&1").c_str(), "r");
  if (!p) return {-1, "cannot start: " + line};
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) text.append(buf.data(), n);
  const int status = pclose(p);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string rest = path ? path : "";
  while (!rest.empty()) {
    const std::string dir = rest.substr(0, rest.find(':'));
    rest = rest.find(':') == std::string::npos ? "" : rest.substr(rest.find(':') + 1);
    if (!dir.empty() && access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  }
  return false;
}

fs::path selfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path("mbm") : p;
}

// sbatch, its job id, or an InputError with Slurm's message.
std::string sbatch(const std::string& args, const fs::path& script) {
  const auto [status, text] = run("sbatch --parsable " + args + shellQuote(script.string()));
  if (status != 0) {
    std::string one_line = text;
    for (std::size_t p = 0; (p = one_line.find('\n', p)) != std::string::npos;) one_line.replace(p, 1, "; ");
    throw InputError(script.string(), "", "sbatch refused the job (exit " + std::to_string(status) + "): " + one_line);
  }
  const std::string id = text.substr(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
  return id.substr(0, id.find(';'));
}

CLI::App* addSlurmRun(CLI::App& slurm, const std::string& command, const std::shared_ptr<SlurmCli>& o) {
  CLI::App* cmd = slurm.add_subcommand(
      command, "A Slurm job array of `mbm " + command + " ... --shard i/N`, then its merge into --out.\n"
               "  mbm slurm " + command + " ARGS... --out OUT --array N [--partition P --time T --cpus-per-task C "
               "--mem M] [--submit]\nARGS are the arguments of `mbm " + command +
                   "` (without --out, --shard, -j).");
  cmd->allow_extras();
  cmd->fallthrough(false);  // the command's own arguments stay here, for the tasks
  cmd->add_option("--out", o->out, "The merged output folder (a dataset, or a benchmark's results)")->required();
  cmd->add_option("--array", o->array, "Number of array tasks (shards)")->required();
  cmd->add_option("--work", o->work, "Folder of the scripts, shard outputs and logs (default: OUT.slurm)");
  cmd->add_option("--partition", o->partition, "Slurm partition");
  cmd->add_option("--time", o->time, "Time limit per task (Slurm's format, e.g. 2:00:00)");
  cmd->add_option("--cpus-per-task", o->cpus, "Cores per task (each task runs -j that many)")->capture_default_str();
  cmd->add_option("--mem", o->mem, "Memory per task (Slurm's format, e.g. 4G)");
  cmd->add_option("--job-name", o->job_name, "Job name (default mbm-" + command + ")");
  cmd->add_flag("--submit", o->submit, "Submit with sbatch (else print the array script)");
  return cmd;
}

}  // namespace

CommandRun addMergeCommand(CLI::App& app, const GlobalOptions&) {
  auto out = std::make_shared<std::string>();
  auto dirs = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Merge the shard folders of one `mbm generate --shard i/N` or `mbm benchmark --shard i/N` run.\n"
      "  mbm merge OUT SHARD_DIR...\n"
      "A dataset comes out byte for byte as one machine makes it; a benchmark's results.db, logs and\n"
      "CSV hold every run. Shards of different settings, shards given twice or missing, and missing\n"
      "problems or runs are refused, naming them. Merging again changes nothing.");
  cmd->add_option("out", *out, "Output folder")->required();
  cmd->add_option("shards", *dirs, "Shard folders")->required();
  return [out, dirs]() {
    std::vector<fs::path> paths(dirs->begin(), dirs->end());
    const MergeSummary s = mergeShards(*out, paths);
    std::printf("%d shards merged into %s: %zu %s%s, %zu files written, %.2f s\n", s.shards, out->c_str(), s.items,
                s.kind == ShardKind::Benchmark ? "runs" : "problems",
                s.kind == ShardKind::Suite ? (" in " + std::to_string(s.datasets) + " datasets").c_str() : "", s.written,
                s.seconds);
    return 0;
  };
}

CommandRun addSlurmCommand(CLI::App& app, const GlobalOptions&) {
  CLI::App* slurm = app.add_subcommand(
      "slurm",
      "Run generation or a benchmark on a Slurm cluster: a job array of shards and a merge job.\n"
      "  mbm slurm generate CONFIG --samples 100 --out DIR --array 10 --submit\n"
      "  mbm slurm benchmark DATASET --planners RRTConnect --runs 50 --out RESULTS --array 20 --submit\n"
      "  mbm slurm suite --robots panda --samples 100 --out datasets --array 16 --submit\n"
      "  mbm slurm status DIR        (each shard's progress, read from the outputs)");
  slurm->require_subcommand(1);
  auto o = std::make_shared<SlurmCli>();
  CLI::App* gen = addSlurmRun(*slurm, "generate", o);
  CLI::App* bench = addSlurmRun(*slurm, "benchmark", o);
  CLI::App* suite = addSlurmRun(*slurm, "suite", o);
  auto status_dir = std::make_shared<std::string>();
  CLI::App* status = slurm->add_subcommand("status", "Progress of each shard of a job, from its outputs (not Slurm's "
                                                     "accounting); exit 0 when every shard and the merge are done");
  status->add_option("dir", *status_dir, "The job's folder (OUT.slurm) or its merged output OUT")->required();
  return [o, gen, bench, suite, status, status_dir]() {
    if (status->parsed()) {
      const SlurmStatus st = readSlurmStatus(*status_dir);
      std::size_t done = 0;
      std::vector<int> failed, missing;
      const char* what = st.kind == ShardKind::Dataset ? "generation" : st.kind == ShardKind::Suite ? "suite generation" : "benchmark";
      std::printf("%s of %s, %zu shards\n", what, st.out.c_str(), st.shards.size());
      std::printf("  %5s  %-9s  %s\n", "shard", "state", st.kind == ShardKind::Benchmark ? "runs" : "problems");
      for (const ShardStatus& s : st.shards) {
        const char* state = s.state == ShardStatus::Done      ? "done"
                            : s.state == ShardStatus::Failed  ? "failed"
                            : s.state == ShardStatus::Running ? "running"
                                                              : "pending";
        std::printf("  %5d  %-9s  %llu/%llu", s.index, state, static_cast<unsigned long long>(s.done),
                    static_cast<unsigned long long>(s.total));
        if (s.state == ShardStatus::Failed) std::printf("  (exit %d; log %s)", s.exit_code, s.log.c_str());
        std::printf("\n");
        done += s.state == ShardStatus::Done;
        if (s.state == ShardStatus::Failed) failed.push_back(s.index);
        if (s.state == ShardStatus::NotStarted) missing.push_back(s.index);
      }
      auto list = [](const std::vector<int>& v) {
        std::string t;
        for (int i : v) t += (t.empty() ? "" : ",") + std::to_string(i);
        return t;
      };
      std::printf("%zu of %zu shards done; merge %s\n", done, st.shards.size(), st.merged ? "done" : "not done");
      if (!failed.empty())
        std::printf("failed shards: %s (resubmit them with sbatch --array=%s %s, they continue; then sbatch %s)\n",
                    list(failed).c_str(), list(failed).c_str(), (st.work / "array.sbatch").c_str(),
                    (st.work / "merge.sbatch").c_str());
      if (!missing.empty()) std::printf("not started: %s\n", list(missing).c_str());
      return done == st.shards.size() && st.merged ? 0 : 1;
    }
    const bool is_gen = gen->parsed(), is_suite = suite->parsed();
    CLI::App* cmd = is_gen ? gen : is_suite ? suite : bench;
    SlurmSpec spec;
    spec.command = is_gen ? "generate" : is_suite ? "suite" : "benchmark";
    spec.args = cmd->remaining();
    spec.out = o->out;
    spec.work = o->work;
    spec.mbm = selfExecutable();
    spec.count = o->array;
    spec.partition = o->partition;
    spec.time = o->time;
    spec.mem = o->mem;
    spec.job_name = o->job_name;
    spec.cpus_per_task = o->cpus;
    // The input named first (the config, or the dataset folder) must be there, as an absolute
    // path: the tasks run elsewhere.
    bool absolute_input = false;
    for (std::string& a : spec.args) {
      if (is_suite) break;  // no positional input; --configs and the like are the user's to give absolute
      if (a.empty() || a[0] == '-') continue;
      std::error_code ec;
      if (!fs::exists(a, ec))
        throw InputError(a, "", is_gen ? "no such problem config" : "no such dataset folder");
      a = fs::absolute(a).lexically_normal().string();
      absolute_input = true;
      break;
    }
    if (!absolute_input && !is_suite)
      throw InputError("mbm slurm " + spec.command, "", is_gen ? "expected the problem config" : "expected the dataset folder");
    if (o->submit && !onPath("sbatch"))
      throw InputError("sbatch", "", "not found on PATH: install Slurm's client tools, or leave out --submit to get the scripts");
    const SlurmJob job = writeSlurmJob(spec);
    if (!o->submit) {
      std::printf("%s", job.array_text.c_str());
      std::fprintf(stderr, "mbm: wrote %s and %s; submit with: mbm slurm %s ... --submit (or sbatch them, the merge with "
                           "--dependency=afterany:ARRAY_JOB_ID)\n",
                   job.array_script.c_str(), job.merge_script.c_str(), spec.command.c_str());
      return 0;
    }
    const std::string array_id = sbatch("", job.array_script);
    const std::string merge_id = sbatch("--dependency=afterany:" + array_id + " ", job.merge_script);
    std::printf("submitted array job %s (%d tasks) and merge job %s\n  scripts, shards and logs: %s\n  progress: mbm "
                "slurm status %s\n",
                array_id.c_str(), spec.count, merge_id.c_str(), job.array_script.parent_path().c_str(),
                job.array_script.parent_path().c_str());
    return 0;
  };
}

}  // namespace mbm::app
