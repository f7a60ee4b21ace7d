#pragma once
// SGRL_ASSERT(condition): sgrl's check of its own invariants. Not API: internal to the
// runtime. Like assert, it checks only when NDEBUG is not defined (so release builds pay
// nothing), but a failure goes to the host's handler (sgrl/hooks.h, setAssertHandler)
// instead of straight to abort.

namespace sgrl::detail {

/// Calls the assert handler; aborts if it returns true.
void assertFailed(const char* condition, const char* file, int line);

}  // namespace sgrl::detail

#ifdef NDEBUG
#define SGRL_ASSERT(condition) ((void)0)
#else
#define SGRL_ASSERT(condition) ((condition) ? (void)0 : ::sgrl::detail::assertFailed(#condition, __FILE__, __LINE__))
#endif
