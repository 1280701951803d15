#include "sim/ode_runtime.h"

#include <ode/ode.h>

#include <atomic>
#include <cstdarg>
#include <cstdio>
#include <mutex>

#include "leggen/common/assert.h"

namespace leggen::sim {
namespace {

std::atomic<long> g_warnings{0};
constexpr long kWarningsPrinted = 5;

std::string format(const char* msg, va_list ap) {
  char buffer[512];
  std::vsnprintf(buffer, sizeof buffer, msg, ap);
  return buffer;
}

// ODE's handlers must not return (dError would exit, dDebug abort); ODE is C++, so an
// exception unwinds through it to the walk.
[[noreturn]] void onOdeError(int errnum, const char* msg, va_list ap) {
  throw OdeError("ODE error " + std::to_string(errnum) + ": " + format(msg, ap));
}

void onOdeWarning(int errnum, const char* msg, va_list ap) {
  const long n = ++g_warnings;
  if (n <= kWarningsPrinted)
    std::fprintf(stderr, "ODE warning %d: %s%s\n", errnum, format(msg, ap).c_str(),
                 n == kWarningsPrinted ? " (further warnings are counted, not printed)" : "");
}

}  // namespace

void ensureOdeInitialised() {
  static std::once_flag once;
  std::call_once(once, [] {
    dSetErrorHandler(onOdeError);
    dSetDebugHandler(onOdeError);
    dSetMessageHandler(onOdeWarning);
    LEG_DEMAND(dInitODE2(0) != 0, "dInitODE2 failed");
  });
}

void prepareThreadForOde() {
  ensureOdeInitialised();
  thread_local bool prepared = false;
  if (!prepared) {
    LEG_DEMAND(dAllocateODEDataForThread(dAllocateMaskAll) != 0, "dAllocateODEDataForThread failed");
    prepared = true;
  }
}

long odeWarningCount() { return g_warnings.load(); }

}  // namespace leggen::sim
