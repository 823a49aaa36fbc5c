#include "bench/cli/commands.hpp"

#include <cstdio>
#include <string>

namespace smoothbench {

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
}

}  // namespace smoothbench
