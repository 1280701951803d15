#include "io/fault_injection.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>

namespace leggen::io {
namespace {

long killAt() {
  static const long at = [] {
    const char* text = std::getenv("LEGGEN_KILL_AT_WRITE");
    return text ? std::atol(text) : 0L;
  }();
  return at;
}

std::atomic<long> g_points{0};

}  // namespace

bool faultInjectionArmed() { return killAt() > 0; }

void writePoint() {
  if (killAt() > 0 && ++g_points == killAt()) ::kill(::getpid(), SIGKILL);
}

}  // namespace leggen::io
