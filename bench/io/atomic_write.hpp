// Writing output files so that an interrupted run never leaves a half-written file over a good one:
// the content goes to a temporary file in the same directory, which is then renamed over the
// target (rename within one file system replaces the target atomically on POSIX).
#pragma once

#include <filesystem>
#include <string_view>

#include "solvers/expected.hpp"

namespace smoothbench {

/// Writes `content` to `file` atomically, creating missing parent directories. On failure the
/// previous file (if any) is untouched and the temporary file is removed; the message names the
/// file and the system error.
Status writeFileAtomically(const std::filesystem::path& file, std::string_view content);

/// The whole content of `file`, or an error naming it.
Expected<std::string> readWholeFile(const std::filesystem::path& file);

}  // namespace smoothbench
