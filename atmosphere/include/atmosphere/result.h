// Errors as values: the public API never throws. A Status is ok or carries a
// message; a Result<T> holds a T or an Error.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace atmosphere {

struct Error {
  std::string message;
};

class Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error.message)), ok_(false) {}  // NOLINT
  static Status ok_status() { return {}; }
  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const std::string& message() const { return error_; }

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
  Status status() const { return ok() ? Status() : Status(std::get<Error>(storage_)); }

 private:
  std::variant<T, Error> storage_;
};

}  // namespace atmosphere
