// An interactive session written as a normal run: the scenario it runs (the person's hand in place
// of the script) and the input log that its resolved scenario replays (sim/human/recorded_hand.h).
#pragma once
#include <string>

#include "sim/runner/run.h"
#include "sim/scenario/scenario.h"
#include "sim/viewer/person_input.h"

namespace mocaman {

constexpr double kDefaultSessionLength_s = 600.0;
constexpr const char* kInputLogName = "inputs.csv";

// Throws ConfigError for a scenario with a simulated worker (human.subject). Makes the human
// external (the script dropped), sets the session's longest duration (`duration_s` <= 0:
// kDefaultSessionLength_s) and rewrites the resolved scenario so that it replays the input log
// (human.kind: recorded) instead, ending where the log ends.
void prepareSession(Scenario& sc, double duration_s);

// The person's input for the run's next tick, recorded.
void setPersonsHand(Run& run, PersonInput& person);

// Writes dir/inputs.csv atomically: every input up to `ticks` (the session's length).
void writeSessionInputs(const std::string& dir, const PersonInput& person, long ticks);

}  // namespace mocaman
