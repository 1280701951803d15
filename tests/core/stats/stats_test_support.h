// Helpers shared by the statistics tests.
#pragma once

#include <stdexcept>
#include <string>

#include "leggen/common/assert.h"

namespace leggen::testing {

/// Thrown by the handler below when a LEG_DEMAND fails.
struct DemandFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// While alive, a failed LEG_DEMAND throws DemandFailed instead of aborting, so a test can check
/// that a precondition is enforced. Restores the previous handler on destruction.
class ThrowOnDemandFailure {
 public:
  ThrowOnDemandFailure() : m_previous(setAssertHandler(&throwDemandFailed)) {}
  ~ThrowOnDemandFailure() { setAssertHandler(m_previous); }
  ThrowOnDemandFailure(const ThrowOnDemandFailure&) = delete;
  ThrowOnDemandFailure& operator=(const ThrowOnDemandFailure&) = delete;

 private:
  [[noreturn]] static void throwDemandFailed(const char* condition, const char* message, const char*, int) {
    throw DemandFailed(std::string(message) + " (" + condition + ")");
  }
  AssertHandler m_previous;
};

}  // namespace leggen::testing
