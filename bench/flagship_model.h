#pragma once
// Which model rows 1, 2 and 5 run: the flagship (projects/piezo-platform.bgproj with its
// experiment travel-x) once it exists and exports as a linear model with one sine input,
// else the 12-state stand-in bench/models/flagship-standin.bgproj.
#include "bench_context.h"
#include "state_space.h"

namespace paynter::bench {

struct FlagshipModel {
    QString path;
    QString experiment;
    bool standIn = true;
    QString label; // for the table
    QString note; // why the stand-in was used, when it was
    Project project;
    StateSpace model; // matrices as handed to the peers
    QString matrixSource; // where the matrices came from
};

Result<FlagshipModel> prepareFlagship(const BenchContext& context);

} // namespace paynter::bench
