// The host hooks (sgrl/hooks.h) and the internal calls that use them
// (sgrl/detail/assert.h, sgrl/detail/log.h). Plain function pointers in atomics:
// no allocation, no lock, usable before main and from any thread.
#include "sgrl/hooks.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>

#include "sgrl/detail/assert.h"
#include "sgrl/detail/log.h"

namespace sgrl {
namespace {

bool defaultAssertHandler(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "sgrl: assertion failed: %s (%s:%d)\n", condition, file, line);
  std::fflush(stderr);
  return true;
}

void defaultLogHandler(LogLevel level, const char* message) {
  std::fprintf(stderr, "sgrl %s: %s\n", logLevelName(level), message);
}

std::atomic<AssertHandler> currentAssertHandler{&defaultAssertHandler};
std::atomic<LogHandler> currentLogHandler{&defaultLogHandler};

}  // namespace

void setAssertHandler(AssertHandler handler) {
  currentAssertHandler.store(handler ? handler : &defaultAssertHandler, std::memory_order_release);
}

AssertHandler assertHandler() { return currentAssertHandler.load(std::memory_order_acquire); }

const char* logLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::Warning: return "warning";
    case LogLevel::Error: return "error";
  }
  return "unknown";
}

void setLogHandler(LogHandler handler) {
  currentLogHandler.store(handler ? handler : &defaultLogHandler, std::memory_order_release);
}

LogHandler logHandler() { return currentLogHandler.load(std::memory_order_acquire); }

namespace detail {

void assertFailed(const char* condition, const char* file, int line) {
  if (assertHandler()(condition, file, line)) std::abort();
}

void log(LogLevel level, const std::string& message) { logHandler()(level, message.c_str()); }

}  // namespace detail
}  // namespace sgrl
