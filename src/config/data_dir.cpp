#include <cstdlib>
#include <string>
#include <system_error>

#include <fictel/config/config.h>
#include <fictel/config/data_dir.h>

namespace fictel::config {
namespace {

namespace fs = std::filesystem;

bool holdsData(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "configs" / "gains.yaml", ec);
}

// `inner` is `outer` or below it (both canonical).
bool isWithin(const fs::path& inner, const fs::path& outer) {
  const fs::path rel = inner.lexically_relative(outer);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

fs::path dataDir() {
  if (const char* env = std::getenv("FICTEL_DATA_DIR"); env != nullptr && *env != '\0') {
    const fs::path dir = fs::absolute(env);
    if (!holdsData(dir)) {
      throw ConfigError("FICTEL_DATA_DIR='" + std::string(env) +
                        "' holds no fictel data (no configs/gains.yaml in '" + dir.string() + "')");
    }
    return dir;
  }
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  if (ec) {
    throw ConfigError("cannot find fictel's data directory: /proc/self/exe is unreadable (" +
                      ec.message() + "); set FICTEL_DATA_DIR");
  }
  const fs::path installed = (exe.parent_path() / ".." / "share" / "fictel").lexically_normal();
  if (holdsData(installed)) return installed;
  // Developers run the binaries where they were built; their data is the source tree's.
  const fs::path build_dir = fs::weakly_canonical(FICTEL_BUILD_DIR, ec);
  if (!ec && isWithin(exe, build_dir) && holdsData(FICTEL_SOURCE_DIR)) return FICTEL_SOURCE_DIR;
  throw ConfigError("cannot find fictel's data directory (configs/, models/): no '" +
                    installed.string() + "' beside the executable " + exe.string() +
                    "; install fictel (cmake --install) or set FICTEL_DATA_DIR");
}

}  // namespace fictel::config
