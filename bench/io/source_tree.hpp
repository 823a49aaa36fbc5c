// Locating the data files of this build: the default corpus, tables and the like live in the
// source tree the build was configured from (kSourceDirectory), or, when the binary runs elsewhere,
// relative to the working directory.
#pragma once

#include <filesystem>

namespace smoothbench {

/// <source dir>/<relative> when that directory exists, else <relative> itself (so a copied binary
/// run from a checkout still finds ./data/...).
std::filesystem::path inSourceTree(const std::filesystem::path& relative);

}  // namespace smoothbench
