#include "run/worker_protocol.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <typeinfo>

#include "leggen/common/error.h"
#include "test_support.h"

namespace leggen {
namespace {

using run::decodeJob;
using run::decodeResult;
using run::decodeSetup;

// The message of the std::runtime_error that `f` throws, failing if it throws another type
// (nlohmann/json's own exceptions are std::exception but not std::runtime_error).
template <class F>
std::string runtimeErrorOf(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a std::runtime_error, got " << typeid(e).name() << ": " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected a std::runtime_error";
  return "";
}

TEST(WorkerProtocolTest, MessagesRoundTripExactly) {
  WalkResult r;
  r.outcome = WalkOutcome::Fell;
  r.reason = "fell over";
  r.distance = 1.0 / 3.0;
  r.instability = 0.25;
  r.contacts = 2.5;
  r.fitness = -1e-300;
  r.simulatedTime = 7.5;
  r.samples = 750;
  const WalkResult back = decodeResult(run::encodeResult(r));
  EXPECT_EQ(run::encodeResult(back), run::encodeResult(r));
  EXPECT_EQ(back.distance, 1.0 / 3.0);
  EXPECT_EQ(back.samples, 750);
  EXPECT_EQ(decodeJob(run::encodeJob({0.1, -2.5, 1e300})), (std::vector<double>{0.1, -2.5, 1e300}));

  WalkSetup setup;
  setup.robotSource = testing::repoPath("robots/tetra_l3j.json");
  setup.robot = loadRobot(setup.robotSource).spec();
  setup.params = defaultParams();
  setup.method = GaitMethod::Ellipse;
  setup.pattern = GaitPattern::Walk;
  const std::string line = run::encodeSetup(setup);
  EXPECT_EQ(run::encodeSetup(decodeSetup(line)), line);

  // A worker of a batch keeps setups by id: the id travels with the setup and with each job.
  const std::string third = run::encodeSetup(setup, 3);
  EXPECT_EQ(run::setupIdOf(third), 3u);
  EXPECT_FALSE(run::isJobLine(third));
  EXPECT_EQ(run::encodeSetup(decodeSetup(third)), line);
  EXPECT_EQ(run::setupIdOf(line), 0u);
  EXPECT_EQ(run::encodeSetup(setup, 0), line);
  const std::string job = run::encodeJob({0.25, -1e-300}, 12);
  EXPECT_TRUE(run::isJobLine(job));
  EXPECT_EQ(run::setupIdOf(job), 12u);
  EXPECT_EQ(decodeJob(job), (std::vector<double>{0.25, -1e-300}));
  EXPECT_EQ(run::setupIdOf(run::encodeJob({1.0})), 0u);
  EXPECT_THROW(run::setupIdOf("{\"genes\":[1],\"setup_id\":x}"), std::runtime_error);
}

// Found by fuzz/worker_protocol_fuzzer: nlohmann/json's exceptions escaped instead of the
// documented std::runtime_error.
TEST(WorkerProtocolTest, ANonsenseJobIsARuntimeError) {
  EXPECT_EQ(runtimeErrorOf([] { decodeJob(""); }), "not a walk job: ");
  EXPECT_EQ(runtimeErrorOf([] { decodeJob("{\"genes\": 3}"); }), "not a walk job: {\"genes\": 3}");
  EXPECT_EQ(runtimeErrorOf([] { decodeJob("[1]"); }), "not a walk job: [1]");
  EXPECT_EQ(runtimeErrorOf([] { decodeJob("{\"genes\": [1, \"x\"]}"); }),
            "not a walk job (a gene that is not a number): \"x\"");
}

TEST(WorkerProtocolTest, AnIncompleteResultIsARuntimeError) {
  const std::string missing = runtimeErrorOf([] { decodeResult("{\"fitness\": 1}"); });
  EXPECT_EQ(missing.rfind("not a walk result: [json.exception.out_of_range.403]", 0), 0u) << missing;
  EXPECT_NE(missing.find("key 'outcome' not found"), std::string::npos) << missing;
  const std::string full =
      "\"reason\":\"\",\"distance\":1,\"instability\":0,\"contacts\":2,\"fitness\":1,\"simulated_time\":2";
  EXPECT_EQ(
      runtimeErrorOf([&] { decodeResult("{\"outcome\":\"completed\"," + full + ",\"samples\":\"x\"}"); }),
      "not a walk result: samples is not a whole number: \"x\"");
  EXPECT_EQ(runtimeErrorOf([&] {
              decodeResult("{\"outcome\":1," + full + ",\"samples\":1}");
            }).rfind("not a walk result: [json.exception.type_error.302]", 0),
            0u);
}

// A count beyond a long was converted from a double (undefined behaviour, UBSan's
// float-cast-overflow); an unknown outcome was taken for "completed".
TEST(WorkerProtocolTest, AResultWithAnImpossibleCountOrOutcomeIsRefused) {
  const std::string rest =
      "\"reason\":\"\",\"distance\":1,\"instability\":0,\"contacts\":2,\"fitness\":1,\"simulated_time\":2";
  EXPECT_EQ(
      runtimeErrorOf([&] { decodeResult("{\"outcome\":\"completed\"," + rest + ",\"samples\":1e300}"); }),
      "not a walk result: samples is not a whole number: 1e+300");
  EXPECT_EQ(runtimeErrorOf([&] {
              decodeResult("{\"outcome\":\"completed\"," + rest + ",\"samples\":18446744073709551615}");
            }),
            "not a walk result: samples is not a whole number: 18446744073709551615");
  EXPECT_EQ(runtimeErrorOf([&] { decodeResult("{\"outcome\":\"flew\"," + rest + ",\"samples\":1}"); }),
            "not a walk result: unknown outcome \"flew\"");
  EXPECT_EQ(decodeResult("{\"outcome\":\"fell\"," + rest + ",\"samples\":1}").outcome, WalkOutcome::Fell);
}

TEST(WorkerProtocolTest, AnIncompleteSetupIsAnInputError) {
  const std::string message = testing::inputErrorOf([] { decodeSetup("{\"robot_source\": \"r.json\"}"); });
  EXPECT_EQ(message, "worker setup: not a complete setup: no key 'robot'") << message;
  EXPECT_EQ(testing::inputErrorOf([] { decodeSetup("nope"); }).rfind("worker setup: not valid JSON: ", 0),
            0u);
}

}  // namespace
}  // namespace leggen
