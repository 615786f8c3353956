#include "io/data_directory.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

namespace arena {

std::vector<std::string> dataDirectories() {
  if (const char* env = std::getenv("ARENA_DATA_DIR"); env && *env) return {env};
  Dl_info info{};
  // The file this function was loaded from: libarena.so (or the executable, were the library linked statically).
  if (dladdr(reinterpret_cast<void*>(&dataDirectories), &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  std::filesystem::path library = std::filesystem::canonical(info.dli_fname, ec);
  if (ec) library = info.dli_fname;
  const std::filesystem::path libdir = library.parent_path();
  return {(libdir / ARENA_LIBDIR_TO_DATADIR).lexically_normal().string(), (libdir / "share" / "arena").string()};
}

}  // namespace arena
