#pragma once
// The C boundary's error handling: every exported call runs its body through guarded(),
// which clears this thread's message, maps sgrl::Error and every exception to a status
// and a message, and so lets nothing throw across the ABI.

#include <cmath>
#include <exception>
#include <new>
#include <string>

#include "sgrl/result.h"
#include "sgrl/sgrl.h"

namespace sgrl::plugin {

/// Sets this thread's message (sgrl_last_error) and returns status.
sgrl_status fail(sgrl_status status, const std::string& message);
/// The status of error's code, with the message "<call>: <error's message>" set.
sgrl_status failFrom(const char* call, const Error& error);
/// Clears this thread's message (a call that succeeds leaves "").
void clearError();

/// INVALID_ARGUMENT "<call>: <what> is NULL; pass ..." unless pointer is set.
inline bool missing(const void* pointer) { return pointer == nullptr; }
sgrl_status nullArgument(const char* call, const char* what);
/// INVALID_ARGUMENT naming the parameter unless value is finite.
sgrl_status notFinite(const char* call, const char* what, double value);

/// Sets "<call><what>" as the message without throwing: when even that cannot be
/// stored (no memory left), sgrl_last_error() falls back to a fixed text.
sgrl_status failQuietly(sgrl_status status, const char* call, const char* what, const char* detail = "") noexcept;

/// Runs body (returning sgrl_status) with the message cleared first; any exception
/// becomes OUT_OF_MEMORY (std::bad_alloc) or INTERNAL with its text. noexcept: nothing
/// leaves through the C boundary.
template <class Body>
sgrl_status guarded(const char* call, Body&& body) noexcept {
  try {
    clearError();
    return body();
  } catch (const std::bad_alloc&) {
    return failQuietly(SGRL_ERROR_OUT_OF_MEMORY, call, ": out of memory");
  } catch (const std::exception& e) {
    return failQuietly(SGRL_ERROR_INTERNAL, call, ": internal error (please report it): ", e.what());
  } catch (...) {
    return failQuietly(SGRL_ERROR_INTERNAL, call, ": internal error (please report it): unknown exception");
  }
}

}  // namespace sgrl::plugin

/// Early returns for the common argument checks of an exported call named `call`.
#define SGRL_REQUIRE_POINTER(call, pointer) \
  if (sgrl::plugin::missing(pointer)) return sgrl::plugin::nullArgument(call, #pointer)
#define SGRL_REQUIRE_FINITE(call, value) \
  if (!std::isfinite(value)) return sgrl::plugin::notFinite(call, #value, value)
