// The tee SIL puts between its own record and the DDS link: the link's
// accounts (up or down, frames lost behind its ring) must reach the loop
// through it, or the loop's telemetry_lost reads 0 whatever the link lost.
#include "hal/tee_telemetry.hpp"

#include <gtest/gtest.h>

#include "hal/fake/ring_telemetry.hpp"

namespace vigil::hal {
namespace {

TEST(TeeTelemetry, ReportsTheFramesBothSinksLost) {
  fake::RingTelemetry<> record, link;
  TeeTelemetry tee(record, link);
  EXPECT_EQ(tee.frames_lost(), 0u);
  link.lost = 3;  // the link's writer failed three writes
  EXPECT_EQ(tee.frames_lost(), 3u);
  record.lost = 1;
  EXPECT_EQ(tee.frames_lost(), 4u);
}

TEST(TeeTelemetry, TheLinkSaysWhetherItIsUpAndARefusalCountsAsADrop) {
  fake::RingTelemetry<> record, link;
  TeeTelemetry tee(record, link);
  EXPECT_TRUE(tee.link_up());
  EXPECT_TRUE(tee.publish(StatusFrame{}));
  link.down = true;
  EXPECT_FALSE(tee.link_up());
  EXPECT_FALSE(tee.publish(StatusFrame{}));
  EXPECT_EQ(record.status.size(), 2);  // the record still took both
}

}  // namespace
}  // namespace vigil::hal
