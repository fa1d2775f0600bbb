// BlockRing between two threads: every block arrives once and in order whatever the two sides'
// pace; a side that waits is woken once per `wake_after` blocks, not per block (the point of the
// class); closing drains the ring and stopping frees a producer blocked on a full one.
#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "sim/concurrency/block_ring.h"

namespace mocaman {
namespace {

using std::chrono::microseconds;

// The producer writes 0, 1, 2, ... into the blocks it fills; the consumer reads them back. Both
// pause at random, so each side sometimes waits on the other.
void checkOrder(int blocks, int producer_wake, int consumer_wake, int n, uint32_t seed) {
  BlockRing ring(blocks, producer_wake, consumer_wake);
  std::vector<long> data(static_cast<size_t>(blocks), -1);
  std::thread producer([&] {
    std::mt19937 rng(seed);
    for (long i = 0; i < n; ++i) {
      const int b = ring.fill();
      ASSERT_GE(b, 0);
      data[static_cast<size_t>(b)] = i;
      ring.filled();
      if (rng() % 7 == 0) std::this_thread::sleep_for(microseconds(rng() % 200));
    }
    ring.close();
  });
  std::mt19937 rng(seed + 1);
  long expected = 0;
  for (int b; (b = ring.read()) >= 0; ++expected) {
    ASSERT_EQ(data[static_cast<size_t>(b)], expected);
    data[static_cast<size_t>(b)] = -1;  // a block read twice would show -1
    if (rng() % 5 == 0) std::this_thread::sleep_for(microseconds(rng() % 200));
  }
  producer.join();
  EXPECT_EQ(expected, n);
}

TEST(BlockRing, EveryBlockOnceAndInOrder) {
  checkOrder(8, 4, 1, 3000, 1);  // NormalStream's policy
  checkOrder(4, 1, 2, 3000, 2);  // BackgroundCsv's policy
  checkOrder(2, 1, 1, 3000, 3);  // the smallest ring
}

// A producer far faster than its consumer waits on a full ring every time: woken per batch of
// `producer_wake` freed blocks it makes n / producer_wake round trips, woken per block it makes n.
long producerWakes(int blocks, int producer_wake, int n) {
  BlockRing ring(blocks, producer_wake, 1);
  std::thread producer([&] {
    for (int i = 0; i < n; ++i) {
      if (ring.fill() < 0) return;
      ring.filled();
    }
    ring.close();
  });
  while (ring.read() >= 0) std::this_thread::sleep_for(microseconds(100));
  producer.join();
  return ring.producerWakes();
}

TEST(BlockRing, AWaitingProducerIsWokenOncePerBatch) {
  const int n = 200;
  const long batched = producerWakes(8, 4, n), per_block = producerWakes(8, 1, n);
  EXPECT_GE(batched, n / 4 - 3);  // it did wait: the consumer is the slow side
  EXPECT_LE(batched, n / 4 + 1);
  EXPECT_GE(per_block, n - 10);  // the counter sees single-block wakes too
}

TEST(BlockRing, AWaitingConsumerIsWokenOncePerBatch) {
  const int n = 200;
  BlockRing ring(4, 1, 2);
  std::thread producer([&] {
    for (int i = 0; i < n; ++i) {
      std::this_thread::sleep_for(microseconds(100));
      ring.fill();
      ring.filled();
    }
    ring.close();
  });
  int read = 0;
  while (ring.read() >= 0) ++read;
  producer.join();
  EXPECT_EQ(read, n);
  EXPECT_GE(ring.consumerWakes(), n / 2 - 3);
  EXPECT_LE(ring.consumerWakes(), n / 2 + 1);
}

TEST(BlockRing, StopFreesAProducerOnAFullRingAndCloseEndsAnEmptyOne) {
  BlockRing full(4, 2, 1);
  int filled = 0;
  std::thread producer([&] {
    while (full.fill() >= 0) full.filled(), ++filled;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  full.stop();
  producer.join();
  EXPECT_EQ(filled, 4);  // a whole ring ahead, no more

  BlockRing empty(4, 1, 2);
  std::thread closer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    empty.fill();  // taken and never filled: dropped by close
    empty.close();
  });
  EXPECT_EQ(empty.read(), -1);
  closer.join();
}

TEST(BlockRing, RejectsWakeCountsThatCouldNeverBeMet) {
  EXPECT_THROW(BlockRing(4, 4, 1), std::logic_error);
  EXPECT_THROW(BlockRing(4, 1, 0), std::logic_error);
  EXPECT_THROW(BlockRing(1, 1, 1), std::logic_error);
  EXPECT_NO_THROW(BlockRing(4, 3, 3));
}

}  // namespace
}  // namespace mocaman
