// BlockRing: the bookkeeping of a ring of blocks that one thread fills and another reads, in order
// (the blocks themselves are the user's, indexed 0 .. blocks-1). A side waits only when the ring
// leaves it nothing to do, and is woken only once the other side has made a batch of blocks ready
// for it (its wake count): a wake is a futex system call of microseconds, which a 1 kHz loop must
// not pay per block. The loop's side asks for 1 (it must go on at once), a helper thread for more.
#pragma once
#include <condition_variable>
#include <mutex>

namespace mocaman {

class BlockRing {
 public:
  // `producer_wake` free blocks wake a waiting producer, `consumer_wake` filled ones a waiting
  // consumer; each in [1, blocks - 1], so that the side that waits can always be woken.
  BlockRing(int blocks, int producer_wake, int consumer_wake);

  // Producer. The block to fill next, waiting while none is free; -1 once the consumer stopped.
  int fill();
  void filled();  // the block from fill() is ready for the consumer
  void close();   // no more blocks (one taken by fill() and not filled is dropped)

  // Consumer. The block read before is handed back, then the next filled one is returned, waiting
  // while none is; -1 once the producer closed and every filled block was read.
  int read();
  void stop();  // the consumer quits: a producer waiting in fill() gets -1

  // A test's view of the wake policy: how often each side began to wait, and how often the other
  // side woke it (at most once per wait, and only once a batch was ready for it).
  long producerWaits() const;
  long consumerWaits() const;
  long producerWakes() const;
  long consumerWakes() const;

 private:
  void wakeProducerIfDue();  // with mu_ held
  int freeBlocks() const { return blocks_ - ready_ - (filling_ ? 1 : 0) - (reading_ ? 1 : 0); }
  const int blocks_, producer_wake_, consumer_wake_;
  mutable std::mutex mu_;
  std::condition_variable producer_cv_, consumer_cv_;
  int ready_ = 0;                      // filled, not yet read, from next_read_ on
  int next_fill_ = 0, next_read_ = 0;  // ring positions
  bool filling_ = false, reading_ = false;
  bool producer_waits_ = false, consumer_waits_ = false;  // armed by a waiter, cleared by its waker
  bool closed_ = false, stopped_ = false;
  long producer_wakes_ = 0, consumer_wakes_ = 0;
  long producer_waits_count_ = 0, consumer_waits_count_ = 0;
};

}  // namespace mocaman
