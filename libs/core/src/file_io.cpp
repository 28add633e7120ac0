#include "manava/core/file_io.h"

#include <dlfcn.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "manava/core/error.h"
#include "manava_build_paths.h"  // MANAVA_DATA_DIR and friends (generated)

namespace manava {

std::string readTextFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(InputIssue{{path.string(), 0, 0}, "", "a readable file", "cannot open it"});
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeFileAtomic(const std::filesystem::path& path, const std::string& content) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << content;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot rename to " + path.string());
  }
}

namespace detail {
// Defined by the data-location library that comes with manava::core (cmake/manava.cmake): the
// source tree's data/ in a build tree, the install's share/manava/data once installed.
const char* defaultDataDirectory();
}  // namespace detail

namespace {

std::filesystem::path& dataDirOverride() {
  static std::filesystem::path p;
  return p;
}

// The file (executable, shared library, Python module) holding this code.
std::filesystem::path thisBinary() {
  Dl_info info{};
  std::error_code ec;
  if (dladdr(reinterpret_cast<void*>(&thisBinary), &info) != 0 && info.dli_fname && *info.dli_fname) {
    const std::filesystem::path p(info.dli_fname);
    if (p.is_absolute()) return std::filesystem::weakly_canonical(p, ec);
  }
  return std::filesystem::read_symlink("/proc/self/exe", ec);  // the main program (argv[0] may be relative)
}

// An installed tree: <prefix>/share/manava/data beside a binary under <prefix> (bin/, lib/,
// lib/python3.x/dist-packages/manava/).
std::filesystem::path installedBeside(const std::filesystem::path& binary) {
  std::error_code ec;
  std::filesystem::path dir = binary.parent_path();
  for (int up = 0; up < 5 && !dir.empty(); ++up) {
    const std::filesystem::path candidate = dir / MANAVA_INSTALL_DATA_SUBDIR;
    if (std::filesystem::is_directory(candidate / "scenes", ec)) return candidate;
    if (dir == dir.parent_path()) break;
    dir = dir.parent_path();
  }
  return {};
}

}  // namespace

void setDataDir(const std::filesystem::path& dir) { dataDirOverride() = dir; }

std::filesystem::path dataDir() {
  if (!dataDirOverride().empty()) return dataDirOverride();
  if (const char* env = std::getenv("MANAVA_DATA"); env && *env) return env;
  static const std::filesystem::path found = [] {
    std::filesystem::path beside = installedBeside(thisBinary());
    return beside.empty() ? std::filesystem::path(detail::defaultDataDirectory()) : beside;
  }();
  return found;
}

std::filesystem::path sharedDataDir() {
  std::filesystem::path p;
  if (const char* env = std::getenv("MANAVA_SHARED"); env && *env) {
    p = env;
  } else {
    p = std::filesystem::path(MANAVA_SHARED_DIR) / "data";
  }
  std::error_code ec;
  return std::filesystem::is_directory(p, ec) ? p : std::filesystem::path{};
}

}  // namespace manava
