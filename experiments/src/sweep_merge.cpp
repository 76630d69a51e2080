#include "catchopt/experiments/sweep_merge.hpp"

#include <unistd.h>

#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/folder_lock.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/sweep_spec.hpp"

namespace catchopt::experiments {

namespace fs = std::filesystem;

namespace {

struct Source {
  std::string dir;
  std::unique_ptr<ResultStore> store;
  Shard shard;
};

std::vector<Source> openSources(const std::vector<std::string>& dirs) {
  std::vector<Source> sources;
  for (const auto& dir : dirs) {
    const fs::path path = fs::path(dir) / "results.sqlite";
    if (!fs::exists(path)) throw InputError(path.string() + ": no results database there");
    Source source;
    source.dir = dir;
    source.store = std::make_unique<ResultStore>(path.string(), StoreMode::kReadOnly);
    source.shard = parseShard(source.store->meta("shard").value_or("1/1"));
    sources.push_back(std::move(source));
  }
  return sources;
}

// Every source of one sweep, each shard once: returns the shards missing.
std::vector<std::string> checkSources(const std::vector<Source>& sources) {
  const auto identity = sources.front().store->meta("sweep_identity").value_or("");
  const int count = sources.front().shard.count;
  std::map<int, std::string> seen;
  for (const auto& source : sources) {
    if (source.store->meta("sweep_identity").value_or("") != identity) {
      throw InputError(source.dir + ": from another sweep than " + sources.front().dir +
                       " (different cells or inputs): merge only shards of one sweep");
    }
    if (source.shard.count != count) {
      throw InputError(source.dir + ": shard of " + std::to_string(source.shard.count) + ", " + sources.front().dir +
                       " of " + std::to_string(count));
    }
    const auto [where, fresh] = seen.emplace(source.shard.index, source.dir);
    if (!fresh) {
      throw InputError(source.dir + " and " + where->second + " are both shard " + std::to_string(source.shard.index) +
                       "/" + std::to_string(count));
    }
  }
  std::vector<std::string> missing;
  for (int k = 1; k <= count; ++k) {
    if (!seen.count(k)) missing.push_back(std::to_string(k) + "/" + std::to_string(count));
  }
  return missing;
}

// Cells of shard i/n in a sweep of `cells` cells (round robin, Shard::contains).
long long cellsInShard(long long cells, const Shard& shard) {
  const long long first = shard.index - 1;
  return cells > first ? (cells - first + shard.count - 1) / shard.count : 0;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

}  // namespace

MergeSummary mergeShards(const std::vector<std::string>& source_dirs, const std::string& dest_dir, bool allow_missing) {
  if (source_dirs.empty()) throw InputError("merge: no source folders");
  std::error_code error;
  for (const auto& dir : source_dirs) {
    if (fs::exists(dest_dir) && fs::equivalent(dir, dest_dir, error)) {
      throw InputError(dir + ": a source cannot be the destination (--out)");
    }
  }
  const std::vector<Source> sources = openSources(source_dirs);
  MergeSummary summary;
  summary.shard_count = sources.front().shard.count;
  summary.missing = checkSources(sources);
  if (!summary.missing.empty() && !allow_missing) {
    throw InputError("merge: shards " + joined(summary.missing) + " not given (pass --allow-missing to merge the rest)");
  }

  const FolderLock lock(dest_dir);
  summary.database = (fs::path(dest_dir) / "results.sqlite").string();
  const std::string temporary = (fs::path(dest_dir) / (".results.sqlite.merging-" + std::to_string(::getpid()))).string();
  fs::remove(temporary, error);
  {
    ResultStore merged(temporary);
    const ResultStore& first = *sources.front().store;
    for (const char* key : {"spec_path", "spec_text", "scenario_path", "sweep_identity", "cells_in_sweep"}) {
      if (auto value = first.meta(key)) merged.setMeta(key, *value);
    }
    merged.setMeta("shard", "1/1");
    std::set<std::string> present;
    for (const auto& source : sources) {
      long long added = 0;
      for (auto& record : source.store->all()) {
        if (!present.insert(record.key).second) continue;  // one key: the same inputs, one result
        record.profiles = source.store->profiles(record.key);
        merged.insert(record);
        ++added;
      }
      summary.added.push_back(added);
      const auto in_sweep = source.store->meta("cells_in_sweep");
      if (in_sweep) {
        const long long expected = cellsInShard(std::stoll(*in_sweep), source.shard);
        const long long stored = static_cast<long long>(source.store->all().size());
        if (stored < expected) {
          summary.incomplete.push_back(std::to_string(source.shard.index) + "/" + std::to_string(source.shard.count) +
                                       " (" + std::to_string(stored) + " of " + std::to_string(expected) + " cells, " +
                                       source.dir + ")");
        }
      }
    }
    summary.cells = merged.count();
    merged.checkpoint();
  }
  // A WAL left by an earlier database of that name would be replayed into the new one.
  for (const char* suffix : {"-wal", "-shm"}) fs::remove(summary.database + suffix, error);
  fs::rename(temporary, summary.database, error);
  if (error) throw InputError(summary.database + ": cannot move the merged database into place (" + error.message() + ")");

  summary.csv = (fs::path(dest_dir) / "results.csv").string();
  ResultStore(summary.database, StoreMode::kReadOnly).exportCsv(summary.csv);
  return summary;
}

}  // namespace catchopt::experiments
