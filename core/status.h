// The library's one error type. Bad user data comes back as a Status (never an
// abort); its message names the JSON path of the offending field, e.g.
// "/robot/max_vel_x: must be > 0, got -1".
#ifndef TEBVS_CORE_STATUS_H_
#define TEBVS_CORE_STATUS_H_

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace tebvs {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,     // the input is wrong (bad value, bad JSON, unknown key)
  kFailedPrecondition,  // the call is not possible in the current state
  kNotFound,            // a file or an item does not exist
  kInternal,            // a bug or an unexpected failure of a dependency
};

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message)
      : code_(code), message_(std::move(message)) {}

  static Status Ok() { return Status(); }
  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // "INVALID_ARGUMENT: message".
  std::string ToString() const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status InvalidArgumentError(std::string message) {
  return Status(StatusCode::kInvalidArgument, std::move(message));
}
inline Status FailedPreconditionError(std::string message) {
  return Status(StatusCode::kFailedPrecondition, std::move(message));
}
inline Status NotFoundError(std::string message) {
  return Status(StatusCode::kNotFound, std::move(message));
}
inline Status InternalError(std::string message) {
  return Status(StatusCode::kInternal, std::move(message));
}

// Prints "tebvs: StatusOr::value() on an error: <status>" to stderr and aborts.
[[noreturn]] void DieOnBadStatusOrAccess(const Status& status);

// A value or the Status saying why there is none. value() is checked: on an
// error it aborts with the status message (a bug in the caller, never a
// result of bad input). operator* and operator-> are unchecked in release
// builds (an assert in debug builds): call them only after ok().
template <typename T>
class [[nodiscard]] StatusOr {
 public:
  StatusOr(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
  StatusOr(Status status) : status_(std::move(status)) {  // NOLINT
    if (status_.ok())
      status_ = InternalError("StatusOr built from an OK status");
  }
  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }
  const T& value() const& {
    CheckOk();
    return *value_;
  }
  T& value() & {
    CheckOk();
    return *value_;
  }
  T&& value() && {
    CheckOk();
    return std::move(*value_);
  }
  const T& operator*() const& {
    assert(ok());
    return *value_;
  }
  T& operator*() & {
    assert(ok());
    return *value_;
  }
  const T* operator->() const {
    assert(ok());
    return &*value_;
  }
  T* operator->() {
    assert(ok());
    return &*value_;
  }

 private:
  void CheckOk() const {
    if (!ok()) DieOnBadStatusOrAccess(status_);
  }
  Status status_;
  std::optional<T> value_;
};

}  // namespace tebvs

#endif  // TEBVS_CORE_STATUS_H_
