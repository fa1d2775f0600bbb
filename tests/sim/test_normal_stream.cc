// NormalStream against drawing in the loop: the same numbers in the same order, bit for bit,
// across block and ring boundaries and with the drawer stalled by a full ring; a stream that is
// never read starts no thread and a stream dropped mid-block stops cleanly.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <iterator>
#include <random>
#include <thread>

#include "sim/noise/normal_stream.h"

namespace mocaman {
namespace {

TEST(NormalStream, GivesTheNumbersOfDrawingInTheLoop) {
  for (uint64_t seed : {1ull, 42ull, 0x9e3779b97f4a7c15ull}) {
    std::mt19937_64 engine(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    NormalStream stream(seed);
    // Five rings' worth, read in bursts with pauses so that the drawer fills the whole ring and waits.
    const int n = 5 * NormalStream::kBlocks * NormalStream::kDraws + 17;
    for (int i = 0; i < n; ++i) {
      if (i % 3000 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
      const double expected = normal(engine);
      ASSERT_EQ(stream.next(), expected) << "seed " << seed << ", draw " << i;
    }
  }
}

// Drawing ahead off (sweep --threads-per-run 1): the same numbers, from the caller's thread.
TEST(NormalStream, WithoutDrawingAheadGivesTheSameNumbersOnTheCallersThread) {
  auto threads = [] {
    return std::distance(std::filesystem::directory_iterator("/proc/self/task"), std::filesystem::directory_iterator());
  };
  NormalStream::setDrawAhead(false);
  NormalStream inline_stream(42);
  NormalStream::setDrawAhead(true);
  const auto before = threads();
  NormalStream ahead(42);
  const double first = inline_stream.next();
  EXPECT_EQ(threads(), before);  // no drawer
  EXPECT_EQ(ahead.next(), first);
  EXPECT_EQ(threads(), before + 1);  // the drawer of the stream that draws ahead
  std::mt19937_64 engine(42);
  std::normal_distribution<double> normal(0.0, 1.0);
  EXPECT_EQ(normal(engine), first);
  for (int i = 1; i < 3 * NormalStream::kBlocks * NormalStream::kDraws + 5; ++i) {
    const double expected = normal(engine);
    ASSERT_EQ(inline_stream.next(), expected) << "draw " << i;
    ASSERT_EQ(ahead.next(), expected) << "draw " << i;
  }
}

TEST(NormalStream, StopsCleanlyUnreadOrMidBlock) {
  { NormalStream unused(7); }
  NormalStream a(7), b(8);
  const double a0 = a.next();
  for (int i = 0; i < 10; ++i) b.next();
  EXPECT_NE(a0, b.next());  // different seeds, different numbers
}

}  // namespace
}  // namespace mocaman
