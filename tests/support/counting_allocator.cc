#include "tests/support/counting_allocator.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace mocaman::test {

void startCountingAllocations() {
  g_allocations = 0;
  g_counting = true;
}
long stopCountingAllocations() {
  g_counting = false;
  return g_allocations.load();
}
void setCountingAllocations(bool on) { g_counting = on; }
long countedAllocations() { return g_allocations.load(); }

}  // namespace mocaman::test
