// A study run by the sweep executor (sim/sweep): the same pool, identity manifest, --resume,
// --shard and output protocol as a sweep; the tables are written by its completion hook, into
// the output before a staged one is committed.
#include <filesystem>

#include "sim/experiment/experiment.h"
#include "sim/experiment/study.h"
#include "sim/io/output_commit.h"

namespace mocaman {

int runStudy(const StudySpec& spec, const StudyOptions& opt) {
  SweepOptions so = opt.sweep;
  so.trajectories = true;  // every run keeps its directory
  so.command = "experiment";
  if (spec.table1) so.derive = [](const std::string& dir) { return table1PhaseLoads(dir); };
  if (so.shards == 1) so.complete = [&](const std::string& dir) { writeStudyTables(spec, dir, opt.plots); };
  return runSweepRuns(studySweep(spec), studySweepRuns(spec), so);
}

int mergeStudy(const StudySpec& spec, const std::vector<std::string>& shard_dirs, const std::string& out_dir,
               bool force, bool plots) {
  namespace fs = std::filesystem;
  const std::vector<SweepRunSpec> runs = studySweepRuns(spec);
  const int missing = mergeSweepRuns(studySweep(spec), runs, shard_dirs, out_dir, force);
  // Each run's directory from the shard that ran it, whole or not at all.
  for (const std::string& d : shard_dirs)
    for (const SweepRunSpec& r : runs) {
      const fs::path from = fs::path(d) / r.dir, to = fs::path(out_dir) / r.dir;
      if (!fs::is_directory(from) || fs::exists(to)) continue;
      OutputCommit copy(to.string(), OutputKind::kDirectory, false);
      fs::copy(from, copy.staging(), fs::copy_options::recursive | fs::copy_options::overwrite_existing);
      copy.commit();
    }
  if (missing == 0) writeStudyTables(spec, out_dir, plots);
  return missing;
}

}  // namespace mocaman
