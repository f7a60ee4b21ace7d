#pragma once
// Errors cross module boundaries as values. A Result<T> holds either a value or an
// Error whose message names what was wrong and how to fix it.

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace sgrl {

/// What kind of failure an Error reports, for callers (and the C plugin) that branch on it
/// without parsing text. Stable numbers: they cross the C ABI.
enum class ErrorCode : int {
  BadArgument = 1,  ///< a parameter or setting is outside its documented limits
  Io = 2,           ///< a file could not be opened, read or written
  BadAsset = 3,     ///< an asset's bytes are damaged, truncated, inconsistent or of another version
  StaleHandle = 4,  ///< a handle of a removed object or of another world
  OutOfMemory = 5,  ///< an allocation failed
  Internal = 6,     ///< a bug in sgrl; please report it with the message
};

/// "bad argument", "i/o", "bad asset", "stale handle", "out of memory", "internal".
inline const char* errorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::BadArgument: return "bad argument";
    case ErrorCode::Io: return "i/o";
    case ErrorCode::BadAsset: return "bad asset";
    case ErrorCode::StaleHandle: return "stale handle";
    case ErrorCode::OutOfMemory: return "out of memory";
    case ErrorCode::Internal: return "internal";
  }
  return "unknown";
}

struct Error {
  std::string message;                      ///< One line: what failed, where (file/field), and the fix.
  ErrorCode code = ErrorCode::BadArgument;  ///< the kind of failure
};

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok());
    return std::get<0>(state_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<0>(state_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(state_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const {
    assert(!ok());
    return std::get<1>(state_);
  }
  const std::string& message() const { return error().message; }
  ErrorCode code() const { return error().code; }

 private:
  std::variant<T, Error> state_;
};

/// Result of an operation that yields nothing on success.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)), failed_(true) {}  // NOLINT: implicit by design
  static Status success() { return {}; }
  bool ok() const { return !failed_; }
  explicit operator bool() const { return ok(); }
  const std::string& message() const { return error_.message; }
  const Error& error() const { return error_; }
  ErrorCode code() const { return error_.code; }

 private:
  Error error_;
  bool failed_ = false;
};

}  // namespace sgrl
