// Resource resolution: package://NAME/rest URIs, file:// URIs and relative paths.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mbm {

/// Resolves resource names to files. Immutable once built; safe to share between threads.
///
/// A `package://NAME/rest` URI resolves to DIR/NAME/rest for the first DIR in the search
/// path where that file exists. The search path is, in order: folders added with
/// addSearchPath() (e.g. from --packages), then the colon-separated folders of
/// MBM_PACKAGE_PATH. `package://mbm/rest` also resolves against the project's own data
/// (the folder holding assets/ and configs/). A relative path resolves against the folder of
/// the file that names it; `file://` URIs are plain paths.
class ResourceResolver {
 public:
  /// A resolver with the MBM_PACKAGE_PATH folders and the built-in asset folders.
  static ResourceResolver fromEnvironment();

  /// Puts DIR in front of the search path (later calls go further in front).
  void addSearchPath(const std::filesystem::path& dir);

  /// The search path, in lookup order.
  const std::vector<std::filesystem::path>& searchPath() const { return search_path_; }

  /// Resolves `uri` named in `referring_file` (may be empty: then relative paths resolve
  /// against the current directory). Throws InputError naming the referring file, the URI
  /// and every place tried when nothing exists there.
  std::filesystem::path resolve(const std::string& uri,
                                const std::filesystem::path& referring_file = {}) const;

  /// Like resolve() but returns an empty path instead of throwing.
  std::filesystem::path tryResolve(const std::string& uri,
                                   const std::filesystem::path& referring_file = {},
                                   std::vector<std::filesystem::path>* tried = nullptr) const;

 private:
  std::vector<std::filesystem::path> search_path_;
};

/// The folder holding mbm's built-in assets: DATA/assets where DATA is $MBM_DATA_DIR, the
/// install prefix's share/mbm (found from the executable's location), or the source tree.
std::filesystem::path builtinAssetsDir();

/// The folder holding mbm's built-in configs (configs/), found like builtinAssetsDir().
std::filesystem::path builtinConfigsDir();

/// Reads a whole text file. Throws InputError("FILE: cannot read: REASON").
std::string readTextFile(const std::filesystem::path& file);

/// Writes `content` to `file` atomically: to a temporary name beside it, then renamed.
/// Throws InputError when the folder is not writable.
void writeFileAtomic(const std::filesystem::path& file, const std::string& content);
/// Removes, in `dir` (not below it), the temporaries writeFileAtomic left when its process was
/// killed before renaming them ("NAME.tmpPID_N" whose process PID no longer runs); a live
/// writer's are kept. Returns how many it removed.
std::size_t removeStaleTemporaries(const std::filesystem::path& dir);

}  // namespace mbm
