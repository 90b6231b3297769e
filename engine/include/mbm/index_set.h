// Sets of problem numbers as users write them ("1-50", "51-100", "1-10,15,20-25"; mbm benchmark
// --problems) and a dataset's named splits ("train=80,test=20"; mbm generate --split).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mbm {

/// "1-50,60,70-80" -> the sorted numbers, each once. Throws InputError naming `field` for
/// malformed text, a range whose start is past its end, numbers below 1 or above `max_index`.
std::vector<int> parseIndexRanges(const std::string& text, const std::string& field, int max_index);

/// The shortest range text of sorted numbers: {1,2,3,5} -> "1-3,5".
std::string indexRangesText(const std::vector<int>& sorted);

/// A dataset's splits: names with percentages that sum to 100, in order; problem k of a dataset
/// of n problems is in the first split whose cumulative share reaches k (splitRanges).
using Splits = std::vector<std::pair<std::string, int>>;
/// "train=80,test=20". Names: letters, digits, '_' (not all digits); shares: 1..100, summing to
/// 100. Throws InputError naming `field`.
Splits parseSplits(const std::string& text, const std::string& field);
/// "train=80,test=20".
std::string splitsText(const Splits& splits);
/// Per split, its problems of 1..n: split i gets (round(n * c_{i-1} / 100), round(n * c_i / 100)]
/// with c_i the cumulative share.
std::vector<std::vector<int>> splitRanges(const Splits& splits, int n);

}  // namespace mbm
