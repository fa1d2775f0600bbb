#include "sim/runner/event_log.h"

#include <cstdio>
#include <sstream>

#include "sim/io/csv_field.h"

namespace mocaman {
namespace {

const char* behaviourName(int b) { return b == 0 ? "low" : b == 1 ? "medium" : "high"; }

const char* stepName(StepKind k) {
  switch (k) {
    case StepKind::kPress: return "press";
    case StepKind::kMove: return "move";
    case StepKind::kWalk: return "walk";
    case StepKind::kTrace: return "trace";
    case StepKind::kPush: return "push";
    default: return "wait";
  }
}

}  // namespace

void EventLog::open(const std::string& path) {
  file_ = std::make_unique<AtomicFile>(path);
  file_->stream() << "time_s,kind,detail\n";
}

void EventLog::line(double t, const char* kind, const std::string& detail) {
  if (keep_) kept_.push_back(EventLine{t, kind, detail});
  if (!file_) return;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", t);
  file_->stream() << buf << "," << kind << "," << csvField(detail) << "\n";  // RFC 4180: geom names may hold commas
}

void EventLog::tick(double t, const HumanConfig& script, const HumanOutput& h, const ButtonMsg* msg,
                    const ModeEvents& ev, const ControllerStatus& st, const WorldEvents& wev, const std::string& tool) {
  if (!file_ && !keep_) return;
  if (h.step_started && h.step >= 0 && h.step < static_cast<int>(script.script.size()))
    line(t, "step", std::to_string(h.step) + " " + stepName(script.script[static_cast<size_t>(h.step)].kind));
  if (h.late_start) line(t, "late_start", std::to_string(h.step));
  for (size_t i = 0; i < 4; ++i)
    if (h.pins[i] && !pins_prev_[i]) line(t, "button_down", std::to_string(i + 1));
  pins_prev_ = h.pins;
  if (msg) {
    std::ostringstream d;
    d << msg->seq << " [" << msg->data[0] << " " << msg->data[1] << " " << msg->data[2] << " " << msg->data[3] << "]";
    line(t, "message", d.str());
  }
  if (ev.admittance_enabled) line(t, "mode", "admittance_on");
  if (ev.admittance_disabled) line(t, "mode", "admittance_off");
  if (ev.behaviour_changed) line(t, "mode", std::string("behaviour_") + behaviourName(st.behaviour));
  if (ev.priority_changed) line(t, "mode", st.priority == Priority::kLocomotion ? "locomotion" : "manipulation");
  if (ev.gripper_changed) line(t, "mode", st.gripper_closed ? "gripper_close" : "gripper_open");
  if (ev.tare) line(t, "mode", "tare");
  if (ev.ignored && msg) line(t, "ignored_message", std::to_string(msg->seq));
  if (wev.grasped) line(t, "grasp", tool);
  if (wev.released) line(t, "release", tool);
  if (st.fault_events != fault_events_seen_) {
    fault_events_seen_ = st.fault_events;
    line(t, "fault", std::to_string(st.faults));
  }
}

void EventLog::commit() {
  if (file_) file_->commit();
}

}  // namespace mocaman
