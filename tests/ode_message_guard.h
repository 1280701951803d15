// ODE must say nothing during the tests (tests/ode_message_guard.cpp fails a test binary whose
// tests made ODE warn) unless a test expects it: warnings while an OdeWarningsExpected lives are
// the test's own and are not counted against the binary.
#pragma once

namespace leggen::testing {

class OdeWarningsExpected {
 public:
  OdeWarningsExpected();
  ~OdeWarningsExpected();
  OdeWarningsExpected(const OdeWarningsExpected&) = delete;
  OdeWarningsExpected& operator=(const OdeWarningsExpected&) = delete;

 private:
  long m_before;
};

}  // namespace leggen::testing
