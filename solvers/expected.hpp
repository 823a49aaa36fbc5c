// Expected<T>: a value or an error message, for functions that must not throw across the library
// boundary (C++20 has no std::expected). Messages name the field, the value and the rule broken.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace smoothbench {

struct Error {
  std::string message;
};

template <class T>
class [[nodiscard]] Expected {
 public:
  // Two overloads rather than one by value: a T with inline storage (control points) is then
  // copied once, not twice, on its way into the Expected.
  Expected(const T& value) : state_(value) {}          // NOLINT(google-explicit-constructor)
  Expected(T&& value) : state_(std::move(value)) {}    // NOLINT(google-explicit-constructor)
  Expected(Error error) : state_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& { return std::get<T>(state_); }
  T& value() & { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const std::string& error() const { return std::get<Error>(state_).message; }

 private:
  std::variant<T, Error> state_;
};

/// For functions that return nothing but may fail.
struct Success {};
using Status = Expected<Success>;
inline Status okStatus() {
  return Success{};
}

}  // namespace smoothbench
