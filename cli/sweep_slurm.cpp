#include "sweep_slurm.hpp"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <cctype>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"

namespace catchopt::cli {

namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string thisProgram() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error) throw InputError("--slurm: cannot find this program's path (" + error.message() + ")");
  return self.string();
}

std::string header(const std::string& name, const SlurmOptions& options, const fs::path& log) {
  std::string text = "#!/bin/bash\n#SBATCH --job-name=" + name + "\n#SBATCH --time=" + options.time + "\n";
  if (!options.partition.empty()) text += "#SBATCH --partition=" + options.partition + "\n";
  text += "#SBATCH --output=" + log.string() + "\n#SBATCH --chdir=" + fs::current_path().string() + "\n";
  return text;
}

// sbatch --parsable prints "jobid[;cluster]".
std::string submit(const std::string& arguments) {
  const std::string command = "sbatch --parsable " + arguments + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw InputError("--slurm: cannot run sbatch");
  std::string out;
  std::array<char, 256> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) out += buffer.data();
  const int status = ::pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  const std::string id = out.substr(0, out.find(';'));
  if (status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw InputError("--slurm: sbatch failed: " + (out.empty() ? std::string("no output") : out));
  }
  return id;
}

void writeScript(const fs::path& path, const std::string& text) {
  writeFileAtomically(path.string(), text);
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
}

// Slurm's --time forms M, M:S, H:M:S, D-H, D-H:M, D-H:M:S: the pattern
// (\d+-)?\d+(:\d\d){0,2}, matched by hand (std::regex trips GCC 12's
// maybe-uninitialized warning in the sanitized build).
bool isSlurmTime(const std::string& text) {
  std::size_t at = 0;
  const auto digits = [&](std::size_t least, std::size_t most) {
    std::size_t count = 0;
    while (at < text.size() && count < most && std::isdigit(static_cast<unsigned char>(text[at]))) ++at, ++count;
    return count >= least;
  };
  const std::size_t unlimited = text.size() + 1;
  if (!digits(1, unlimited)) return false;
  if (at < text.size() && text[at] == '-') {
    ++at;
    if (!digits(1, unlimited)) return false;
  }
  for (int group = 0; group < 2 && at < text.size() && text[at] == ':'; ++group) {
    ++at;
    if (!digits(2, 2)) return false;
  }
  return at == text.size();
}

}  // namespace

void submitSlurmSweep(const std::string& spec_path, const std::string& out_dir, const SlurmOptions& options) {
  if (options.array < 1) throw InputError("--array: need at least 1 task");
  if (options.cpus_per_task < 1) throw InputError("--cpus-per-task: need at least 1");
  if (!isSlurmTime(options.time)) {
    throw InputError("--time: expected HH:MM:SS (or D-HH:MM:SS), got '" + options.time + "'");
  }
  const fs::path out = fs::absolute(out_dir);
  const fs::path slurm = out / "slurm";
  fs::create_directories(slurm);
  const std::string program = quoted(thisProgram());
  const std::string spec = quoted(fs::absolute(spec_path).string());
  const std::string k = std::to_string(options.array);
  const std::string name = "catchopt-" + fs::path(spec_path).stem().string();

  std::string array = header(name, options, slurm / "shard-%a.log");
  array += "#SBATCH --array=1-" + k + "\n#SBATCH --cpus-per-task=" + std::to_string(options.cpus_per_task) + "\n\n";
  array += "# Task i runs shard i/" + k + " into its own folder; --resume makes a re-run of the\n"
           "# same index (after a failure or pre-emption) continue where it stopped. The\n"
           "# count is written out, not read from SLURM_ARRAY_TASK_COUNT, so a resubmitted\n"
           "# single index (sbatch --array=i) still runs shard i of " + k + ".\n";
  array += "exec " + program + " sweep " + spec + " --out " + quoted(out.string()) +
           "/shard-${SLURM_ARRAY_TASK_ID} --shard ${SLURM_ARRAY_TASK_ID}/" + k + " --resume --jobs ${SLURM_CPUS_PER_TASK:-1} --progress lines" +
           options.extra_sweep_flags + "\n";
  // afterany: the merge runs once every task has ended, succeeded or not.
  // It merges the shards that stored cells and names the others (no
  // database, or fewer cells than their shard has), exiting 1 so the job
  // reads as failed; re-running those tasks resumes them.
  const std::string out_quoted = quoted(out.string());
  std::string merge = header(name + "-merge", options, slurm / "merge.log");
  merge += "#SBATCH --cpus-per-task=1\n\n";
  merge += "out=" + out_quoted + "\nsources=()\nfailed=()\nfor i in $(seq 1 " + k + "); do\n"
           "  if [ -f \"$out/shard-$i/results.sqlite\" ]; then sources+=(\"$out/shard-$i\"); else failed+=(\"$i\"); fi\n"
           "done\n"
           "if [ ${#failed[@]} -gt 0 ]; then\n"
           "  echo \"merge: shards without a database (task failed before storing a cell): ${failed[*]}\" >&2\n"
           "fi\n"
           "if [ ${#sources[@]} -eq 0 ]; then\n"
           "  echo \"merge: no shard stored any cell; see $out/slurm/shard-*.log\" >&2\n  exit 1\nfi\n";
  merge += program + " merge \"${sources[@]}\" --out \"$out\" --allow-missing --fail-if-incomplete\n"
           "status=$?\n"
           "if [ $status -ne 0 ]; then\n"
           "  echo \"merge: re-run the failed or incomplete tasks (sbatch --array=I,J " +
           quoted((slurm / "array.sbatch").string()) + "), then sbatch " + quoted((slurm / "merge.sbatch").string()) +
           "\" >&2\nfi\nexit $status\n";
  writeScript(slurm / "array.sbatch", array);
  writeScript(slurm / "merge.sbatch", merge);

  if (options.dry_run) {
    std::cout << "# " << (slurm / "array.sbatch").string() << "\n" << array << "\n# " << (slurm / "merge.sbatch").string()
              << " (submitted with --dependency=afterany:ARRAY_JOB_ID)\n" << merge;
    return;
  }
  const std::string array_id = submit(quoted((slurm / "array.sbatch").string()));
  const std::string merge_id = submit("--dependency=afterany:" + array_id + " " + quoted((slurm / "merge.sbatch").string()));
  std::cout << "submitted array job " << array_id << " (" << k << " tasks) and merge job " << merge_id
            << " (after every task ends; it names failed or incomplete shards)\n"
            << "  watch:  squeue -j " << array_id << "," << merge_id << "   (or sacct -j " << array_id << "," << merge_id
            << ")\n"
            << "  re-run a failed task i:  sbatch --array=i " << (slurm / "array.sbatch").string()
            << "  then  sbatch " << (slurm / "merge.sbatch").string() << "\n"
            << "  logs:   " << slurm.string() << "/shard-*.log, merge.log\n";
}

std::string shardFromSlurmEnvironment() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (id == nullptr || count == nullptr) {
    throw InputError("--shard auto: SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT are not set (not in a Slurm job array)");
  }
  return std::string(id) + "/" + count;
}

}  // namespace catchopt::cli
