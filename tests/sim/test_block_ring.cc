// BlockRing between two threads: every block arrives once and in order whatever the two sides'
// pace; a side that waits is woken at most once per wait and only for a whole batch (the point of
// the class); closing drains the ring and stopping frees a producer blocked on a full one.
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

// What the ring guarantees under any scheduling: a side that waits is woken at most once per wait,
// and a wait ends only once a batch is ready, so between two waits the side handles a whole batch.
// With `wake` blocks per batch, n blocks cost at most n / wake + 1 waits. (How many waits there are
// depends on the scheduler, so nothing asserts a lower bound.)
struct WaitCounts {
  long waits, wakes;
};

WaitCounts producerWaitsAgainstASlowConsumer(int blocks, int producer_wake, int n) {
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
  return {ring.producerWaits(), ring.producerWakes()};
}

TEST(BlockRing, AWaitingProducerFillsAWholeBatchBetweenWaits) {
  const int n = 200;
  for (int wake : {4, 1}) {
    const WaitCounts c = producerWaitsAgainstASlowConsumer(8, wake, n);
    EXPECT_LE(c.wakes, c.waits) << "wake " << wake;
    EXPECT_LE(c.waits, n / wake + 1) << "wake " << wake;
  }
}

TEST(BlockRing, AWaitingConsumerReadsAWholeBatchBetweenWaits) {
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
  EXPECT_LE(ring.consumerWakes(), ring.consumerWaits());
  EXPECT_LE(ring.consumerWaits(), n / 2 + 1);
}

// The policy itself, step by step: a producer waiting on a full ring of 8 with a batch of 4 is not
// woken while fewer than 4 blocks are free, and is woken exactly once when the fourth is.
TEST(BlockRing, AProducerIsWokenOnlyWhenItsBatchIsFree) {
  BlockRing ring(8, 4, 1);
  std::thread producer([&] {
    for (int i = 0; i < 9; ++i) {
      ring.fill();
      ring.filled();
    }
    ring.close();
  });
  while (ring.producerWaits() == 0) std::this_thread::yield();  // full, and waiting on the 9th
  // A block is handed back by the next read: after k reads, k - 1 blocks are free.
  for (int k = 1; k <= 4; ++k) {
    ASSERT_GE(ring.read(), 0);
    EXPECT_EQ(ring.producerWakes(), 0) << "after " << k << " reads";
  }
  ASSERT_GE(ring.read(), 0);  // the fourth block free
  EXPECT_EQ(ring.producerWakes(), 1);
  while (ring.read() >= 0) {
  }
  producer.join();
  EXPECT_EQ(ring.producerWakes(), 1);
  EXPECT_EQ(ring.producerWaits(), 1);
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
