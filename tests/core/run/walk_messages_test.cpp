// The binary walk and result messages of the cluster back end carry every double exactly.
#include "leggen/run/walk_messages.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

namespace leggen {
namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(WalkMessagesTest, AWalkArrivesExactly) {
  const std::vector<double> genes = {0.1,      -0.0,
                                     1e-310,   std::numeric_limits<double>::infinity(),
                                     -1e300,   std::numeric_limits<double>::quiet_NaN(),
                                     2.0 / 3.0};
  const std::string bytes = encodeWalkMessage(41, genes);
  EXPECT_EQ(bytes.size(), 12u + 8u * genes.size());  // compact: the genes' bytes and 12 more
  std::uint64_t setup = 0;
  std::vector<double> back;
  decodeWalkMessage(bytes, setup, back);
  EXPECT_EQ(setup, 41u);
  ASSERT_EQ(back.size(), genes.size());
  for (std::size_t i = 0; i < genes.size(); ++i) EXPECT_TRUE(sameBits(back[i], genes[i])) << i;
  EXPECT_THROW(decodeWalkMessage(bytes.substr(0, bytes.size() - 1), setup, back), std::runtime_error);
  EXPECT_THROW(decodeWalkMessage(bytes + "x", setup, back), std::runtime_error);
  EXPECT_THROW(decodeWalkMessage("", setup, back), std::runtime_error);
}

TEST(WalkMessagesTest, AResultArrivesExactly) {
  WalkResult r;
  r.outcome = WalkOutcome::Fell;
  r.reason = "every endpoint off the ground for 2 s";
  r.distance = 1.0 / 3.0;
  r.instability = 5e-324;
  r.contacts = -0.0;
  r.fitness = -123.456789012345678;
  r.simulatedTime = 7.25;
  r.samples = 1234567890123;
  const WalkResult back = decodeResultMessage(encodeResultMessage(r));
  EXPECT_EQ(back.outcome, r.outcome);
  EXPECT_EQ(back.reason, r.reason);
  EXPECT_TRUE(sameBits(back.distance, r.distance));
  EXPECT_TRUE(sameBits(back.instability, r.instability));
  EXPECT_TRUE(sameBits(back.contacts, r.contacts));
  EXPECT_TRUE(sameBits(back.fitness, r.fitness));
  EXPECT_TRUE(sameBits(back.simulatedTime, r.simulatedTime));
  EXPECT_EQ(back.samples, r.samples);
  std::string bad = encodeResultMessage(r);
  bad[0] = 9;  // no such outcome
  EXPECT_THROW(decodeResultMessage(bad), std::runtime_error);
  EXPECT_THROW(decodeResultMessage(encodeResultMessage(r).substr(0, 20)), std::runtime_error);
}

}  // namespace
}  // namespace leggen
