#pragma once
// What every benchmark row needs: where things are, how often to repeat, and the report
// the rows go into.
#include "harness.h"

#include <QString>

namespace paynter::bench {

struct BenchContext {
    QString sourceDir; // the repository
    QString workDir; // scratch files (CSV, exported matrices), inside the build directory
    QString selfPath; // this program, for child processes
    QString cliPath; // paynter-cli of the same build
    QString python; // /usr/bin/python3 (Debian's, with SciPy)
    int repeats = 7; // timed repetitions per measurement (medians)
    bool quick = false; // smaller sizes, for trying the harness out
    Report* report = nullptr;
};

void benchFlagship(BenchContext& context); // rows 1 and 2
void benchModelScaling(BenchContext& context); // row 3
void benchSimulationScaling(BenchContext& context); // row 4
void benchParallelSweep(BenchContext& context); // row 5
void benchEditing(BenchContext& context); // row 6
void benchExactSolver(BenchContext& context); // row 7
void benchArkode(BenchContext& context); // row 8

// Child process entry of row 4: simulates the chain of `modules` modules and prints JSON.
int simulateChainChild(int modules, int repeats);

} // namespace paynter::bench
