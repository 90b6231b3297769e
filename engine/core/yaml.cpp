#include <mbm/error.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/yaml.h>

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

namespace mbm {

namespace {
std::string shorten(const std::string& s) {
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

std::string childField(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}
}  // namespace

namespace {
// The first byte that is not UTF-8 (or a NUL), as "LINE:COL: what"; "" when all are.
// yaml-cpp reads such bytes as U+FFFD or cuts a scalar at a NUL, without a word.
std::string badByte(const std::string& text) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    for (std::size_t k = 1; k < n; ++k)
      if (i + k >= text.size() || (static_cast<unsigned char>(text[i + k]) >> 6) != 2) n = 0;
    const std::string at = std::to_string(line) + ":" + std::to_string(col) + ": ";
    if (n == 0) return at + "a byte that is not UTF-8 (0x" + "0123456789abcdef"[c >> 4] + "0123456789abcdef"[c & 15] + ")";
    if (c == 0) return at + "a NUL byte";
    if (c == '\n') ++line, col = 0;
    i += n;
    ++col;
  }
  return "";
}
}  // namespace

Yaml Yaml::loadString(const std::string& text, const std::string& name) {
  if (const std::string bad = badByte(text); !bad.empty())
    throw InputError(name + ":" + bad + ": expected UTF-8 text");
  try {
    return Yaml(YAML::Load(text), name, "");
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": malformed YAML: nested more than " + std::to_string(e.depth() - 1) + " levels deep");
  } catch (const YAML::Exception& e) {
    std::ostringstream ss;
    ss << name << ":" << e.mark.line + 1 << ":" << e.mark.column + 1 << ": malformed YAML: "
       << e.msg;
    throw InputError(ss.str());
  }
}

Yaml Yaml::loadFile(const std::filesystem::path& file) {
  return loadString(readTextFile(file), file.string());
}

std::string Yaml::describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a list of " + std::to_string(node_.size());
  return "'" + shorten(node_.Scalar()) + "'";
}

void Yaml::fail(const std::string& message) const { throw InputError(file_, field_, message); }

void Yaml::failExpected(const std::string& expected) const {
  fail("expected " + expected + ", got " + describe());
}

Yaml Yaml::operator[](const std::string& key) const {
  const std::string f = childField(field_, key);
  if (!defined()) return Yaml(YAML::Node(YAML::NodeType::Undefined), file_, f);
  if (!isMap()) failExpected("a map with key '" + key + "'");
  return Yaml(node_[key], file_, f);
}

Yaml Yaml::operator[](std::size_t i) const {
  if (!isSequence()) failExpected("a list");
  if (i >= node_.size())
    fail("expected at least " + std::to_string(i + 1) + " elements, got " +
         std::to_string(node_.size()));
  return Yaml(node_[i], file_, field_ + "[" + std::to_string(i) + "]");
}

Yaml Yaml::required(const std::string& key, const std::string& expected) const {
  Yaml c = (*this)[key];
  if (!c.node_.IsDefined()) c.fail("missing (expected " + expected + ")");
  return c;
}

bool Yaml::has(const std::string& key) const {
  return isMap() && node_[key].IsDefined();
}

std::size_t Yaml::size() const {
  if (!defined()) return 0;
  if (!isSequence()) failExpected("a list");
  return node_.size();
}

std::vector<std::string> Yaml::keys() const {
  std::vector<std::string> out;
  if (!defined()) return out;
  if (!isMap()) failExpected("a map");
  for (const auto& kv : node_) {
    // Keys are names: a list, a map or nothing as a key (`: value`) is not one.
    if (!kv.first.IsScalar() || kv.first.Scalar().empty())
      fail("expected names as keys, got " + Yaml(kv.first, file_, field_).describe() + " as a key");
    out.push_back(kv.first.Scalar());
  }
  return out;
}

double Yaml::asDouble() const {
  if (!isScalar()) failExpected("a number");
  const std::string& s = node_.Scalar();
  // yaml-cpp accepts .inf/.nan; also accept plain numbers. Reject trailing garbage.
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  double v;
  if (YAML::convert<double>::decode(node_, v)) return v;
  failExpected("a number");
}

int Yaml::asInt() const {
  const double v = asDouble();
  if (std::floor(v) != v || std::abs(v) > 2e9) failExpected("an integer");
  return static_cast<int>(v);
}

bool Yaml::asBool() const {
  // YAML 1.1's booleans as yaml-cpp reads them (y/n, yes/no, true/false, on/off; all lower case,
  // all upper case or capitalised), here rather than through YAML::convert<bool>: its table is a
  // function-local static that ThreadSanitizer sees two loader threads race on, its guard being
  // in the uninstrumented library. And 0 or 1.
  if (isScalar()) {
    const std::string& v = node_.Scalar();
    auto all = [&](std::size_t from, auto pred) {
      return std::all_of(v.begin() + static_cast<std::ptrdiff_t>(from), v.end(),
                         [&](char c) { return pred(static_cast<unsigned char>(c)) != 0; });
    };
    const bool flexible = v.empty() || all(0, ::islower) ||
                          (std::isupper(static_cast<unsigned char>(v[0])) && (all(1, ::islower) || all(1, ::isupper)));
    std::string lower = v;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (flexible) {
      for (const char* t : {"y", "yes", "true", "on"})
        if (lower == t) return true;
      for (const char* f : {"n", "no", "false", "off"})
        if (lower == f) return false;
    }
    if (v == "0" || v == "1") return v == "1";
  }
  failExpected("true or false");
}

std::string Yaml::asString() const {
  if (!isScalar()) failExpected("a string");
  return node_.Scalar();
}

std::vector<double> Yaml::asDoubles(int n) const {
  if (!isSequence()) failExpected(n >= 0 ? "a list of " + std::to_string(n) + " numbers"
                                               : "a list of numbers");
  if (n >= 0 && static_cast<int>(node_.size()) != n)
    fail("expected " + std::to_string(n) + " numbers, got " + std::to_string(node_.size()));
  std::vector<double> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) {
    // Lists of numbers are positions, orientations and sizes: NaN or infinity is never one.
    const Yaml item = (*this)[i];
    const double v = item.asDouble();
    if (!std::isfinite(v)) item.failExpected("a finite number");
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> Yaml::asStrings() const {
  if (!isSequence()) failExpected("a list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back((*this)[i].asString());
  return out;
}

std::uint64_t Yaml::asUInt64() const {
  if (!isScalar()) failExpected("a whole number >= 0");
  const std::string& s = node_.Scalar();
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) failExpected("a whole number from 0 to 2^64 - 1");
  return v;
}

void Yaml::warnUnknownKeys(std::initializer_list<const char*> known) const {
  if (!isMap()) return;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) fail("expected names as keys, got " + Yaml(kv.first, file_, field_).describe() + " as a key");
    const std::string& k = kv.first.Scalar();
    if (std::none_of(known.begin(), known.end(), [&](const char* s) { return k == s; }))
      warnOnce(file_ + "#" + childField(field_, k),
               file_ + ": " + childField(field_, k) + ": unknown key, ignored");
  }
}

}  // namespace mbm
