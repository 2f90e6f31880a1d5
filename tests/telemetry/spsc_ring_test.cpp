// The ring between the loop and the DDS writer thread: FIFO, refuses the
// newest when full, and loses or reorders nothing across two threads.
#include "hal/dds/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <thread>

namespace vigil::hal::dds {
namespace {

TEST(SpscRing, KeepsOrderAndRefusesTheNewestWhenFull) {
  SpscRing<int, 4> ring;
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(ring.try_push(i));
  EXPECT_FALSE(ring.try_push(99));  // full: the newest is dropped
  EXPECT_EQ(ring.size(), 4u);
  int v = -1;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(ring.try_pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(ring.try_pop(v));
  EXPECT_TRUE(ring.try_push(5));  // room again after the consumer took
  ASSERT_TRUE(ring.try_pop(v));
  EXPECT_EQ(v, 5);
}

TEST(SpscRing, WrapsAroundManyTimes) {
  SpscRing<std::uint64_t, 8> ring;
  std::uint64_t v = 0;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    ASSERT_TRUE(ring.try_push(i));
    ASSERT_TRUE(ring.try_push(i + 1000000));
    ASSERT_TRUE(ring.try_pop(v));
    EXPECT_EQ(v, i);
    ASSERT_TRUE(ring.try_pop(v));
    EXPECT_EQ(v, i + 1000000);
  }
  EXPECT_EQ(ring.size(), 0u);
}

// A frame-sized payload whose words must arrive together: a torn read
// (the consumer seeing a slot before the producer finished it) shows up as
// words that disagree.
struct Frame {
  std::uint64_t seq = 0;
  std::uint64_t words[15] = {};
};

TEST(SpscRing, TwoThreadsLoseNothingTheyAccepted) {
  constexpr std::uint64_t kFrames = 200000;
  SpscRing<Frame, 64> ring;
  std::uint64_t accepted = 0, refused = 0;  // the producer's; read after join
  std::atomic<bool> finished{false};
  std::thread producer([&] {
    for (std::uint64_t s = 0; s < kFrames; ++s) {
      Frame f;
      f.seq = s;
      for (std::uint64_t& w : f.words) w = s * 7 + 3;
      if (ring.try_push(f))
        ++accepted;
      else
        ++refused;
    }
    finished.store(true, std::memory_order_release);
  });
  std::uint64_t received = 0, last = 0, torn = 0, reordered = 0;
  Frame f;
  auto check = [&] {
    if (received > 0 && f.seq <= last) ++reordered;
    for (std::uint64_t w : f.words) torn += w != f.seq * 7 + 3;
    last = f.seq;
    ++received;
  };
  for (;;) {
    if (ring.try_pop(f)) {
      check();
    } else if (finished.load(std::memory_order_acquire)) {
      while (ring.try_pop(f)) check();  // what was pushed before `finished`
      break;
    } else {
      std::this_thread::yield();
    }
  }
  producer.join();
  EXPECT_EQ(accepted + refused, kFrames);
  EXPECT_EQ(received, accepted);
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(reordered, 0u);
  EXPECT_GT(received, 0u);
}

}  // namespace
}  // namespace vigil::hal::dds
