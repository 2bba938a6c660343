// The error style of the formats and pipeline layers: a function that can fail on input returns
// Result<T>, holding either the value or one human-readable message. Nothing here throws;
// tools turn an error into one line on stderr and a non-zero exit.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace fvss {

struct Error {
  std::string message;
};

// Returned by functions that produce no value, only success or an Error.
struct Ok {};

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}  // NOLINT: implicit by design, `return value;`
  Result(Error error) : state_(std::move(error)) {}  // NOLINT: `return Error{"..."};`

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& { assert(ok()); return std::get<T>(state_); }
  T& value() & { assert(ok()); return std::get<T>(state_); }
  T&& value() && { assert(ok()); return std::get<T>(std::move(state_)); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const std::string& error() const { assert(!ok()); return std::get<Error>(state_).message; }
  // Forwards this error into a Result of another type: `if (!r) return r.take_error();`.
  Error take_error() const { return std::get<Error>(state_); }

 private:
  std::variant<T, Error> state_;
};

using Status = Result<Ok>;

}  // namespace fvss
