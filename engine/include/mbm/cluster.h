// Past one machine: the shards of a generation or a benchmark (--shard i/N) merged into what one
// machine makes, and Slurm job arrays that run the shards (mbm merge, mbm slurm).
//
//   MergeSummary m = mergeShards("datasets/box_panda", {"box.slurm/shard-001", "box.slurm/shard-002"});
//   SlurmJob job = makeSlurmJob(spec);        // the sbatch scripts of an array and its merge
#pragma once

#include <mbm/shard.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mbm {

/// What a shard folder holds: one dataset's share, one benchmark's, or a suite's (a folder of
/// dataset shards, from `mbm suite generate --shard i/N`).
enum class ShardKind { Dataset, Benchmark, Suite };

struct MergeSummary {
  ShardKind kind = ShardKind::Dataset;
  int shards = 0;
  std::size_t items = 0;    // problems (datasets, suites) or runs (benchmarks) in the merged output
  std::size_t datasets = 0;  // suites: the datasets merged
  std::size_t written = 0;  // files written (a file already there with the same bytes is kept)
  double seconds = 0.0;
};

/// Merges the N shard folders of one `mbm generate --shard i/N` (config.yaml + shard.yaml +
/// problem files) or one `mbm benchmark --shard i/N` (benchmark.json + results.db) into `out`:
/// the dataset one machine makes, byte for byte; the benchmark's results.db with every run (row
/// for row what one machine records, timings aside), its logs and CSV. Checked before anything
/// is written, each an InputError naming the folder: folders of both kinds, shards of different
/// settings (the differing line or key), shards given twice or missing, problems or runs missing
/// from a shard or held by the wrong one. Idempotent: merging again leaves `out` as it was; an
/// `out` holding something else is refused.
MergeSummary mergeShards(const std::filesystem::path& out, const std::vector<std::filesystem::path>& shards);

/// What `mbm slurm` submits: an array of `count` tasks, task i running `mbm COMMAND ARGS...
/// --shard i/count --out WORK/shard-iii` (with --resume for benchmarks, so a requeued task
/// continues), then a merge job (after the array, whatever its end) running `mbm merge OUT
/// WORK/shard-*`.
struct SlurmSpec {
  std::string command;             // "generate", "benchmark" or "suite" (mbm suite generate)
  std::vector<std::string> args;   // the command's own arguments, without --out and --shard
  std::filesystem::path out;       // the merged output
  std::filesystem::path work;      // scripts, shard outputs, logs (default: OUT.slurm)
  std::filesystem::path mbm;       // the mbm executable the tasks run (absolute)
  int count = 1;                   // array size (shards)
  std::string partition, time, mem, job_name;
  int cpus_per_task = 1;
};

struct SlurmJob {
  std::filesystem::path array_script, merge_script, manifest;
  std::string array_text, merge_text;
};

/// Writes WORK/array.sbatch, WORK/merge.sbatch and WORK/slurm.json (what `mbm slurm status`
/// reads) and returns them. Throws InputError for a bad spec.
SlurmJob writeSlurmJob(const SlurmSpec& spec);

/// The shard folder of task i of a job (WORK/shard-001 ...).
std::filesystem::path shardFolder(const std::filesystem::path& work, int index, int count);

/// One shard's progress, read from its outputs.
struct ShardStatus {
  int index = 0;
  enum State { NotStarted, Running, Done, Failed } state = NotStarted;
  std::uint64_t done = 0, total = 0;  // problems or runs
  int exit_code = -1;                 // the task's, when it ended
  std::string log;                    // the task's log file
};
struct SlurmStatus {
  ShardKind kind = ShardKind::Dataset;
  std::filesystem::path work, out;
  std::vector<ShardStatus> shards;
  bool merged = false;  // the merge job finished without error
};
/// Reads a job's progress from WORK (its slurm.json, the shards' outputs and the exit codes
/// the tasks record), not from Slurm's accounting. Throws InputError when WORK is no job's.
SlurmStatus readSlurmStatus(const std::filesystem::path& work);

/// Quotes a word for a POSIX shell (single quotes; a bare word when nothing needs quoting).
std::string shellQuote(const std::string& word);

}  // namespace mbm
