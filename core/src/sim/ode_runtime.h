// Process- and thread-level set-up of ODE.
#pragma once

#include <stdexcept>

#include "leggen/sim/walk.h"  // odeWarningCount

namespace leggen::sim {

/// ODE reported an error or failed one of its internal checks (dError, dDebug). ODE would end
/// the process; our handler throws this instead, so a walk whose numbers ODE cannot handle ends
/// as blown up with ODE's message. The world it came from is left in an undefined state and
/// must only be destroyed.
class OdeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Initialises ODE once per process (safe to call from any thread, any number of times) and
/// routes ODE's error, debug and message output through our handlers: errors and debug
/// messages throw OdeError, warnings are counted (odeWarningCount) and the first few are
/// printed.
void ensureOdeInitialised();

/// Makes the calling thread ready to use ODE (dAllocateODEDataForThread). Call it in every
/// thread before it creates or steps a world; cheap after the first call in a thread.
void prepareThreadForOde();

}  // namespace leggen::sim
