// Checks for programmer errors (broken invariants, misuse of our own API).
//
// LEG_DEMAND is always on; LEG_ASSERT only in builds without NDEBUG. Both route through one
// replaceable handler, which by default prints the failed condition and aborts.
#pragma once

namespace leggen {

/// Called when a check fails. Must not return normally (it may throw or abort).
using AssertHandler = void (*)(const char* condition, const char* message, const char* file, int line);

/// Replaces the handler; returns the previous one. Not thread-safe: call at start-up.
AssertHandler setAssertHandler(AssertHandler handler);

[[noreturn]] void assertionFailed(const char* condition, const char* message, const char* file, int line);

}  // namespace leggen

#define LEG_DEMAND(cond, msg)                                               \
  do {                                                                      \
    if (!(cond)) ::leggen::assertionFailed(#cond, msg, __FILE__, __LINE__); \
  } while (false)

#ifdef NDEBUG
#define LEG_ASSERT(cond, msg) \
  do {                        \
  } while (false)
#else
#define LEG_ASSERT(cond, msg) LEG_DEMAND(cond, msg)
#endif
