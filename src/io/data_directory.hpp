#pragma once
// Internal: where the library finds its data (vehicle profiles, the report's page template), relative to the
// shared library itself, so that an installed or relocated copy finds its own share/ and never the source tree.

#include <string>
#include <vector>

namespace arena {

/// The candidate data folders, in order: $ARENA_DATA_DIR when set (and then only it); <libdir>/<ARENA_LIBDIR_TO_DATADIR>
/// (an install: <prefix>/lib/…/libarena.so next to <prefix>/share/arena); <libdir>/share/arena (the build tree,
/// where the build stages share/ and the report template beside libarena.so).
std::vector<std::string> dataDirectories();

}  // namespace arena
