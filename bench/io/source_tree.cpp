#include "bench/io/source_tree.hpp"

#include <system_error>

#include "bench/build_info.hpp"

namespace smoothbench {

std::filesystem::path inSourceTree(const std::filesystem::path& relative) {
  const std::filesystem::path in_source = std::filesystem::path(kSourceDirectory) / relative;
  std::error_code error;
  if (std::filesystem::is_directory(in_source, error)) return in_source;
  return relative;
}

}  // namespace smoothbench
