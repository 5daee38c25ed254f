// Row 6: the cost of one edit in the core, ahead of the GUI: on a 1,000-element project,
// one bond added through the Document, then causality and equations brought up to date
// (CompiledModel::build of the new project: check, causality, equations, tape).
#include "bench_context.h"
#include "chain_model.h"

#include "core/causality/causality.h"
#include "core/equations/system_builder.h"
#include "core/equations/tape.h"
#include "core/experiment/compiled_model.h"
#include "core/model/document.h"
#include "core/model/domain_check.h"
#include "core/model/validation.h"

namespace paynter::bench {

void benchEditing(BenchContext& context)
{
    Report& report = *context.report;
    constexpr int modules = 200; // 5 elements each, plus the force: 1,002 elements
    Document document(chainProject(modules, false));
    const Bond added = lastChainBond(modules);
    const int repeats = std::max(context.repeats, 21); // cheap: more samples, steadier median
    std::vector<double> total, totalCpu, strokes, strokesCpu, add, validate, causal, equations, tape,
        dimensions;
    QString error;
    for (int r = 0; r < repeats && error.isEmpty(); ++r) {
        // What the editor needs to redraw causal strokes: the edit, the check, causality.
        {
            const Stopwatch watch;
            const BondId id = document.addBond(added);
            const Diagnostics structure = validateStructure(document.project().graph);
            auto assignment = causality::assign(document.project().graph);
            strokes.push_back(watch.wall());
            strokesCpu.push_back(watch.cpu());
            if (!id.valid() || structure.hasErrors() || !assignment) {
                error = QStringLiteral("the edit did not give a causal graph");
                break;
            }
            document.removeBond(id);
        }
        const Stopwatch watch;
        const BondId id = document.addBond(added);
        const double addSeconds = watch.cpu();
        auto compiled = CompiledModel::build(document.project());
        total.push_back(watch.wall());
        totalCpu.push_back(watch.cpu());
        add.push_back(addSeconds);
        if (!id.valid() || !compiled) {
            error = id.valid() ? compiled.errorText() : QStringLiteral("the Document refused the bond");
            break;
        }
        // The pieces, for where the time goes.
        const Project& project = document.project();
        Stopwatch t;
        const Diagnostics structure = validateStructure(project.graph);
        validate.push_back(t.cpu());
        t = Stopwatch();
        auto assignment = causality::assign(project.graph);
        causal.push_back(t.cpu());
        t = Stopwatch();
        auto system = equations::buildSystem(project, assignment.value());
        equations.push_back(t.cpu());
        t = Stopwatch();
        auto compiledTape = equations::Tape::compile(system.value());
        tape.push_back(t.cpu());
        t = Stopwatch();
        [[maybe_unused]] const ModelDimensions checked = checkDimensions(project, system->parameters);
        dimensions.push_back(t.cpu());
        document.removeBond(id);
    }
    const Timing tTotal = summarise(total), tStrokes = summarise(strokes);
    const Timing tTotalCpu = summarise(totalCpu), tStrokesCpu = summarise(strokesCpu);
    const bool met = error.isEmpty() && tTotal.median < 5e-3;
    report.addRow({ QStringLiteral("6"),
        QStringLiteral("edit: Document::addBond on a %1-element project, then CompiledModel::build (check, "
                       "causality, equations, tape)")
            .arg(document.project().graph.elements.size()),
        error.isEmpty() ? QStringLiteral(
            "wall %1, CPU %2 (in CPU: addBond %3, check %4, causality %5, equations %6, tape %7, units %8)")
                              .arg(formatSeconds(tTotal.median), formatSeconds(tTotalCpu.median),
                                  formatSeconds(median(add)), formatSeconds(median(validate)),
                                  formatSeconds(median(causal)), formatSeconds(median(equations)),
                                  formatSeconds(median(tape)), formatSeconds(median(dimensions)))
                        : error,
        QStringLiteral("-"), QStringLiteral("< 5 ms"),
        met ? QStringLiteral("met") : QStringLiteral("MISSED") });
    report.addRow({ QStringLiteral("6a"),
        QStringLiteral("  the part causal strokes need: addBond, check, causality::assign"),
        QStringLiteral("wall %1, CPU %2")
            .arg(formatSeconds(tStrokes.median), formatSeconds(tStrokesCpu.median)),
        QStringLiteral("-"), QStringLiteral("< 5 ms"),
        error.isEmpty() && tStrokes.median < 5e-3 ? QStringLiteral("met") : QStringLiteral("MISSED") });
    report.set(QStringLiteral("editing"),
        QJsonObject {
            { QStringLiteral("elements"), static_cast<int>(document.project().graph.elements.size()) },
            { QStringLiteral("total"), toJson(tTotal) }, { QStringLiteral("strokes"), toJson(tStrokes) },
            { QStringLiteral("totalCpu"), toJson(tTotalCpu) },
            { QStringLiteral("strokesCpu"), toJson(tStrokesCpu) },
            { QStringLiteral("addBond"), toJson(summarise(add)) },
            { QStringLiteral("validate"), toJson(summarise(validate)) },
            { QStringLiteral("causality"), toJson(summarise(causal)) },
            { QStringLiteral("equations"), toJson(summarise(equations)) },
            { QStringLiteral("tape"), toJson(summarise(tape)) },
            { QStringLiteral("dimensions"), toJson(summarise(dimensions)) },
            { QStringLiteral("error"), error } });
}

} // namespace paynter::bench
