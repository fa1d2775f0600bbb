// SIGINT and SIGTERM as requests to stop: the handler only records the signal; long loops (a run's
// ticks, a sweep's pool) poll stopSignal() and end at the next tick, so outputs are finished or
// discarded by the output protocol (sim/io/output_commit.h) instead of being cut mid-write.
#pragma once

namespace mocaman {

// Installs the handlers (once, from main). A second signal of the same kind ends the process at
// once, as without a handler.
void installStopHandlers();
// 0 until SIGINT or SIGTERM arrived, then its number.
int stopSignal();
// For tests and for code that simulates an interrupt.
void requestStop(int signal_number);

}  // namespace mocaman
