#include "bench/cli/commands.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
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

}  // namespace smoothbench
