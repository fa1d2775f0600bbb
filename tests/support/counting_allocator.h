// A counting global operator new for the no-allocation tests: link counting_allocator.cc into
// the test binary, then count what a piece of code allocates.
#pragma once

namespace mocaman::test {

void startCountingAllocations();  // resets the count and starts counting
long stopCountingAllocations();   // stops and returns how many operator new calls were seen
void setCountingAllocations(bool on);
long countedAllocations();

}  // namespace mocaman::test
