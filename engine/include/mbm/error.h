// Errors in mbm come in three kinds (see docs/ARCHITECTURE.md):
//  - bugs in our code: MBM_ASSERT, which names the condition, file and line;
//  - bad input (a file, a field, a flag): mbm::InputError, thrown at a loader boundary,
//    whose message names the file, the field, what was expected and what was found;
//  - expected outcomes (a state in collision, no IK solution): values in results.
#pragma once

#include <stdexcept>
#include <string>

namespace mbm {

/// Bad input: a file, a field or a flag. what() is one line of the form
/// "FILE: FIELD: expected ..., got ..." (FIELD may be empty). The CLI prints it and exits 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  /// Builds "file: field: message" (parts that are empty are left out).
  InputError(const std::string& file, const std::string& field, const std::string& message);
};

/// "file: field: message", leaving out the parts that are empty (for errors and warnings).
std::string joinParts(const std::string& file, const std::string& field, const std::string& message);

/// Reports a violated internal invariant and aborts.
[[noreturn]] void assertionFailed(const char* condition, const char* file, int line);

}  // namespace mbm

#define MBM_ASSERT(cond) \
  ((cond) ? static_cast<void>(0) : ::mbm::assertionFailed(#cond, __FILE__, __LINE__))
