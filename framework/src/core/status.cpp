#include "orfield/core/status.hpp"

namespace orfield::core {

std::string_view statusCodeName(StatusCode code) {
  switch (code) {
    case StatusCode::kOk:
      return "OK";
    case StatusCode::kInvalidArgument:
      return "InvalidArgument";
    case StatusCode::kNotFound:
      return "NotFound";
    case StatusCode::kParseError:
      return "ParseError";
    case StatusCode::kIoError:
      return "IoError";
    case StatusCode::kFailedPrecondition:
      return "FailedPrecondition";
    case StatusCode::kAbiMismatch:
      return "AbiMismatch";
    case StatusCode::kOutOfRange:
      return "OutOfRange";
    case StatusCode::kEndOfData:
      return "EndOfData";
    case StatusCode::kTimeout:
      return "Timeout";
    case StatusCode::kUnimplemented:
      return "Unimplemented";
    case StatusCode::kInternal:
      return "Internal";
  }
  return "Unknown";
}

std::string Status::toString() const {
  if (isOk()) return "OK";
  return std::string(statusCodeName(code_)) + ": " + message_;
}

Status Status::withContext(std::string_view context) const {
  if (isOk()) return *this;
  return {code_, std::string(context) + ": " + message_};
}

}  // namespace orfield::core
