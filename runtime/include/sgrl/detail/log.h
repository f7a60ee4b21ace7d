#pragma once
// detail::log: how sgrl's sources hand a message to the host's log handler (sgrl/hooks.h,
// setLogHandler). Not API: internal to the runtime.

#include <string>

#include "sgrl/hooks.h"

namespace sgrl::detail {

/// Passes message to the log handler.
void log(LogLevel level, const std::string& message);

}  // namespace sgrl::detail
