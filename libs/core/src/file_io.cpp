#include "manava/core/file_io.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "manava/core/error.h"
#include "manava/core/file_checks.h"
#include "manava_build_paths.h"  // MANAVA_DATA_DIR and friends (generated)

namespace manava {

namespace fs = std::filesystem;

namespace {

std::string kindOf(const struct stat& st) {
  if (S_ISREG(st.st_mode)) return "a regular file";
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISFIFO(st.st_mode)) return "a pipe";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "a special file";
}

[[noreturn]] void refuseInput(const fs::path& path, const std::string& got) {
  throw InputError(InputIssue{{path.string(), 0, 0}, "", "a readable file", got});
}

[[noreturn]] void refuseOutput(const fs::path& path, const std::string& option, const std::string& expected,
                               const std::string& got) {
  throw InputError(InputIssue{{"command line", 0, 0}, option, expected, "'" + path.string() + "' (" + got + ")"});
}

/// Whether the process may create files in `dir` (an existing directory). access() is not enough:
/// root passes every permission check, yet /proc or a read-only mount refuse files, so a probe
/// file is created and removed at once.
bool canCreateIn(const fs::path& dir) {
  const fs::path probe = dir / (".manava-probe-" + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return errno == EEXIST;
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
}

/// Writes all of `content` to `fd`; false on any short or failed write.
bool writeAll(int fd, const std::string& content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

[[noreturn]] void writeFailed(const fs::path& path, int err) {
  throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(err));
}

}  // namespace

std::string describeFileKind(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return "no such file";
    if (errno == ENOTDIR) return "no such file (a parent is not a directory)";
    return std::strerror(errno);
  }
  return kindOf(st);
}

std::string readTextFile(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) refuseInput(path, describeFileKind(path));
  // Regular files and pipes (`<(cmd)`) are read; a directory or a device (/dev/zero) would give
  // nothing or never end.
  if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode)) refuseInput(path, kindOf(st));
  if (S_ISREG(st.st_mode) && static_cast<std::size_t>(st.st_size) > kMaxInputFileBytes) {
    refuseInput(path, "a file of " + std::to_string(st.st_size) + " bytes (at most " +
                          std::to_string(kMaxInputFileBytes) + " are read)");
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) refuseInput(path, std::string("cannot open it (") + std::strerror(errno) + ")");
  std::string out;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      refuseInput(path, std::string("a read error (") + std::strerror(err) + ")");
    }
    if (n == 0) break;
    out.append(buf, static_cast<std::size_t>(n));
    if (out.size() > kMaxInputFileBytes) {
      ::close(fd);
      refuseInput(path, "more than " + std::to_string(kMaxInputFileBytes) + " bytes");
    }
  }
  ::close(fd);
  return out;
}

void checkOutputFile(const fs::path& path, const std::string& option) {
  if (path.empty()) refuseOutput(path, option, "a file name", "empty");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) refuseOutput(path, option, "a file to write", "a directory");
    if (!S_ISREG(st.st_mode)) {
      // A device or pipe is written directly; it must accept writing.
      if (::access(path.c_str(), W_OK) != 0) refuseOutput(path, option, "a writable file", kindOf(st) + ", read-only");
      return;
    }
  }
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  struct stat pst {};
  if (::stat(parent.c_str(), &pst) != 0)
    refuseOutput(path, option, "a file in an existing directory", "its directory does not exist");
  if (!S_ISDIR(pst.st_mode))
    refuseOutput(path, option, "a file in an existing directory", "'" + parent.string() + "' is " + kindOf(pst));
  if (!canCreateIn(parent))
    refuseOutput(path, option, "a file in a writable directory", "'" + parent.string() + "' refuses new files");
}

void checkOutputDir(const fs::path& dir, const std::string& option) {
  if (dir.empty()) refuseOutput(dir, option, "a directory name", "empty");
  struct stat st {};
  if (::stat(dir.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) refuseOutput(dir, option, "a directory", kindOf(st));
    if (!canCreateIn(dir)) refuseOutput(dir, option, "a writable directory", "it refuses new files");
    return;
  }
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  struct stat pst {};
  if (::stat(parent.c_str(), &pst) != 0 || !S_ISDIR(pst.st_mode))
    refuseOutput(dir, option, "a directory whose parent exists", "no directory '" + parent.string() + "'");
  if (!canCreateIn(parent))
    refuseOutput(dir, option, "a directory that can be created", "'" + parent.string() + "' refuses new files");
}

void writeFileAtomic(const fs::path& path, const std::string& content) {
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) throw std::runtime_error("cannot write " + path.string() + ": a directory");
  if (exists && !S_ISREG(st.st_mode)) {
    // Never rename onto a device or pipe: that would replace /dev/null with a regular file.
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) writeFailed(path, errno);
    const bool ok = writeAll(fd, content);
    const int err = errno;
    if (::close(fd) != 0 || !ok) writeFailed(path, ok ? errno : err);
    return;
  }
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  const fs::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) writeFailed(tmp, errno);
  const bool ok = writeAll(fd, content);
  const int err = errno;
  if (::close(fd) != 0 || !ok) {
    const int e = ok ? errno : err;
    ::unlink(tmp.c_str());
    writeFailed(path, e);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    writeFailed(path, e);
  }
}

bool flushStdout() { return std::fflush(stdout) == 0 && !std::ferror(stdout); }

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

fs::path sharedDataDir() {
  fs::path p;
  if (const char* env = std::getenv("MANAVA_SHARED"); env && *env) {
    p = env;
  } else {
    p = fs::path(MANAVA_SHARED_DIR) / "data";
  }
  std::error_code ec;
  return fs::is_directory(p, ec) ? p : fs::path{};
}

}  // namespace manava
