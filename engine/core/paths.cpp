#include <mbm/error.h>
#include <mbm/limits.h>
#include <mbm/paths.h>

#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;

namespace mbm {

namespace {

// The folder that holds assets/ and configs/: MBM_DATA_DIR; the share/mbm beside the
// executable's bin/ (the installed mbm); the source tree the library was built from, while it
// exists (so the build tree's programs never read a stale install); the share/mbm of the
// configured install prefix (a user program linked against the installed library).
fs::path builtinRoot() {
  if (const char* env = std::getenv("MBM_DATA_DIR"); env && *env) return fs::path(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "mbm";
    if (fs::exists(installed / "assets", ec)) return installed;
  }
#ifdef MBM_SOURCE_DIR
  if (fs::exists(fs::path(MBM_SOURCE_DIR) / "assets", ec)) return fs::path(MBM_SOURCE_DIR);
#endif
#ifdef MBM_INSTALL_DATA_DIR
  if (fs::exists(fs::path(MBM_INSTALL_DATA_DIR) / "assets", ec)) return fs::path(MBM_INSTALL_DATA_DIR);
#endif
#ifdef MBM_SOURCE_DIR
  return fs::path(MBM_SOURCE_DIR);  // missing files are then reported with this path
#else
  return fs::current_path();
#endif
}

std::vector<fs::path> splitPathList(const std::string& list) {
  std::vector<fs::path> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ':'))
    if (!item.empty()) out.emplace_back(item);
  return out;
}

}  // namespace

fs::path builtinAssetsDir() { return builtinRoot() / "assets"; }
fs::path builtinConfigsDir() { return builtinRoot() / "configs"; }

ResourceResolver ResourceResolver::fromEnvironment() {
  ResourceResolver r;
  if (const char* env = std::getenv("MBM_PACKAGE_PATH"); env && *env)
    r.search_path_ = splitPathList(env);
  return r;
}

void ResourceResolver::addSearchPath(const fs::path& dir) {
  search_path_.insert(search_path_.begin(), dir);
}

fs::path ResourceResolver::tryResolve(const std::string& uri, const fs::path& referring_file,
                                      std::vector<fs::path>* tried) const {
  std::error_code ec;
  auto check = [&](const fs::path& p) -> bool {
    if (tried) tried->push_back(p);
    return fs::is_regular_file(p, ec);
  };
  const std::string pkg_prefix = "package://";
  const std::string file_prefix = "file://";
  if (uri.rfind(pkg_prefix, 0) == 0) {
    const std::string rest = uri.substr(pkg_prefix.size());
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string tail = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
    for (const auto& dir : search_path_) {
      const fs::path p = dir / name / tail;
      if (check(p)) return p;
    }
    // package://mbm/... names the project's own data (assets/, configs/).
    if (name == "mbm") {
      const fs::path p = builtinRoot() / tail;
      if (check(p)) return p;
    }
    return {};
  }
  fs::path p = uri.rfind(file_prefix, 0) == 0 ? fs::path(uri.substr(file_prefix.size()))
                                              : fs::path(uri);
  if (p.is_relative() && !referring_file.empty()) p = referring_file.parent_path() / p;
  if (check(p)) return p;
  return {};
}

fs::path ResourceResolver::resolve(const std::string& uri, const fs::path& referring_file) const {
  std::vector<fs::path> tried;
  fs::path p = tryResolve(uri, referring_file, &tried);
  if (!p.empty()) return p;
  std::string msg = "cannot resolve '" + uri + "'";
  if (uri.rfind("package://", 0) == 0 && search_path_.empty())
    msg += " (no package folders: set MBM_PACKAGE_PATH or pass --packages)";
  msg += "; tried:";
  if (tried.empty()) msg += " nothing";
  for (std::size_t i = 0; i < tried.size(); ++i) msg += (i ? ", " : " ") + tried[i].string();
  throw InputError(referring_file.string(), "", msg);
}

std::string readTextFile(const fs::path& file) {
  // A folder opens as a stream that reads nothing, and a huge file would be read whole.
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw InputError(file.string(), "", "is a folder, expected a file");
  if (const auto bytes = fs::file_size(file, ec); !ec)
    limits::checkAtMost(file.string(), "", bytes, limits::kMaxFileBytes, "bytes", "MBM_MAX_FILE_BYTES");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "cannot read the file (missing or unreadable)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeFileAtomic(const fs::path& file, const std::string& content) {
  std::error_code ec;
  if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
  // A unique temporary name beside the target, so that concurrent writers never collide.
  std::random_device rd;
  const fs::path tmp = file.string() + ".tmp" + std::to_string(::getpid()) + "_" +
                       std::to_string(rd());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(file.string(), "", "cannot write (folder missing or read-only)");
    out << content;
    out.flush();
    if (!out) {
      fs::remove(tmp, ec);
      throw InputError(file.string(), "", "write failed (disk full?)");
    }
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(file.string(), "", "cannot rename the temporary file into place");
  }
}

std::size_t removeStaleTemporaries(const fs::path& dir) {
  std::size_t removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const std::size_t at = name.rfind(".tmp");
    if (at == std::string::npos || !entry.is_regular_file(ec)) continue;
    const std::string tail = name.substr(at + 4);  // PID_N
    const std::size_t bar = tail.find('_');
    if (bar == 0 || bar == std::string::npos || bar + 1 == tail.size() ||
        tail.find_first_not_of("0123456789_") != std::string::npos || tail.find('_', bar + 1) != std::string::npos)
      continue;
    const long pid = std::stol(tail.substr(0, bar));
    if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)) continue;  // its writer may still run
    if (fs::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

}  // namespace mbm
