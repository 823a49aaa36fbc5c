#include "bench/run/run_header.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "bench/build_info.hpp"

namespace smoothbench {
namespace {

// Quotes a path for /bin/sh: single quotes, with embedded single quotes closed and escaped.
std::string shellQuote(const std::string& text) {
  std::string out = "'";
  for (char ch : text) {
    if (ch == '\'') {
      out += "'\\''";
    } else {
      out += ch;
    }
  }
  return out + "'";
}

// Standard output of `command` (stderr discarded), or nothing when it cannot run or fails.
std::optional<std::string> commandOutput(const std::string& command) {
  FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return std::nullopt;
  std::string output;
  char buffer[4096];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) output.append(buffer, count);
  if (::pclose(pipe) != 0) return std::nullopt;
  return output;
}

std::string trim(std::string text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

}  // namespace

std::string gitRevision(const std::filesystem::path& source_dir) {
  const std::string git = "git -C " + shellQuote(source_dir.string());
  const auto revision = commandOutput(git + " rev-parse --short HEAD");
  if (!revision || trim(*revision).empty()) return "unknown";
  std::string result = trim(*revision);
  // Tracked files only: an untracked folder (a scratch output, a build) is not a code change.
  const auto status = commandOutput(git + " status --porcelain --untracked-files=no");
  if (status && !trim(*status).empty()) result += "-dirty";
  return result;
}

std::string cpuDescription() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string model;
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) model = trim(line.substr(colon + 1));
      break;
    }
  }
  if (model.empty()) model = "unknown";
  const unsigned cpus = std::thread::hardware_concurrency();
  if (cpus > 0) model += " (" + std::to_string(cpus) + " logical CPUs)";
  return model;
}

std::string currentDateUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

std::string currentCommandLine(const std::string& fallback) {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (raw.empty()) return fallback;
  std::vector<std::string> arguments;
  for (std::size_t start = 0; start < raw.size();) {
    std::size_t end = raw.find('\0', start);
    if (end == std::string::npos) end = raw.size();
    std::string argument = raw.substr(start, end - start);
    if (arguments.empty()) {
      argument = std::filesystem::path(argument).filename().string();  // not the build path
    }
    arguments.push_back(argument.find_first_of(" '\"") == std::string::npos ? argument
                                                                            : shellQuote(argument));
    start = end + 1;
  }
  return fmt::format("{}", fmt::join(arguments, " "));
}

RunHeader makeRunHeader() {
  RunHeader header;
  header.tool_version = std::string(kToolVersion);
  header.git_revision = gitRevision(std::filesystem::path(kSourceDirectory));
  header.build_type = std::string(kBuildType);
  header.compiler = std::string(kCompiler);
  header.cpu = cpuDescription();
  header.date_utc = currentDateUtc();
  return header;
}

std::vector<RunHeader::SolverEntry> selectedSolverEntries(
    const SolverRegistry& registry, const std::vector<std::string>& selected) {
  std::vector<RunHeader::SolverEntry> entries;
  for (const Solver* solver : registry.all()) {
    const std::string name(solver->name());
    if (!selected.empty() && std::find(selected.begin(), selected.end(), name) == selected.end()) {
      continue;
    }
    entries.push_back({name, std::string(solver->capabilities().minimizes)});
  }
  return entries;
}

}  // namespace smoothbench
