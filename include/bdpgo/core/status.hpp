// Recoverable errors as values: Status for "did it work", Result<T> for "the value, or why not".
#pragma once

#include <string>
#include <utility>
#include <variant>

#include <bdpgo/core/assert.hpp>

namespace bdpgo {

enum class StatusCode {
  kOk,
  kInvalidArgument,  // an option or argument out of range
  kParseError,       // a malformed input file or message
  kNotFound,         // a file, vertex or robot that does not exist
  kIoError,          // the operating system refused a read or write
  kFailedPrecondition,
  kInternal,
};

const char* ToString(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status Ok() { return {}; }
  static Status InvalidArgument(std::string m) {
    return {StatusCode::kInvalidArgument, std::move(m)};
  }
  static Status ParseError(std::string m) { return {StatusCode::kParseError, std::move(m)}; }
  static Status NotFound(std::string m) { return {StatusCode::kNotFound, std::move(m)}; }
  static Status IoError(std::string m) { return {StatusCode::kIoError, std::move(m)}; }
  static Status FailedPrecondition(std::string m) {
    return {StatusCode::kFailedPrecondition, std::move(m)};
  }
  static Status Internal(std::string m) { return {StatusCode::kInternal, std::move(m)}; }

  [[nodiscard]] bool ok() const { return code_ == StatusCode::kOk; }
  [[nodiscard]] StatusCode code() const { return code_; }
  [[nodiscard]] const std::string& message() const { return message_; }
  // "parse error: file.g2o:12: ..." for logs and the CLI.
  [[nodiscard]] std::string ToString() const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

// Either a T or a non-OK Status. Accessing the value of an error is a programmer error.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}        // NOLINT(google-explicit-constructor)
  Result(Status status) : state_(std::move(status)) {  // NOLINT(google-explicit-constructor)
    BDPGO_ASSERT(!std::get<Status>(state_).ok(), "a Result built from a Status must hold an error");
  }

  [[nodiscard]] bool ok() const { return std::holds_alternative<T>(state_); }
  [[nodiscard]] Status status() const { return ok() ? Status::Ok() : std::get<Status>(state_); }

  [[nodiscard]] const T& value() const& {
    BDPGO_ASSERT(ok(), "value() of a failed Result");
    return std::get<T>(state_);
  }
  [[nodiscard]] T& value() & {
    BDPGO_ASSERT(ok(), "value() of a failed Result");
    return std::get<T>(state_);
  }
  [[nodiscard]] T&& value() && {
    BDPGO_ASSERT(ok(), "value() of a failed Result");
    return std::get<T>(std::move(state_));
  }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

 private:
  std::variant<T, Status> state_;
};

}  // namespace bdpgo

// Propagates a non-OK Status to the caller.
#define BDPGO_RETURN_IF_ERROR(expr)                \
  do {                                             \
    ::bdpgo::Status bdpgo_status_ = (expr);        \
    if (!bdpgo_status_.ok()) return bdpgo_status_; \
  } while (false)
