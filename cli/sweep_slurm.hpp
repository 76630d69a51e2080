#pragma once
// A sweep as a Slurm job array (docs/cluster.md): K array tasks, task i
// running `catchopt sweep SPEC --shard auto --resume` into DIR/shard-i with
// --jobs = its CPUs, and a merge job that runs after every task ended
// (afterany) and joins the shards of DIR/shard-1..K that stored cells into
// DIR, naming the failed or incomplete ones (and then exiting 1). A failed or pre-empted task
// is re-run by resubmitting its index (`sbatch --array=i DIR/slurm/array.sbatch`),
// which resumes its shard.

#include <string>

namespace catchopt::cli {

struct SlurmOptions {
  int array = 4;           ///< tasks K
  std::string partition;   ///< "" = the cluster's default
  std::string time = "01:00:00";
  int cpus_per_task = 1;
  bool dry_run = false;    ///< print the scripts, submit nothing
  std::string extra_sweep_flags;  ///< e.g. " --no-oracle --cell-timeout 60"
};

/// Writes DIR/slurm/array.sbatch and merge.sbatch, then submits both with
/// sbatch (or prints them with dry_run) and prints the job ids and the
/// command that watches them. Throws InputError for bad options or a failed
/// submission (sbatch's message in the line).
void submitSlurmSweep(const std::string& spec_path, const std::string& out_dir, const SlurmOptions& options);

/// The i/n of `--shard auto`: SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT
/// (the array being 1..K); InputError outside a job array.
std::string shardFromSlurmEnvironment();

}  // namespace catchopt::cli
