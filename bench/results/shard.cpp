#include "bench/results/shard.hpp"

#include <charconv>
#include <string>

namespace smoothbench {

Status parseShard(std::string_view text, int& shard_index, int& shard_count) {
  const auto slash = text.find('/');
  const auto bad = [&] {
    return Error{"--shard '" + std::string(text) + "': must be K/N with integers 1 <= K <= N"};
  };
  if (slash == std::string_view::npos) return bad();
  int k = 0, n = 0;
  const auto left = text.substr(0, slash), right = text.substr(slash + 1);
  const auto [p1, e1] = std::from_chars(left.data(), left.data() + left.size(), k);
  const auto [p2, e2] = std::from_chars(right.data(), right.data() + right.size(), n);
  if (e1 != std::errc() || e2 != std::errc() || p1 != left.data() + left.size() ||
      p2 != right.data() + right.size() || left.empty() || right.empty() || k < 1 || n < 1 ||
      k > n) {
    return bad();
  }
  shard_index = k;
  shard_count = n;
  return okStatus();
}

}  // namespace smoothbench
