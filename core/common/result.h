// Value-or-error for operations that can fail on user input (files, model replies, HTTP
// bodies). Programmer errors throw; everything a user can get wrong comes back as an Error
// that says what went wrong and where (a file, a JSON path, a line).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace cogddn::core {

// What went wrong and where; `message()` is what a user reads.
struct Error {
  std::string where;  // "house.json: rooms[2].floorPolygon", "line 14", may be empty
  std::string what;   // "needs at least 3 points"

  std::string message() const { return where.empty() ? what : where + ": " + what; }
  // the same error seen from an enclosing context ("file.json" + "rooms[2]")
  Error within(const std::string& outer) const {
    if (outer.empty()) return *this;
    return {where.empty() ? outer : outer + ": " + where, what};
  }
};

// How an error reads in the exception a misuse throws; each error type has one, found by
// argument-dependent lookup.
inline std::string error_message(const Error& e) {
  return e.message();
}

// Either a T or an E. Accessing the wrong alternative is a programmer error and throws.
template <class T, class E>
class Expected {
 public:
  Expected(T value) : v_(std::move(value)) {}
  Expected(E error) : v_(std::move(error)) {}

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { return check(), std::get<0>(v_); }
  const T& value() const& { return check(), std::get<0>(v_); }
  T&& value() && { return check(), std::get<0>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const E& error() const {
    if (ok()) throw std::logic_error("error() on a value");
    return std::get<1>(v_);
  }

 private:
  void check() const {
    if (!ok()) throw std::logic_error("value() on an error: " + error_message(std::get<1>(v_)));
  }
  std::variant<T, E> v_;
};

// A T or an Error: what operations on user input return.
template <class T>
using Result = Expected<T, Error>;

// Success without a value.
struct Ok {};
using Status = Result<Ok>;

}  // namespace cogddn::core
