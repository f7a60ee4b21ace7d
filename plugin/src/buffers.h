#pragma once
// The count protocol of every call that hands back a sequence (sgrl.h): *count gets the
// number of items; a NULL buffer with capacity 0 asks for it alone; a shorter buffer is
// BUFFER_TOO_SMALL and nothing is written.

#include <cstddef>
#include <string>

#include "errors.h"

namespace sgrl::plugin {

/// Checks (buffer, capacity, count) for `needed` items and writes them with
/// write(buffer) when they fit.
template <class Item, class Write>
sgrl_status handBack(const char* call, Item* buffer, std::size_t capacity, std::size_t* count, std::size_t needed,
                     Write&& write) {
  SGRL_REQUIRE_POINTER(call, count);
  if (buffer == nullptr && capacity > 0)
    return fail(SGRL_ERROR_INVALID_ARGUMENT, std::string(call) + ": the buffer is NULL but its capacity is " +
                                                 std::to_string(capacity) +
                                                 "; pass NULL with capacity 0 to ask for the count");
  *count = needed;
  if (buffer == nullptr) return SGRL_OK;
  if (capacity < needed)
    return fail(SGRL_ERROR_BUFFER_TOO_SMALL, std::string(call) + ": the buffer holds " + std::to_string(capacity) +
                                                 " items but " + std::to_string(needed) +
                                                 " are needed; call again with at least *count items");
  write(buffer);
  return SGRL_OK;
}

}  // namespace sgrl::plugin
