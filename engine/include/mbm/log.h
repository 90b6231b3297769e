// Warnings and notes go to stderr, one line each, so that stdout stays machine-readable
// (mbm check --json). Thread-safe.
#pragma once

#include <string>

namespace mbm {

/// Prints "mbm: warning: MESSAGE" to stderr.
void warn(const std::string& message);

/// Like warn(), but prints a given key only once per process (e.g. "joint outside limits").
void warnOnce(const std::string& key, const std::string& message);

/// Silences (or re-enables) warnings, e.g. in tests that provoke them on purpose.
void setWarningsEnabled(bool enabled);

/// Number of warnings printed (or suppressed) so far; lets tests assert a warning happened.
int warningCount();

}  // namespace mbm
