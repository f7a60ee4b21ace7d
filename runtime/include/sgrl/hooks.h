#pragma once
// Host hooks: where sgrl's assertion failures and log messages go (as Box2D's
// b2SetAssertFcn). A game or engine routes them into its own crash reporter and log.
//
// Thread safety: the handlers are process-wide. Set them once at startup, before any
// other thread calls sgrl; setting is atomic, so a late change is safe, but a message
// being reported at that moment may still reach the previous handler.

namespace sgrl {

/// Called when sgrl finds one of its own invariants broken (a bug in sgrl or a broken
/// precondition of a call, e.g. a span of the wrong size). Only debug builds check
/// (NDEBUG off), as with assert. condition: the failed expression as written in the
/// source; file, line: where it is. All three are static strings, never null.
/// Return true to abort the process (std::abort), false to continue past the check.
using AssertHandler = bool (*)(const char* condition, const char* file, int line);

/// The handler sgrl calls on a failed assertion; null restores the default, which prints
/// "sgrl: assertion failed: <condition> (<file>:<line>)" to stderr and returns true (abort).
void setAssertHandler(AssertHandler handler);
/// The handler now in use (the default one if none was set).
AssertHandler assertHandler();

/// How serious a log message is.
enum class LogLevel : int {
  Warning = 1,  ///< sgrl went on, but changed or dropped something the caller gave it
  Error = 2,    ///< sgrl could not do what was asked (the call also returns an Error)
};

/// "warning" / "error".
const char* logLevelName(LogLevel level);

/// Receives each log message: one line, no trailing newline, valid only during the call.
using LogHandler = void (*)(LogLevel level, const char* message);

/// The handler sgrl's log messages go to; null restores the default, which writes
/// "sgrl <level>: <message>" to stderr. sgrl logs rarely: only where it would otherwise
/// drop or change something silently; every failure is also returned as a Result / Status.
void setLogHandler(LogHandler handler);
/// The handler now in use (the default one if none was set).
LogHandler logHandler();

}  // namespace sgrl
