#pragma once
// The project loader on arbitrary bytes. Beyond "no crash": a project that loads must
// survive a write/read round trip unchanged (the format's promise), and must go through
// the whole compile pipeline (structure check, causality, equations, tape) either to a
// model or to explained errors. Models that compile are simulated for a few steps.
#include "fuzz/fuzz_support.h"

#include "core/experiment/compiled_model.h"
#include "core/io/project_format.h"
#include "core/solve/simulation.h"

#include <algorithm>
#include <cmath>

namespace paynter::fuzz {

// A short, bounded simulation: each input must stay cheap for the fuzzer to make progress.
inline void simulateBriefly(CompiledModel& model)
{
    solve::SimulationRequest request;
    request.start = 0.0;
    request.stop = 1e-3;
    request.outputInterval = 1e-4;
    request.settings.maxSteps = 500;
    for (int v = 0; v < std::min(model.tape.variableCount(), 8); ++v)
        request.record.push_back(v);
    for (const SolverMethod method : { SolverMethod::Bdf, SolverMethod::Rk4 }) {
        request.settings.method = method;
        const auto result = solve::simulate(model.system, model.tape, request);
        if (!result)
            requireExplained(result.errors());
    }
}

inline void fuzzProjectReader(const std::uint8_t* data, std::size_t size)
{
    Diagnostics notes;
    auto project = io::readProject(bytes(data, size), QStringLiteral("fuzz.bgproj"), &notes);
    if (!project) {
        requireExplained(project.errors());
        return;
    }
    const QByteArray written = io::writeProject(project.value());
    const auto reread = io::readProject(written, QStringLiteral("rewritten.bgproj"));
    require(reread.ok(), "a loaded project does not load after writing it");
    require(reread.value() == project.value(), "write/read round trip changed the project");
    require(io::writeProject(reread.value()) == written, "writing is not deterministic");

    auto model = CompiledModel::build(project.value());
    if (!model) {
        requireExplained(model.errors());
        return;
    }
    simulateBriefly(model.value());
}

} // namespace paynter::fuzz
