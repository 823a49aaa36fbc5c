// Overloaded{lambdas...}: the usual std::visit helper.
#pragma once

namespace smoothbench {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace smoothbench
