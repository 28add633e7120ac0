#include "manava/core/file_io.h"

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

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("MANAVA_DATA"); env && *env) return env;
  return MANAVA_DATA_DIR;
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
