#include <cstdlib>
#include <string>

#include "sim/sweep/sweep.h"

namespace mocaman {
namespace {
int slurmVariable(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v) throw ConfigError(std::string("--shard slurm: ") + name + " is not set (not in a Slurm array task?)");
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  if (*end || n < 0 || n > 1000000)
    throw ConfigError(std::string("--shard slurm: ") + name + "=" + v + " is not an array index");
  return static_cast<int>(n);
}
}  // namespace

void shardFromSlurm(int& shard, int& shards) {
  // --array=0-3 and --array=1-4 both give shards 0..3 of 4 (a stepped or sparse array has
  // COUNT < MAX - MIN + 1 and is refused by runSweep's range check, not silently mis-sharded).
  const int id = slurmVariable("SLURM_ARRAY_TASK_ID"), min = slurmVariable("SLURM_ARRAY_TASK_MIN");
  const int count = slurmVariable("SLURM_ARRAY_TASK_COUNT"), max = slurmVariable("SLURM_ARRAY_TASK_MAX");
  if (max - min + 1 != count)
    throw ConfigError("--shard slurm: the array " + std::to_string(min) + "-" + std::to_string(max) + " has " +
                      std::to_string(count) + " tasks: use a contiguous array (--array=0-N or 1-N)");
  shard = id - min;
  shards = count;
}

}  // namespace mocaman
