#pragma once
// Splitting a parameter_sweep or monte_carlo over machines. Shard K of N (K from 1) runs
// the points [floor((K-1) n / N), floor(K n / N)) of the n points and keeps, for each,
// everything the whole run's result is computed from (metrics, the banded output, solver
// statistics, notes) in a shard file. Merging all N shard files recomputes the result
// with the same aggregation a whole run uses, so the files are byte-identical to it.
//
// A shard file records a fingerprint of the project and of the --set overrides; merging
// refuses shards whose fingerprint differs from the project given to merge.
#include "core/analysis/parallel_children.h"

#include <QByteArray>

namespace paynter::analysis {

struct ShardSpec {
    int index = 1; // K, 1 .. count
    int count = 1; // N
};

// "K/N" with 1 <= K <= N.
Result<ShardSpec> parseShard(const QString& text);

// The point indices of a shard.
std::vector<int> shardIndices(int points, const ShardSpec& shard);

// "E.shard-K-of-N"
QString shardBaseName(const QString& experiment, const ShardSpec& shard);

// The kinds that can be sharded.
bool isShardable(const QString& kind);

struct ShardOutput {
    QString baseName;
    QByteArray csv; // the shard's rows, formatted as in the whole run's CSV
    QByteArray json; // the shard file merge reads
};

Result<ShardOutput> runShard(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const ShardSpec& shard, const std::atomic<bool>* cancel,
    const QString& sourceDirectory);

// Joins shard files (their contents and names for messages) into the whole run's result.
// Every point must be present exactly once; all shards must come from the same
// experiment, kind, shard count, project and overrides.
// `sourceDirectory` is the project's folder, where library components are looked up.
Result<ExperimentResult> mergeShards(const Project& project, const Experiment& experiment,
    const std::vector<std::pair<QString, QByteArray>>& files, const QString& sourceDirectory = {});

} // namespace paynter::analysis
