// A shard of a job that a cluster divides (mbm generate / benchmark --shard i/N): shard i of N
// owns the items whose 0-based index k has k mod N = i - 1 (problems i, i+N, ... of a dataset;
// every N-th (problem, planner, run) task of a benchmark). Each item still depends on the seed
// and its own index only, so the union of the N shards is the run of one machine.
#pragma once

#include <cstdint>
#include <string>

namespace mbm {

struct Shard {
  int index = 1;  // 1..count
  int count = 1;
  bool whole() const { return count == 1; }
  /// Whether the item of 0-based index k is this shard's.
  bool owns(std::uint64_t k) const { return k % static_cast<std::uint64_t>(count) == static_cast<std::uint64_t>(index - 1); }
  /// How many of the items 0..n-1 are this shard's.
  std::uint64_t share(std::uint64_t n) const;
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
  bool operator==(const Shard& o) const { return index == o.index && count == o.count; }
};

/// The largest N of --shard i/N.
constexpr int kMaxShards = 100000;

/// Parses "i/N" (1 <= i <= N <= kMaxShards). Throws InputError naming `field`.
Shard parseShard(const std::string& text, const std::string& field = "--shard");

}  // namespace mbm
