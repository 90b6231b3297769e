// Shared by the libFuzzer harnesses: the input as a file (for parsers that read files), and
// the contract every harness checks: bad input may only end in InputError. Anything else (a
// crash, a sanitizer report, another exception escaping) is a finding.
#pragma once

#include <mbm/error.h>
#include <mbm/log.h>
#include <mbm/paths.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace mbm::fuzz {

/// The input written to a file of this process (the same path every time), with `ext`.
inline std::filesystem::path asFile(const std::uint8_t* data, std::size_t size, const std::string& ext) {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("mbm_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const auto file = dir / ("input" + ext);
  FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return file;
}

inline std::string asText(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A resolver that knows no packages: a fuzzed file can name package:// URIs, none resolve.
inline const ResourceResolver& resolver() {
  static const ResourceResolver r;
  return r;
}

/// Runs `parse`, accepting only success or InputError.
template <typename F>
int run(F&& parse) {
  static const bool quiet = (setWarningsEnabled(false), true);
  (void)quiet;
  try {
    parse();
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace mbm::fuzz
