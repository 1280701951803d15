// Linked into every test binary: ODE must say nothing during the tests. ODE errors end the walk
// they happen in (blown up); its warnings are counted by sim::odeWarningCount(), and a test
// binary whose tests made ODE warn, outside an OdeWarningsExpected, fails at the end, naming
// the count.
#include "ode_message_guard.h"

#include <gtest/gtest.h>

#include <atomic>

#include "leggen/sim/walk.h"

namespace leggen::testing {
namespace {

std::atomic<long> g_expected{0};

class OdeMessageGuard : public ::testing::Environment {
 public:
  void TearDown() override {
    EXPECT_EQ(sim::odeWarningCount() - g_expected.load(), 0)
        << "ODE printed warnings during these tests (see the lines starting 'ODE warning')";
  }
};

const auto* const kGuard = ::testing::AddGlobalTestEnvironment(new OdeMessageGuard);

}  // namespace

OdeWarningsExpected::OdeWarningsExpected() : m_before(sim::odeWarningCount()) {}

OdeWarningsExpected::~OdeWarningsExpected() { g_expected += sim::odeWarningCount() - m_before; }

}  // namespace leggen::testing
