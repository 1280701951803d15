#include "leggen/common/assert.h"

#include <cstdio>
#include <cstdlib>

namespace leggen {
namespace {

[[noreturn]] void abortHandler(const char* condition, const char* message, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: internal error: %s (check failed: %s)\n", file, line, message, condition);
  std::abort();
}

AssertHandler g_handler = abortHandler;

}  // namespace

AssertHandler setAssertHandler(AssertHandler handler) {
  AssertHandler previous = g_handler;
  g_handler = handler ? handler : abortHandler;
  return previous;
}

void assertionFailed(const char* condition, const char* message, const char* file, int line) {
  g_handler(condition, message, file, line);
  std::abort();  // a handler that returns is treated as fatal
}

}  // namespace leggen
