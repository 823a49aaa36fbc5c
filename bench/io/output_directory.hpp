// Writing a set of files into an output directory that the tool owns only in part: the files it
// wrote there before are listed in a manifest, so that a new set replaces exactly them (figures
// of an earlier run do not linger beside a new report) and nothing else is ever removed.
//
// The manifest is `<dir>/.smoothbench-manifest`: one relative path per line ("/"-separated, no
// "." or ".." parts), sorted. writeOutputDirectory:
//   1. reads the old manifest (absent: nothing was written before; a line that is not a plain
//      relative path is ignored, never followed);
//   2. writes the manifest as old ∪ new, so that an interruption leaves every file of ours listed;
//   3. writes every file atomically (bench/io/atomic_write.hpp), in the given order;
//   4. removes the files of the old manifest that the new set does not hold (regular files only;
//      folders left empty by that are removed too, up to `dir`);
//   5. writes the manifest as the new set.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "solvers/expected.hpp"

namespace smoothbench {

inline constexpr std::string_view kOutputManifestName = ".smoothbench-manifest";

struct OutputFile {
  std::filesystem::path relative;  // inside the output directory, e.g. "figures/a.svg"
  std::string content;
};

/// Writes `files` into `dir` (created when missing) as described above. Paths in `keep` (e.g.
/// the results files when only the report is rewritten) are neither removed nor dropped from the
/// manifest. The first failure is returned with the file named; files already replaced stay
/// replaced.
Status writeOutputDirectory(const std::filesystem::path& dir, const std::vector<OutputFile>& files,
                            const std::vector<std::string>& keep = {});

/// The paths listed in `dir`'s manifest (empty when there is none).
std::vector<std::string> readOutputManifest(const std::filesystem::path& dir);

}  // namespace smoothbench
