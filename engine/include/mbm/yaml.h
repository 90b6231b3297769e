// Strict YAML reading with error messages that name the file and the field.
//
//   Yaml doc = Yaml::loadFile("scene0003.yaml");
//   double r = doc["world"]["collision_objects"][2]["primitives"][0]["dimensions"][1].asDouble();
//   // on a wrong type: InputError "scene0003.yaml: world.collision_objects[2]...: expected a
//   // number, got 'abc'"
//
// Unknown keys are warnings (warnUnknownKeys), missing required keys and wrong types errors.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace mbm {

/// A YAML node that knows the file it came from and its field path in that file.
/// Cheap to copy (yaml-cpp nodes are handles).
class Yaml {
 public:
  /// Parses a file. Throws InputError("FILE: cannot read" / "FILE:LINE:COL: malformed YAML: ...").
  static Yaml loadFile(const std::filesystem::path& file);
  /// Parses text; `name` stands for the file name in messages.
  static Yaml loadString(const std::string& text, const std::string& name);

  Yaml() = default;
  Yaml(YAML::Node node, std::string file, std::string field)
      : node_(std::move(node)), file_(std::move(file)), field_(std::move(field)) {}

  /// Child by key; an undefined node when absent (check with defined()). Throws if this is
  /// defined but not a map.
  Yaml operator[](const std::string& key) const;
  /// Element of a sequence. Throws if this is not a sequence or i is out of range.
  Yaml operator[](std::size_t i) const;
  /// Child by key; throws InputError "FILE: FIELD.key: missing (expected ...)" when absent.
  Yaml required(const std::string& key, const std::string& expected = "a value") const;

  // (An absent key of a const yaml-cpp map is an invalid node whose Is*() throw: IsDefined()
  // first, always.)
  bool defined() const { return node_.IsDefined() && !node_.IsNull(); }
  bool isMap() const { return node_.IsDefined() && node_.IsMap(); }
  bool isSequence() const { return node_.IsDefined() && node_.IsSequence(); }
  bool isScalar() const { return node_.IsDefined() && node_.IsScalar(); }
  bool has(const std::string& key) const;
  /// Number of elements of a sequence (0 when undefined). Throws if not a sequence.
  std::size_t size() const;
  /// Keys of a map in file order (empty when undefined). Throws if not a map.
  std::vector<std::string> keys() const;

  double asDouble() const;
  int asInt() const;
  bool asBool() const;
  std::string asString() const;
  /// A sequence of finite numbers (NaN and infinity are refused); when `n` is given it must
  /// have exactly n elements.
  std::vector<double> asDoubles(int n = -1) const;
  std::vector<std::string> asStrings() const;
  /// A whole number >= 0 that fits 64 bits (seeds).
  std::uint64_t asUInt64() const;

  double asDouble(double fallback) const { return defined() ? asDouble() : fallback; }
  int asInt(int fallback) const { return defined() ? asInt() : fallback; }
  bool asBool(bool fallback) const { return defined() ? asBool() : fallback; }
  std::string asString(const std::string& fallback) const {
    return defined() ? asString() : fallback;
  }

  /// Warns once per key of this map that is not in `known`, naming file and field.
  void warnUnknownKeys(std::initializer_list<const char*> known) const;

  /// Throws InputError "FILE: FIELD: MESSAGE".
  [[noreturn]] void fail(const std::string& message) const;
  /// Throws InputError "FILE: FIELD: expected EXPECTED, got FOUND".
  [[noreturn]] void failExpected(const std::string& expected) const;

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const YAML::Node& node() const { return node_; }
  /// The folder relative paths in this file resolve against.
  std::filesystem::path filePath() const { return file_; }

 private:
  std::string describe() const;  // what was found, for messages
  YAML::Node node_;
  std::string file_;
  std::string field_;
};

}  // namespace mbm
