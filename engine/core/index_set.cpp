#include <mbm/index_set.h>

#include <mbm/error.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

namespace mbm {

namespace {

std::vector<std::string> splitOn(const std::string& text, char c) {
  std::vector<std::string> out;
  std::string item;
  std::stringstream in(text);
  while (std::getline(in, item, c)) out.push_back(item);
  if (!text.empty() && text.back() == c) out.emplace_back();
  return out;
}

bool wholeNumber(const std::string& s, int& v) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && ec == std::errc() && end == s.data() + s.size() && s[0] != '-' && s[0] != '+';
}

}  // namespace

std::vector<int> parseIndexRanges(const std::string& text, const std::string& field, int max_index) {
  const auto bad = [&](const std::string& why) { return InputError(field, "", "'" + text + "': " + why); };
  if (text.empty()) throw bad("expected problem numbers, e.g. 1-50 or 1-10,15,20-25");
  std::vector<int> out;
  for (const std::string& part : splitOn(text, ',')) {
    const auto dash = part.find('-');
    int a = 0, b = 0;
    if (dash == std::string::npos) {
      if (!wholeNumber(part, a)) throw bad("expected a number or a range A-B, got '" + part + "'");
      b = a;
    } else if (!wholeNumber(part.substr(0, dash), a) || !wholeNumber(part.substr(dash + 1), b)) {
      throw bad("expected a range A-B of whole numbers, got '" + part + "'");
    }
    if (a > b) throw bad("the range " + part + " starts past its end");
    if (a < 1) throw bad("problems are numbered from 1");
    if (b > max_index)
      throw bad(std::to_string(b) + " is past the dataset's last problem (" + std::to_string(max_index) + ")");
    for (int k = a; k <= b; ++k) out.push_back(k);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string indexRangesText(const std::vector<int>& sorted) {
  std::string out;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j + 1 < sorted.size() && sorted[j + 1] == sorted[j] + 1) ++j;
    out += (out.empty() ? "" : ",") + std::to_string(sorted[i]);
    if (j > i) out += "-" + std::to_string(sorted[j]);
    i = j + 1;
  }
  return out;
}

Splits parseSplits(const std::string& text, const std::string& field) {
  const auto bad = [&](const std::string& why) { return InputError(field, "", "'" + text + "': " + why); };
  Splits out;
  int sum = 0;
  for (const std::string& part : splitOn(text, ',')) {
    const auto eq = part.find('=');
    if (eq == std::string::npos) throw bad("expected NAME=PERCENT pairs, e.g. train=80,test=20");
    const std::string name = part.substr(0, eq);
    const bool word = !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
      return std::isalnum(c) || c == '_';
    }) && !std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isdigit(c); });
    if (!word) throw bad("expected a split name of letters, digits and '_', got '" + name + "'");
    for (const auto& [n, s] : out)
      if (n == name) throw bad("split '" + name + "' given twice");
    int share = 0;
    if (!wholeNumber(part.substr(eq + 1), share) || share < 1 || share > 100)
      throw bad("expected a percentage from 1 to 100 for '" + name + "', got '" + part.substr(eq + 1) + "'");
    sum += share;
    out.emplace_back(name, share);
  }
  if (sum != 100) throw bad("the percentages sum to " + std::to_string(sum) + ", expected 100");
  return out;
}

std::string splitsText(const Splits& splits) {
  std::string out;
  for (const auto& [name, share] : splits) out += (out.empty() ? "" : ",") + name + "=" + std::to_string(share);
  return out;
}

std::vector<std::vector<int>> splitRanges(const Splits& splits, int n) {
  std::vector<std::vector<int>> out;
  int cumulative = 0;
  int previous = 0;
  for (const auto& [name, share] : splits) {
    cumulative += share;
    const int last = static_cast<int>(std::lround(static_cast<double>(n) * cumulative / 100.0));
    std::vector<int> r;
    for (int k = previous + 1; k <= last; ++k) r.push_back(k);
    out.push_back(std::move(r));
    previous = last;
  }
  return out;
}

}  // namespace mbm
