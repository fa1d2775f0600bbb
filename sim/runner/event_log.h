// EventLog: events.csv (time_s,kind,detail): script steps, button presses, board messages, mode
// changes, grasp and release, faults. Written atomically like every output.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "controller/button_board.h"
#include "controller/moca_man_controller.h"
#include "sim/human/human.h"
#include "sim/io/atomic_file.h"
#include "sim/world/world.h"

namespace mocaman {

struct EventLine {
  double time_s = 0.0;
  std::string kind, detail;
};

class EventLog {
 public:
  void open(const std::string& path);
  bool isOpen() const { return file_ != nullptr; }
  // Lines also kept in memory (the Python module's events), with their unrounded times.
  void keepLines() { keep_ = true; }
  const std::vector<EventLine>& lines() const { return kept_; }
  // One line: time, kind, detail.
  void line(double t, const char* kind, const std::string& detail);
  // Everything that happened this tick.
  void tick(double t, const HumanConfig& script, const HumanOutput& human, const ButtonMsg* msg, const ModeEvents& ev,
            const ControllerStatus& st, const WorldEvents& wev, const std::string& tool);
  void commit();

 private:
  std::unique_ptr<AtomicFile> file_;
  std::array<bool, 4> pins_prev_{};
  uint32_t fault_events_seen_ = 0;
  bool keep_ = false;
  std::vector<EventLine> kept_;
};

}  // namespace mocaman
