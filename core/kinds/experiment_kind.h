#pragma once
// An experiment kind as data, as core/model/element_kind is for elements: its name, what it
// does, the settings of its "analysis" object (described field by field, so the editor builds
// its forms from them and the readers warn about keys not listed), and the functions that
// check, run and plot it. The table of kinds is core/kinds/experiment_kinds.cpp; each kind
// describes itself in its own files (core/analysis/<kind>_kind.cpp).
#include "core/experiment/experiment_result.h"
#include "core/kinds/setting_field.h"
#include "core/model/project.h"
#include "core/util/result.h"

#include <QMap>
#include <QString>
#include <QStringList>

#include <atomic>
#include <vector>

namespace paynter {

class LiveResult;

namespace analysis {
    class WorkerPool;
    struct PlotSpec;
    struct PointPlan;
    struct PointResult;
}

namespace kinds {

    // What every kind's run receives: the project, the caller's overrides (--set, a study's
    // point), a flag that stops it, the project file's folder (for data files and library
    // components), a live view to feed (may be nullptr) and the run's worker threads. The pool
    // (core/analysis/worker_pool.h) belongs to whoever made it; a study given none makes one
    // of its own `threads` (the outermost study of a run) and hands it to its children, so
    // nested studies share it and never start threads of their own.
    struct RunContext {
        const Project& project;
        QMap<QString, QString> overrides {};
        const std::atomic<bool>* cancel = nullptr;
        QString sourceDirectory {};
        LiveResult* live = nullptr;
        analysis::WorkerPool* pool = nullptr;
    };

    // The part of a study that splits into shards (core/analysis/shard.h): its points, and the
    // result from any subset of them.
    struct PointStudy {
        Result<analysis::PointPlan> (*plan)(const Project& project, const Experiment& experiment,
            const QMap<QString, QString>& overrides, const QString& sourceDirectory)
            = nullptr;
        ExperimentResult (*aggregate)(const analysis::PointPlan& plan, const Experiment& experiment,
            const std::vector<int>& indices, const std::vector<analysis::PointResult>& points)
            = nullptr;
    };

    struct ExperimentKind {
        QString name {}; // the file format's "kind"
        QString title {}; // for menus: "Parameter sweep"
        QString description {}; // one line: what it computes
        bool hasChildren
            = false; // runs other experiments of the project (a study); they flatten their own models
        std::vector<SettingField> settings {};
        // Everything `run` would refuse before it starts computing: the settings, the children,
        // the outputs; warnings for what it would warn about (unknown keys). Locations as run's.
        Diagnostics (*check)(const RunContext& context, const Experiment& experiment) = nullptr;
        Result<ExperimentResult> (*run)(const RunContext& context, const Experiment& experiment) = nullptr;
        analysis::PlotSpec (*plot)(const ExperimentResult& result) = nullptr;
        PointStudy shards {}; // empty for a kind that does not split
    };

} // namespace kinds
} // namespace paynter
