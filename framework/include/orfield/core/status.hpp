// Status: the error value returned at every boundary (plugin calls, I/O, config). A Status is
// either ok or carries a code and a message that names the file, key or value at fault.
#pragma once

#include <string>
#include <string_view>
#include <utility>

#include "orfield/export.hpp"

namespace orfield::core {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,     // a value is out of range or of the wrong type
  kNotFound,            // a file, plugin type or id does not exist
  kParseError,          // malformed YAML, OSM, scan file, ...
  kIoError,             // the file system refused a read or a write
  kFailedPrecondition,  // the call is not valid in the current state
  kAbiMismatch,         // a plugin was built against another ABI or toolchain
  kOutOfRange,          // an index or coordinate outside a grid or sequence
  kEndOfData,           // a driver has no more frames
  kTimeout,             // a time budget ran out before any result
  kUnimplemented,       // the plugin does not offer this optional call
  kInternal,            // a bug, or an exception caught at a plugin boundary
};

ORFIELD_API std::string_view statusCodeName(StatusCode code);

class [[nodiscard]] ORFIELD_API Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status ok() { return {}; }

  bool isOk() const { return code_ == StatusCode::kOk; }
  explicit operator bool() const { return isOk(); }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

  // "<CodeName>: <message>", or "OK".
  std::string toString() const;

  // Prepends context ("loading plugins.RRT: ...") to an error; ok stays ok.
  Status withContext(std::string_view context) const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status invalidArgument(std::string m) {
  return {StatusCode::kInvalidArgument, std::move(m)};
}
inline Status notFound(std::string m) { return {StatusCode::kNotFound, std::move(m)}; }
inline Status parseError(std::string m) { return {StatusCode::kParseError, std::move(m)}; }
inline Status ioError(std::string m) { return {StatusCode::kIoError, std::move(m)}; }
inline Status internalError(std::string m) { return {StatusCode::kInternal, std::move(m)}; }
inline Status failedPrecondition(std::string m) {
  return {StatusCode::kFailedPrecondition, std::move(m)};
}

}  // namespace orfield::core

// Returns early from the enclosing function when `expr` yields a non-ok Status.
#define ORFIELD_RETURN_IF_ERROR(expr)                    \
  do {                                                   \
    ::orfield::core::Status orfield_status_ = (expr);    \
    if (!orfield_status_.isOk()) return orfield_status_; \
  } while (false)
