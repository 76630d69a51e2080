#pragma once
// mergeShards: joins the result folders of one sharded sweep into one.
//
// Sources are opened read-only (their files stay byte-identical, and a
// shard on a read-only disk merges). Every source must come from the same
// sweep (the same sweep_identity: the same cells with the same inputs) and
// name a distinct shard of it; shards left out are refused unless
// allow_missing, which warns naming them. The destination database is built
// in a temporary file in the destination folder, under its lock, and renamed
// over DEST/results.sqlite only when every source was accepted, so a
// refused merge leaves no half-written database behind. DEST/results.csv
// is written beside it. A source holding fewer cells than its shard has
// (its task died or was pre-empted before the end) is merged and named in
// MergeSummary::incomplete.

#include <string>
#include <vector>

namespace catchopt::experiments {

struct MergeSummary {
  long long cells = 0;                 ///< in the merged database
  int shard_count = 0;                 ///< n of the shards' i/n
  std::vector<std::string> missing;    ///< "i/n" of shards not given
  std::vector<long long> added;        ///< cells taken from each source, in order
  /// "i/n (k of m cells)" of the sources that lack cells of their shard.
  std::vector<std::string> incomplete;
  std::string database, csv;
};

MergeSummary mergeShards(const std::vector<std::string>& source_dirs, const std::string& dest_dir,
                         bool allow_missing);

}  // namespace catchopt::experiments
