#include "catchopt/experiments/sweep_runner.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>
#include <utility>
#include <vector>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/experiments/cell_identity.hpp"
#include "catchopt/experiments/cell_profiles.hpp"
#include "catchopt/experiments/folder_lock.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/run_info.hpp"

namespace catchopt::experiments {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

bool writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// failure: "signal", "timeout" or "exception" (CellRecord::failure).
std::string errorResult(const std::string& message, const std::string& failure) {
  return nlohmann::json{{"status", "solver_error"}, {"message", message}, {"failure", failure}}.dump();
}

// The worker's side: read cell indices, answer "index \t worker_ms \t json".
[[noreturn]] void workerMain(int command_fd, int result_fd, const std::vector<Cell>& cells, const CellRunner& run_cell) {
  std::string buffer;
  char chunk[256];
  for (;;) {
    const std::size_t newline = buffer.find('\n');
    if (newline == std::string::npos) {
      const ssize_t n = ::read(command_fd, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) _exit(0);  // the parent is gone or done
      buffer.append(chunk, static_cast<std::size_t>(n));
      continue;
    }
    const int index = std::stoi(buffer.substr(0, newline));
    buffer.erase(0, newline + 1);
    const auto start = Clock::now();
    std::string result;
    try {
      result = run_cell(cells[static_cast<std::size_t>(index)]);
      // One line per answer: a result must not contain raw newlines.
      const auto parsed = nlohmann::json::parse(result, nullptr, false);
      result = parsed.is_object() && parsed.contains("status") ? parsed.dump()
                                                               : errorResult("cell runner returned no status", "exception");
    } catch (const std::exception& error) {
      result = errorResult(std::string("cell threw: ") + error.what(), "exception");
    } catch (...) {
      result = errorResult("cell threw a non-standard exception", "exception");
    }
    char head[64];
    std::snprintf(head, sizeof head, "%d\t%.6f\t", index, secondsSince(start) * 1e3);
    if (!writeAll(result_fd, head + result + "\n")) _exit(0);
  }
}

struct Worker {
  pid_t pid = -1;
  int command_fd = -1;
  int result_fd = -1;
  int cell = -1;  ///< index into cells, -1 when idle
  Clock::time_point started;
  std::string buffer;
};

Worker spawnWorker(const std::vector<Cell>& cells, const CellRunner& run_cell, const std::vector<Worker>& others) {
  int to_worker[2], from_worker[2];
  if (::pipe(to_worker) != 0 || ::pipe(from_worker) != 0) throw std::runtime_error("pipe failed");
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive a killed sweep
    ::signal(SIGINT, SIG_IGN);           // Ctrl-C is the parent's to handle
    for (const auto& other : others) {
      ::close(other.command_fd);
      ::close(other.result_fd);
    }
    ::close(to_worker[1]);
    ::close(from_worker[0]);
    workerMain(to_worker[0], from_worker[1], cells, run_cell);
  }
  ::close(to_worker[0]);
  ::close(from_worker[1]);
  Worker worker;
  worker.pid = pid;
  worker.command_fd = to_worker[1];
  worker.result_fd = from_worker[0];
  return worker;
}

void stopWorker(Worker& worker, bool kill_it) {
  if (worker.pid <= 0) return;
  if (kill_it) ::kill(worker.pid, SIGKILL);
  ::close(worker.command_fd);
  ::close(worker.result_fd);
  int status = 0;
  ::waitpid(worker.pid, &status, 0);
  worker.pid = -1;
}

std::string deathReason(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return "worker died";
  if (WIFSIGNALED(status)) {
    return "worker died: signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  }
  if (WIFEXITED(status)) return "worker exited with status " + std::to_string(WEXITSTATUS(status));
  return "worker died";
}

class ProgressReporter {
 public:
  ProgressReporter(ProgressMode mode, double interval_s, long long total, long long already_done)
      : mode_(mode), interval_s_(interval_s), total_(total), first_(already_done), start_(Clock::now()), last_(start_) {
    if (mode_ == ProgressMode::kAuto) mode_ = ::isatty(STDERR_FILENO) ? ProgressMode::kBar : ProgressMode::kLines;
  }

  void update(long long done, long long failures, bool final = false) {
    if (mode_ == ProgressMode::kNone) return;
    const double elapsed = secondsSince(start_);
    const bool due = mode_ == ProgressMode::kBar ? secondsSince(last_) >= 0.1 : secondsSince(last_) >= interval_s_;
    if (!final && !due) return;
    last_ = Clock::now();
    // The rate counts the cells run now, not those found stored.
    const double rate = elapsed > 0.0 ? static_cast<double>(done - first_) / elapsed : 0.0;
    const double eta = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
    char line[200];
    if (mode_ == ProgressMode::kBar) {
      constexpr int kWidth = 30;
      const int filled = total_ > 0 ? static_cast<int>(kWidth * done / total_) : kWidth;
      std::string bar(static_cast<std::size_t>(filled), '=');
      bar.resize(kWidth, ' ');
      std::snprintf(line, sizeof line, "\r[%s] %lld/%lld  %.1f cells/s  ETA %.0f s  failures %lld ", bar.c_str(),
                    done, total_, rate, eta, failures);
      std::fputs(line, stderr);
      if (final) std::fputc('\n', stderr);
    } else {
      std::snprintf(line, sizeof line, "sweep: %lld/%lld cells, %.1f cells/s, ETA %.0f s, failures %lld\n", done,
                    total_, rate, eta, failures);
      std::fputs(line, stderr);
    }
    std::fflush(stderr);
  }

 private:
  ProgressMode mode_;
  double interval_s_;
  long long total_;
  long long first_;
  Clock::time_point start_, last_;
};

// The sweep's identity: its cells' keys in order. Shards of one sweep
// share it, which is how merge knows they belong together.
std::string sweepIdentity(const std::vector<std::string>& keys) {
  std::string joined;
  for (const auto& key : keys) joined += key + "\n";
  return sha256Hex(joined);
}

std::string shardText(const Shard& shard) { return std::to_string(shard.index) + "/" + std::to_string(shard.count); }

void prepareDatabase(ResultStore& store, const SweepSpec& spec, const SweepOptions& options,
                     const std::vector<Cell>& cells, const std::vector<std::string>& keys, SweepSummary& summary) {
  if (store.count() > 0 && !options.resume) {
    throw InputError(options.out_dir + " already holds " + std::to_string(store.count()) +
                     " results: pass --resume to continue that sweep, or choose another --out");
  }
  const auto stored_shard = store.meta("shard");
  if (stored_shard && store.count() > 0 && *stored_shard != shardText(options.shard)) {
    throw InputError(options.out_dir + " holds shard " + *stored_shard + ", not " + shardText(options.shard) +
                     ": resume it with the same --shard, or choose another --out");
  }
  store.setMeta("spec_path", spec.source_path);
  store.setMeta("spec_text", spec.source_text);
  store.setMeta("scenario_path", spec.scenario_path);
  store.setMeta("sweep_identity", sweepIdentity(keys));
  store.setMeta("shard", shardText(options.shard));
  store.setMeta("cells_in_sweep", std::to_string(cells.size()));
  for (const auto& [key, value] : options.meta) store.setMeta(key, value);
  // Every cell of the whole sweep counts as current, so a shard's database
  // never calls another shard's cells stale after a merge.
  std::vector<std::pair<std::string, int>> current;
  for (const Cell& cell : cells) current.emplace_back(keys[static_cast<std::size_t>(cell.index)], cell.index);
  store.markCurrent(current);
  const auto stale = store.staleKeys();
  summary.stale = static_cast<long long>(stale.size());
  if (options.prune) summary.pruned = store.pruneStale();
  if (options.retry_failed) summary.retried = store.removeRetryableFailures();
}

/// The parent's event loop: hands pending cells to idle workers, reads their
/// answers, replaces a worker that died or timed out (its cell recorded as
/// solver_error with the reason) and stores every result as it arrives.
class Scheduler {
 public:
  Scheduler(const std::vector<Cell>& cells, const std::vector<std::string>& keys, const CellRunner& run_cell,
            const SweepOptions& options, ResultStore& store, SweepSummary& summary, ProgressReporter& progress,
            std::deque<int> pending)
      : cells_(cells),
        keys_(keys),
        run_cell_(run_cell),
        options_(options),
        store_(store),
        summary_(summary),
        progress_(progress),
        info_(currentRunInfo()),
        pending_(std::move(pending)),
        done_(summary.skipped) {}

  /// Workers must be forked before this process starts any thread.
  void run() {
    const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int jobs = std::min<int>(options_.jobs > 0 ? options_.jobs : hardware, static_cast<int>(pending_.size()));
    ::signal(SIGPIPE, SIG_IGN);
    for (int k = 0; k < jobs; ++k) workers_.push_back(spawnWorker(cells_, run_cell_, workers_));
    for (auto& worker : workers_) assign(worker);
    std::vector<pollfd> fds(workers_.size());
    for (;;) {
      bool busy = false;
      for (std::size_t k = 0; k < workers_.size(); ++k) {
        fds[k] = {workers_[k].result_fd, POLLIN, 0};
        busy = busy || workers_[k].cell >= 0;
      }
      if (!busy) break;
      ::poll(fds.data(), fds.size(), 200);
      for (std::size_t k = 0; k < workers_.size(); ++k) serve(workers_[k], fds[k].revents);
      progress_.update(done_, failures_);
    }
    for (auto& worker : workers_) stopWorker(worker, false);
    progress_.update(done_, failures_, true);
  }

 private:
  /// One busy worker after poll: a complete answer is recorded and the
  /// worker given the next cell; a dead or timed-out one is replaced.
  void serve(Worker& worker, short revents) {
    if (worker.cell < 0) return;
    bool died = false;
    if (revents & (POLLIN | POLLHUP | POLLERR)) {
      char chunk[4096];
      const ssize_t n = ::read(worker.result_fd, chunk, sizeof chunk);
      if (n > 0) {
        worker.buffer.append(chunk, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        died = true;
      }
    }
    const std::size_t newline = worker.buffer.find('\n');
    if (newline != std::string::npos) {
      const std::string line = worker.buffer.substr(0, newline);
      worker.buffer.erase(0, newline + 1);
      const auto tab1 = line.find('\t');
      const auto tab2 = line.find('\t', tab1 + 1);
      record(worker.cell, std::stod(line.substr(tab1 + 1, tab2 - tab1 - 1)), line.substr(tab2 + 1));
      worker.cell = -1;
      assign(worker);
      return;
    }
    std::string reason, failure;
    if (died) {
      failure = "signal";
      ::close(worker.command_fd);
      ::close(worker.result_fd);
      reason = deathReason(worker.pid);
      worker.pid = -1;
    } else if (secondsSince(worker.started) > options_.cell_timeout_s) {
      stopWorker(worker, true);
      char text[64];
      std::snprintf(text, sizeof text, "timeout after %.0f s", options_.cell_timeout_s);
      reason = text;
      failure = "timeout";
    } else {
      return;
    }
    ++summary_.worker_deaths;
    record(worker.cell, secondsSince(worker.started) * 1e3, errorResult(reason, failure));
    worker = spawnWorker(cells_, run_cell_, othersThan(worker));
    assign(worker);
  }

  void record(int index, double worker_ms, const std::string& result_json) {
    const Cell& cell = cells_[static_cast<std::size_t>(index)];
    CellRecord row;
    row.key = keys_[static_cast<std::size_t>(index)];
    row.index = cell.index;
    row.label = cell.key();
    row.parameters_json = cell.toJson();
    auto parsed = nlohmann::json::parse(result_json, nullptr, false);
    // A worker's "profiles" (store: profiles / trajectory) go to their own
    // table, not into the result text every query reads.
    if (parsed.is_object() && parsed.contains("profiles")) {
      try {
        row.profiles = profilesFromJson(parsed["profiles"]);
      } catch (const InputError&) {
        row.profiles.clear();  // a malformed answer keeps its figures, loses only its arrays
      }
      parsed.erase("profiles");
    }
    row.status = parsed.is_object() && parsed.contains("status") && parsed["status"].is_string()
                     ? parsed["status"].get<std::string>()
                     : "solver_error";
    if (parsed.is_object() && parsed.contains("failure") && parsed["failure"].is_string()) {
      row.failure = parsed["failure"].get<std::string>();
    }
    row.result_json = parsed.is_discarded() ? result_json : parsed.dump();
    row.git_revision = info_.git_revision;
    row.build_type = info_.build_type;
    row.host = info_.host;
    row.worker_ms = worker_ms;
    row.finished_at = utcTimestamp();
    const auto store_start = Clock::now();
    store_.insert(row);
    summary_.store_s += secondsSince(store_start);
    summary_.worker_s += worker_ms / 1e3;
    ++summary_.ran;
    ++done_;
    if (std::find(options_.result_statuses.begin(), options_.result_statuses.end(), row.status) ==
        options_.result_statuses.end()) {
      ++summary_.failed;
      ++failures_;
    }
  }

  std::vector<Worker> othersThan(const Worker& self) const {
    std::vector<Worker> others;
    for (const auto& other : workers_) {
      if (&other != &self && other.pid > 0) others.push_back(other);
    }
    return others;
  }

  void assign(Worker& worker) {
    if (pending_.empty()) return;
    worker.cell = pending_.front();
    pending_.pop_front();
    worker.started = Clock::now();
    if (!writeAll(worker.command_fd, std::to_string(worker.cell) + "\n")) {
      // The worker died between cells: the cell never ran, so give it to a
      // fresh worker instead of recording a failure.
      const int cell = worker.cell;
      stopWorker(worker, true);
      worker = spawnWorker(cells_, run_cell_, othersThan(worker));
      worker.cell = cell;
      worker.started = Clock::now();
      writeAll(worker.command_fd, std::to_string(cell) + "\n");
    }
  }

  const std::vector<Cell>& cells_;
  const std::vector<std::string>& keys_;
  const CellRunner& run_cell_;
  const SweepOptions& options_;
  ResultStore& store_;
  SweepSummary& summary_;
  ProgressReporter& progress_;
  const RunInfo info_;
  std::deque<int> pending_;
  std::vector<Worker> workers_;
  long long done_;
  long long failures_ = 0;
};

}  // namespace

bool SweepOptions::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (jobs < 0) return fail("jobs must be >= 0 (0: one per core)");
  if (out_dir.empty()) return fail("an output folder is needed");
  if (!(cell_timeout_s > 0.0)) return fail("cell_timeout_s must be > 0");
  if (!(progress_interval_s > 0.0)) return fail("progress_interval_s must be > 0");
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) return fail("shard must satisfy 1 <= i <= n");
  if (result_statuses.empty()) return fail("result_statuses must name at least one status");
  return true;
}

std::vector<std::string> cellKeys(const std::vector<Cell>& cells, const CellInputs& cell_inputs) {
  std::vector<std::string> keys;
  keys.reserve(cells.size());
  std::set<std::string> seen;
  for (const Cell& cell : cells) {
    keys.push_back(cellKeyOf(cell_inputs ? cell_inputs(cell) : parameterCellInputs(cell)));
    // Two cells with one set of inputs (a parameter the scenario ignores,
    // or repeated values) would be one stored result under two indices.
    if (!seen.insert(keys.back()).second) {
      throw InputError("sweep cells " + cell.key() + " and an earlier one have identical inputs: drop the repeated value");
    }
  }
  return keys;
}

SweepSummary runSweep(const SweepSpec& spec, const SweepOptions& options, const CellRunner& run_cell,
                      const CellInputs& cell_inputs) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("sweep options: " + error);
  makeOutputFolder(options.out_dir);
  const FolderLock lock(options.out_dir);
  SweepSummary summary;
  summary.database = (std::filesystem::path(options.out_dir) / "results.sqlite").string();
  const std::vector<Cell> cells = spec.cells();
  const std::vector<std::string> keys = cellKeys(cells, cell_inputs);
  ResultStore store(summary.database);
  prepareDatabase(store, spec, options, cells, keys, summary);

  const std::set<std::string> stored = store.storedKeys();
  std::deque<int> pending;
  for (const Cell& cell : cells) {
    if (!options.shard.contains(cell)) continue;
    ++summary.total;
    if (stored.count(keys[static_cast<std::size_t>(cell.index)])) {
      ++summary.skipped;
    } else {
      pending.push_back(cell.index);
    }
  }
  const auto start = Clock::now();
  ProgressReporter progress(options.progress, options.progress_interval_s, summary.total, summary.skipped);
  if (!pending.empty()) {
    progress.update(summary.skipped, 0);
    Scheduler(cells, keys, run_cell, options, store, summary, progress, std::move(pending)).run();
  }
  summary.wall_s = secondsSince(start);
  store.checkpoint();
  return summary;
}

SweepStatus sweepStatus(const SweepSpec& spec, const std::string& dir, const CellInputs& cell_inputs) {
  const std::string path = (std::filesystem::path(dir) / "results.sqlite").string();
  if (!std::filesystem::exists(path)) throw InputError(path + ": no results database there");
  const ResultStore store(path, StoreMode::kReadOnly);
  SweepStatus status;
  status.shard = store.meta("shard").value_or("1/1");
  const Shard shard = parseShard(status.shard);
  const std::vector<Cell> cells = spec.cells();
  const std::vector<std::string> keys = cellKeys(cells, cell_inputs);
  std::map<std::string, std::string> stored;  // key -> status
  for (const auto& record : store.all(true)) stored[record.key] = record.status;
  const std::set<std::string> current(keys.begin(), keys.end());
  for (const Cell& cell : cells) {
    if (!shard.contains(cell)) continue;
    ++status.cells;
    const auto found = stored.find(keys[static_cast<std::size_t>(cell.index)]);
    if (found == stored.end()) {
      ++status.missing;
      continue;
    }
    ++status.done;
    if (found->second == "solver_error") ++status.failed;
  }
  for (const auto& [key, cell_status] : stored) status.stale += current.count(key) == 0 ? 1 : 0;
  return status;
}

}  // namespace catchopt::experiments
