#include "bench/cli/commands.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace smoothbench {
namespace {

std::vector<std::string>* captured_errors = nullptr;  // ErrorCapture's lines, if one lives

}  // namespace

ErrorCapture::ErrorCapture(std::vector<std::string>& lines) : previous_(captured_errors) {
  captured_errors = &lines;
}

ErrorCapture::~ErrorCapture() {
  captured_errors = previous_;
}

void reportError(std::string_view command, std::string_view message) {
  std::string line = "smoothbench";
  if (!command.empty()) {
    line.push_back(' ');
    line.append(command);
  }
  line.append(": ");
  for (char c : message) line += (c == '\n' || c == '\r') ? ' ' : c;
  std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
  if (captured_errors != nullptr) captured_errors->push_back(std::move(line));
}

namespace {

// Levenshtein distance, two rows.
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

}  // namespace

std::string unknownCommandMessage(std::string_view given,
                                  const std::vector<std::string>& commands) {
  std::string message = "unknown command '" + std::string(given) + "'";
  const std::string* closest = nullptr;
  std::size_t best = 3;  // suggest only within two edits
  for (const auto& command : commands) {
    const std::size_t distance = editDistance(given, command);
    if (distance < best) {
      best = distance;
      closest = &command;
    }
  }
  if (closest != nullptr) message += "; did you mean '" + *closest + "'?";
  message += " (commands:";
  for (std::size_t i = 0; i < commands.size(); ++i) {
    message += (i == 0 ? " " : ", ") + commands[i];
  }
  return message + "; see smoothbench --help)";
}

namespace {

// The closest of `candidates` to `given`: at most two edits away, or else the only candidate that
// starts with `given`; nullptr when there is none.
const std::string* closestName(std::string_view given, const std::vector<std::string>& candidates) {
  const std::string* closest = nullptr;
  std::size_t best = 3;  // within two edits
  for (const auto& candidate : candidates) {
    const std::size_t distance = editDistance(given, candidate);
    if (distance < best) {
      best = distance;
      closest = &candidate;
    }
  }
  if (closest != nullptr || given.empty()) return closest;
  for (const auto& candidate : candidates) {
    if (candidate.starts_with(given)) {
      if (closest != nullptr) return nullptr;  // ambiguous
      closest = &candidate;
    }
  }
  return closest;
}

}  // namespace

std::string parseErrorMessage(CLI::App& app, const std::vector<std::string>& words,
                              const std::exception& error) {
  CLI::App* command = nullptr;
  if (!words.empty()) {
    for (CLI::App* candidate : app.get_subcommands([](CLI::App*) { return true; })) {
      if (candidate->get_name() == words[0]) command = candidate;
    }
  }
  if (command == nullptr) return std::string(error.what()) + " (see smoothbench --help)";
  const std::string help = fmt::format("see smoothbench {} --help", command->get_name());
  std::vector<std::string> flags;
  for (const CLI::Option* option : command->get_options()) {
    for (const auto& name : option->get_lnames()) flags.push_back("--" + name);
  }
  // The first word that looks like a long flag and is none of the command's.
  for (std::size_t i = 1; i < words.size(); ++i) {
    const std::string& word = words[i];
    if (word == "--") break;  // what follows is not flags
    if (!word.starts_with("--") || word.size() == 2) continue;
    const std::string flag = word.substr(0, word.find('='));
    if (std::find(flags.begin(), flags.end(), flag) != flags.end()) continue;
    std::string message = fmt::format("unknown flag '{}' for {}", flag, command->get_name());
    if (const std::string* closest = closestName(flag, flags)) {
      message += fmt::format("; did you mean '{}'?", *closest);
    }
    return message + " (" + help + ")";
  }
  return fmt::format("{}: {} ({})", command->get_name(), error.what(), help);
}

std::string checkOutDirectory(const std::string& value) {
  // The path itself, then each folder above it that exists: the first that exists must be a
  // directory (a file there, and the directory cannot be created).
  std::error_code ec;
  for (std::filesystem::path path = value; !path.empty(); path = path.parent_path()) {
    const auto status = std::filesystem::status(path, ec);
    if (std::filesystem::exists(status)) {
      if (std::filesystem::is_directory(status)) return {};
      const std::string what = path == std::filesystem::path(value)
                                   ? fmt::format("'{}' is not a directory", value)
                                   : fmt::format("'{}' cannot be created: '{}' is not a directory",
                                                 value, path.string());
      return what +
             " (a file of that name exists); --out names the output directory, created "
             "when missing";
    }
    if (path == path.parent_path()) break;
  }
  return {};
}

}  // namespace smoothbench
