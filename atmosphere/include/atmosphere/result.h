// Errors as values: the public API never throws. A Status is ok or carries a
// message; a Result<T> holds a T or an Error. Messages are for people: they
// name what was wrong (a field as its JSON path, an argument), its value and
// what is valid, one problem per line.
//
// Check ok() (or the bool conversion) before value(), ->, * (a Result that
// holds an Error) or message() (an ok one): reading the wrong alternative is a
// caller's error, and std::variant reports it by throwing
// std::bad_variant_access, the one exception the API's own types can raise.
// Both types are plain values (copyable, movable); a Result owns its T.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace atmosphere {

// A failure's message (what Status and Result carry).
struct Error {
  std::string message;
};

class Status {
 public:
  Status() = default;                                                    // ok
  Status(Error error) : error_(std::move(error.message)), ok_(false) {}  // NOLINT
  static Status ok_status() { return {}; }
  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const std::string& message() const { return error_; }  // empty when ok

 private:
  std::string error_;
  bool ok_ = true;
};

template <class T>
class Result {
 public:
  Result(T value) : storage_(std::move(value)) {}      // NOLINT
  Result(Error error) : storage_(std::move(error)) {}  // NOLINT
  bool ok() const { return std::holds_alternative<T>(storage_); }
  explicit operator bool() const { return ok(); }
  const T& value() const& { return std::get<T>(storage_); }
  T& value() & { return std::get<T>(storage_); }
  T&& value() && { return std::get<T>(std::move(storage_)); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }
  const T& operator*() const { return value(); }
  const std::string& message() const { return std::get<Error>(storage_).message; }
  // The error alone (ok when a value is held), to pass a failure on.
  Status status() const { return ok() ? Status() : Status(std::get<Error>(storage_)); }

 private:
  std::variant<T, Error> storage_;
};

}  // namespace atmosphere
