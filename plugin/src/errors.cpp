#include "errors.h"

#include <sstream>

namespace sgrl::plugin {
namespace {
thread_local std::string lastError;
// Set when a message could not be stored (no memory): sgrl_last_error() shows it instead.
thread_local const char* unstoredMessage = nullptr;

sgrl_status statusOf(ErrorCode code) {
  switch (code) {
    case ErrorCode::BadArgument: return SGRL_ERROR_INVALID_ARGUMENT;
    case ErrorCode::Io: return SGRL_ERROR_IO;
    case ErrorCode::BadAsset: return SGRL_ERROR_BAD_ASSET;
    case ErrorCode::StaleHandle: return SGRL_ERROR_STALE_HANDLE;
    case ErrorCode::OutOfMemory: return SGRL_ERROR_OUT_OF_MEMORY;
    case ErrorCode::Internal: return SGRL_ERROR_INTERNAL;
  }
  return SGRL_ERROR_INTERNAL;
}
}  // namespace

sgrl_status fail(sgrl_status status, const std::string& message) {
  unstoredMessage = nullptr;
  lastError = message;
  return status;
}

sgrl_status failQuietly(sgrl_status status, const char* call, const char* what, const char* detail) noexcept {
  try {
    unstoredMessage = nullptr;
    lastError.assign(call).append(what).append(detail);
  } catch (...) {
    lastError.clear();
    unstoredMessage = "sgrl: a call failed and its message could not be stored (out of memory)";
  }
  return status;
}

sgrl_status failFrom(const char* call, const Error& error) {
  return fail(statusOf(error.code), std::string(call) + ": " + error.message);
}

void clearError() {
  unstoredMessage = nullptr;
  lastError.clear();
}

sgrl_status nullArgument(const char* call, const char* what) {
  return fail(SGRL_ERROR_INVALID_ARGUMENT, std::string(call) + ": " + what + " is NULL; pass a valid pointer");
}

sgrl_status notFinite(const char* call, const char* what, double value) {
  std::ostringstream text;
  text << call << ": " << what << " is " << value << ", not a finite number; pass world units (angles in radians)";
  return fail(SGRL_ERROR_INVALID_ARGUMENT, text.str());
}

}  // namespace sgrl::plugin

extern "C" const char* sgrl_last_error(void) {
  return sgrl::plugin::unstoredMessage != nullptr ? sgrl::plugin::unstoredMessage : sgrl::plugin::lastError.c_str();
}
