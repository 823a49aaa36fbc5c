// The run header: where and how a bench run was made, recorded with every results set so that two
// runs can be compared knowing whether code, build, machine or corpus changed.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bench/results/results.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {

/// `git rev-parse --short HEAD` in `source_dir`, plus "-dirty" when a tracked file differs from
/// it (`git status --porcelain --untracked-files=no` lists anything; untracked files are
/// ignored); "unknown" when git or the repository is absent.
std::string gitRevision(const std::filesystem::path& source_dir);

/// The "model name" of the first processor in /proc/cpuinfo, plus the number of logical CPUs,
/// e.g. "AMD EPYC 7B13 (2 logical CPUs)"; "unknown" when not available.
std::string cpuDescription();

/// Current UTC time as ISO 8601, e.g. "2025-03-14T09:26:53Z".
std::string currentDateUtc();

/// This process's command line from /proc/self/cmdline, arguments separated by spaces (quoted
/// when they hold a space or a quote); `fallback` when it cannot be read.
std::string currentCommandLine(const std::string& fallback);

/// Header for a run made now from this build: tool version, git revision of the compiled
/// source tree (SMOOTHBENCH_SOURCE_DIR), build type and compiler as compiled in, CPU, date.
/// The caller fills corpus_version, command_line, timing_method and shard.
RunHeader makeRunHeader();

/// The header's solver list: the registry's solvers in registration order, only those named in
/// `selected` when it is not empty, each with capabilities().minimizes.
std::vector<RunHeader::SolverEntry> selectedSolverEntries(const SolverRegistry& registry,
                                                          const std::vector<std::string>& selected);

}  // namespace smoothbench
