#include "baselines/ipopt_mutex.hpp"

namespace smoothbench {

std::mutex& ipoptMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace smoothbench
