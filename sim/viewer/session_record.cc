#include "sim/viewer/session_record.h"

#include "controller/yaml_reader.h"
#include "sim/io/atomic_file.h"

namespace mocaman {

void prepareSession(Scenario& sc, double duration_s) {
  if (sc.human.has_subject)
    throw ConfigError(sc.file + ": field 'human.subject': an interactive session puts a person at the handle, " +
                      "not a simulated worker (remove the subject)");
  sc.human.kind = HumanKind::kExternal;
  sc.human.script.clear();
  sc.duration_s = duration_s > 0 ? duration_s : kDefaultSessionLength_s;  // or until the window closes
  sc.resolved["duration_s"] = sc.duration_s;
  YAML::Node h = sc.resolved["human"];
  h["kind"] = "recorded";
  h["input_log"] = kInputLogName;
  h.remove("script");
  sc.resolved["end_after_script_s"] = 0.0;  // the log's end row ends the replay
}

void setPersonsHand(Run& run, PersonInput& person) { run.setHandInput(person.input(run.ticksDone(), run.world())); }

void writeSessionInputs(const std::string& dir, const PersonInput& person, long ticks) {
  writeFileAtomically(dir + "/" + kInputLogName, person.log().text(ticks));
}

}  // namespace mocaman
