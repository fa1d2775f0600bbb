#include "sim/concurrency/block_ring.h"

#include <stdexcept>

namespace mocaman {

BlockRing::BlockRing(int blocks, int producer_wake, int consumer_wake)
    : blocks_(blocks), producer_wake_(producer_wake), consumer_wake_(consumer_wake) {
  if (blocks < 2 || producer_wake < 1 || producer_wake > blocks - 1 || consumer_wake < 1 || consumer_wake > blocks - 1)
    throw std::logic_error("BlockRing: wake counts must be in [1, blocks - 1]");
}

int BlockRing::fill() {
  std::unique_lock<std::mutex> lock(mu_);
  if (freeBlocks() == 0 && !stopped_) {
    ++producer_waits_count_;
    // The waker clears the flag as it notifies, so one wait is notified once however long the
    // waiter takes to run again; a spurious return re-arms it.
    while (!stopped_ && freeBlocks() < producer_wake_) {
      producer_waits_ = true;
      producer_cv_.wait(lock);
    }
    producer_waits_ = false;
  }
  if (stopped_) return -1;
  filling_ = true;
  return next_fill_;
}

void BlockRing::filled() {
  std::lock_guard<std::mutex> lock(mu_);
  filling_ = false;
  next_fill_ = (next_fill_ + 1) % blocks_;
  ++ready_;
  if (consumer_waits_ && ready_ >= consumer_wake_) {
    consumer_waits_ = false;
    ++consumer_wakes_;
    consumer_cv_.notify_one();
  }
}

void BlockRing::close() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    filling_ = false;
    closed_ = true;
  }
  consumer_cv_.notify_one();
}

int BlockRing::read() {
  std::unique_lock<std::mutex> lock(mu_);
  if (reading_) {
    reading_ = false;
    next_read_ = (next_read_ + 1) % blocks_;
  }
  if (ready_ == 0 && !closed_) {
    wakeProducerIfDue();
    ++consumer_waits_count_;
    while (!closed_ && ready_ < consumer_wake_) {
      consumer_waits_ = true;
      consumer_cv_.wait(lock);
    }
    consumer_waits_ = false;
  }
  if (ready_ == 0) {  // closed and drained
    wakeProducerIfDue();
    return -1;
  }
  --ready_;
  reading_ = true;
  wakeProducerIfDue();  // after taking: the producer's count is what it will see
  return next_read_;
}

void BlockRing::wakeProducerIfDue() {
  if (producer_waits_ && freeBlocks() >= producer_wake_) {
    producer_waits_ = false;
    ++producer_wakes_;
    producer_cv_.notify_one();
  }
}

void BlockRing::stop() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopped_ = true;
  }
  producer_cv_.notify_one();
}

long BlockRing::producerWakes() const {
  std::lock_guard<std::mutex> lock(mu_);
  return producer_wakes_;
}

long BlockRing::producerWaits() const {
  std::lock_guard<std::mutex> lock(mu_);
  return producer_waits_count_;
}

long BlockRing::consumerWaits() const {
  std::lock_guard<std::mutex> lock(mu_);
  return consumer_waits_count_;
}

long BlockRing::consumerWakes() const {
  std::lock_guard<std::mutex> lock(mu_);
  return consumer_wakes_;
}

}  // namespace mocaman
