// libFuzzer target: the `dubins` solver fed with arbitrary problems (see fuzz_solve.hpp).
#include "fuzz/fuzz_solve.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return smoothbench::fuzzing::fuzzSolve("dubins", data, size);
}
