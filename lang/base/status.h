// Status and StatusOr<T>: expected failures as values.
//
// Every library of els reports caller mistakes and environment failures
// (bad arguments, missing files, malformed input) through these types; they
// never abort. lang/base sits at the bottom of the dependency graph, so the
// type lives here and every other library may use it. Values are immutable after
// construction and safe to copy between threads.
#pragma once

#include <cassert>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

namespace els {

enum class StatusCode {
  kOk,
  kInvalidArgument,  // the caller passed something malformed or out of range
  kNotFound,         // a named file, object or index does not exist
  kIoError,          // reading or writing failed
  kCorrupt,          // a file exists but its contents are malformed
  kFailedPrecondition,  // the session is not in a state to do this
  kInterrupted,      // the user pressed Ctrl-C
  kIncomplete,       // the input stops where more is expected (a trailing "and")
  kInternal,         // a third-party library failed unexpectedly
};

class [[nodiscard]] Status {
 public:
  Status() = default;  // OK
  Status(StatusCode code, std::string message)
      : code_(code), message_(std::move(message)) {}

  static Status Ok() { return Status(); }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status InvalidArgument(std::string m) { return {StatusCode::kInvalidArgument, std::move(m)}; }
inline Status NotFound(std::string m) { return {StatusCode::kNotFound, std::move(m)}; }
inline Status IoError(std::string m) { return {StatusCode::kIoError, std::move(m)}; }
inline Status Corrupt(std::string m) { return {StatusCode::kCorrupt, std::move(m)}; }
inline Status FailedPrecondition(std::string m) { return {StatusCode::kFailedPrecondition, std::move(m)}; }
inline Status Interrupted() { return {StatusCode::kInterrupted, "interrupted"}; }
inline Status Internal(std::string m) { return {StatusCode::kInternal, std::move(m)}; }

/// Either a T or a non-OK Status.
template <typename T>
class [[nodiscard]] StatusOr {
 public:
  StatusOr(T value) : value_(std::move(value)) {}          // NOLINT: implicit by design
  StatusOr(Status status) : status_(std::move(status)) {   // NOLINT: implicit by design
    assert(!status_.ok());
  }

  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }
  /// The value; calling these on an error is a bug and aborts with the error.
  const T& value() const& { return Checked(), *value_; }
  T& value() & { return Checked(), *value_; }
  T&& value() && { return Checked(), std::move(*value_); }
  const T& operator*() const& { return *value_; }
  T& operator*() & { return *value_; }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }

 private:
  void Checked() const {
    if (!value_) {
      std::fprintf(stderr, "StatusOr::value() of an error: %s\n", status_.message().c_str());
      std::abort();
    }
  }

  Status status_;
  std::optional<T> value_;
};

}  // namespace els

/// Returns from the enclosing function if `expr` yields a non-OK Status.
#define ELS_RETURN_IF_ERROR(expr)          \
  do {                                     \
    ::els::Status els_status_ = (expr);    \
    if (!els_status_.ok()) return els_status_; \
  } while (0)

/// Declares `lhs` from a StatusOr expression, or returns its error.
#define ELS_ASSIGN_OR_RETURN(lhs, expr)          \
  auto lhs##_or = (expr);                        \
  if (!lhs##_or.ok()) return lhs##_or.status();  \
  auto lhs = std::move(lhs##_or).value()
