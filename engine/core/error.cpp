#include <mbm/error.h>

#include <cstdio>
#include <cstdlib>

namespace mbm {

std::string joinParts(const std::string& file, const std::string& field,
                      const std::string& message) {
  std::string out;
  if (!file.empty()) out += file + ": ";
  if (!field.empty()) out += field + ": ";
  return out + message;
}

InputError::InputError(const std::string& file, const std::string& field,
                       const std::string& message)
    : std::runtime_error(joinParts(file, field, message)) {}

void assertionFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "mbm: internal error: assertion '%s' failed at %s:%d\n", condition, file,
               line);
  std::abort();
}

}  // namespace mbm
