#include <mbm/shard.h>

#include <mbm/error.h>

#include <charconv>

namespace mbm {

std::uint64_t Shard::share(std::uint64_t n) const {
  const auto c = static_cast<std::uint64_t>(count), i = static_cast<std::uint64_t>(index - 1);
  return n / c + (i < n % c ? 1 : 0);
}

Shard parseShard(const std::string& text, const std::string& field) {
  const auto expected = [&](const std::string& why) {
    return InputError(field, "", "'" + text + "': " + why);
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw expected("expected i/N, e.g. 2/8 (shard 2 of 8)");
  auto number = [&](const std::string& part, const char* what) {
    int v = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size())
      throw expected(std::string("expected i/N with whole numbers, ") + what + " is '" + part + "'");
    return v;
  };
  Shard s;
  s.index = number(text.substr(0, slash), "i");
  s.count = number(text.substr(slash + 1), "N");
  if (s.count < 1 || s.count > kMaxShards)
    throw expected("expected N from 1 to " + std::to_string(kMaxShards));
  if (s.index < 1 || s.index > s.count) throw expected("expected i from 1 to N = " + std::to_string(s.count));
  return s;
}

}  // namespace mbm
