#include "core/analysis/chirp_response.h"

#include "core/analysis/frf_estimate.h"
#include "core/analysis/live_frf.h"
#include "core/analysis/resolved_outputs.h"
#include "core/solve/simulation.h"
#include "core/units/unit.h"

#include <QJsonArray>

#include <cmath>

namespace paynter::analysis {

namespace {

    bool isSource(ElementKind k)
    {
        using K = ElementKind;
        return k == K::Constant || k == K::Step || k == K::Ramp || k == K::Sine || k == K::CycloidalStep
            || k == K::Chirp || k == K::Table;
    }

    QString unusedName(const Graph& graph, const QString& base)
    {
        QString name = base;
        for (int i = 2; graph.elementByName(name); ++i)
            name = base + QString::number(i);
        return name;
    }

    Result<double> tableValue(const CompiledModel& model, const QString& name, const Subject& where)
    {
        const int index = model.system.parameters.indexOf(name);
        if (index < 0)
            return Result<double>::failure(where, QStringLiteral("no parameter '%1'").arg(name));
        return model.system.parameters.value(index);
    }

    struct Estimated {
        FrequencyResponse response;
        Peak peak;
    };

} // namespace

QStringList sweepResponseMetricKinds()
{
    return { QStringLiteral("frf_peak_frequency"), QStringLiteral("frf_peak_magnitude") };
}

std::vector<kinds::SettingField> sweepResponseSettings()
{
    using kinds::SettingType;
    std::vector<kinds::SettingField> fields {
        { .key = "input",
            .type = SettingType::Input,
            .help = "the signal source block to drive; a chirp keeps its own values unless set below, "
                    "another source is replaced by a chirp",
            .required = true },
        { .key = "amplitude",
            .type = SettingType::Number,
            .help = "chirp amplitude",
            .defaultText = "the chirp block's",
            .expression = true },
        { .key = "f_start",
            .type = SettingType::Number,
            .help = "start frequency",
            .defaultText = "the chirp block's",
            .expression = true,
            .unit = "Hz",
            .minimum = 0.0 },
        { .key = "f_stop",
            .type = SettingType::Number,
            .help = "stop frequency",
            .defaultText = "the chirp block's",
            .expression = true,
            .unit = "Hz",
            .minimum = 0.0 },
        { .key = "duration",
            .type = SettingType::Number,
            .help = "sweep duration",
            .defaultText = "the chirp block's",
            .expression = true,
            .unit = "s",
            .minimum = 0.0 },
        { .key = "mode",
            .type = SettingType::Choice,
            .help = "linear or logarithmic frequency rise",
            .defaultText = "the block's (linear)",
            .choices = { "linear", "log" } },
        { .key = "gate",
            .type = SettingType::Boolean,
            .help = "switch the chirp off after its duration, at a zero of the sine",
            .defaultText = "true" },
        { .key = "outputs",
            .type = SettingType::TextList,
            .help = "output names",
            .defaultText = "the experiment's outputs, else all" },
    };
    for (auto& field : frequencyGridSettings("f_start", "f_stop"))
        fields.push_back(std::move(field));
    return fields;
}

Result<SweepResponseSettings> readSweepResponseSettings(const Experiment& experiment, Diagnostics& notes)
{
    SettingsReader reader(experiment);
    SweepResponseSettings settings;
    Diagnostics errors;
    if (!reader.has(QStringLiteral("input"))) {
        errors.error(reader.subject(QStringLiteral("input")),
            QStringLiteral("missing; name the signal source block the chirp drives (e.g. \"force\")"));
    } else {
        auto input
            = readInputSpec(reader.value(QStringLiteral("input")), reader.subject(QStringLiteral("input")));
        if (input)
            settings.input = input.value();
        else
            errors.append(input.errors());
    }
    settings.outputs = reader.stringList(QStringLiteral("outputs"));
    settings.amplitude = reader.expression(QStringLiteral("amplitude"));
    settings.fStart = reader.expression(QStringLiteral("f_start"));
    settings.fStop = reader.expression(QStringLiteral("f_stop"));
    settings.duration = reader.expression(QStringLiteral("duration"));
    if (reader.has(QStringLiteral("mode")))
        settings.mode = reader.choice(QStringLiteral("mode"), QStringLiteral("linear"),
            { QStringLiteral("linear"), QStringLiteral("log") });
    settings.gate = reader.boolean(QStringLiteral("gate"), true);
    settings.grid = readFrequencyGrid(reader);
    reader.warnUnknownKeys(kinds::settingKeys(sweepResponseSettings()), notes);
    errors.append(reader.errors());
    if (errors.hasErrors())
        return Result<SweepResponseSettings>(errors);
    return settings;
}

double gateTime(double fStart, double fStop, double duration, bool logMode)
{
    // Phase in cycles at the end of the sweep, as the chirp block computes it.
    const double ratio = fStop / fStart;
    const double cycles = logMode && ratio != 1.0 ? fStart * duration * (ratio - 1.0) / std::log(ratio)
                                                  : fStart * duration + (fStop - fStart) * duration / 2.0;
    // The sine is zero at every half cycle.
    const double remaining = (std::ceil(2.0 * cycles - 1e-9) - 2.0 * cycles) / 2.0;
    return duration + std::max(0.0, remaining) / fStop;
}

Result<Project> chirpProject(const Project& project, const SweepResponseSettings& settings,
    const Subject& where, QString& recorded, QString& gateName)
{
    Project copy = project;
    Graph& graph = copy.graph;
    Element* source = nullptr;
    for (auto& [id, element] : graph.elements)
        if (element.name == settings.input.name)
            source = &element;
    if (!source || !isSource(source->kind))
        return Result<Project>::failure(where.at(QStringLiteral("analysis.input")),
            source ? QStringLiteral("'%1' is a %2, not a signal source block (step, sine, chirp, ...)")
                         .arg(settings.input.name, kindInfo(source->kind).displayName)
                   : QStringLiteral("no signal block named '%1'").arg(settings.input.name));
    if (source->kind != ElementKind::Chirp) {
        // Replace the source by a chirp: its own parameters mean nothing to a chirp.
        Diagnostics errors;
        const std::pair<const char*, const QString*> required[] = { { "f_start", &settings.fStart },
            { "f_stop", &settings.fStop }, { "duration", &settings.duration } };
        for (const auto& [key, value] : required)
            if (value->isEmpty())
                errors.error(where.at(QStringLiteral("analysis.") + QLatin1String(key)),
                    QStringLiteral("missing; '%1' is a %2, so the chirp that replaces it needs f_start, "
                                   "f_stop and duration")
                        .arg(settings.input.name, kindInfo(source->kind).displayName));
        if (errors.hasErrors())
            return Result<Project>(errors);
        source->kind = ElementKind::Chirp;
        source->parameters.clear();
        source->settings.clear();
        source->table.clear();
    }
    const std::pair<const char*, const QString*> values[] = { { "amplitude", &settings.amplitude },
        { "f_start", &settings.fStart }, { "f_stop", &settings.fStop }, { "duration", &settings.duration } };
    for (const auto& [key, value] : values)
        if (!value->isEmpty())
            source->parameters.insert(QLatin1String(key), *value);
    if (!settings.mode.isEmpty())
        source->settings.insert(QStringLiteral("mode"), settings.mode);
    recorded = source->name;
    if (!settings.gate)
        return copy;

    // Gate: chirp * (1 until duration, then 0), fed to everything the chirp fed.
    const ElementId chirpId = source->id;
    const QString chirpName = source->name;
    Element gate;
    gate.id = graph.nextElementId();
    gate.kind = ElementKind::Step;
    gate.name = unusedName(graph, chirpName + QStringLiteral("_gate"));
    gate.parameters = { { QStringLiteral("initial"), QStringLiteral("1") },
        { QStringLiteral("amplitude"), QStringLiteral("0") },
        { QStringLiteral("time"), chirpName + QStringLiteral(".duration") } };
    gateName = gate.name;
    const ElementId gateId = gate.id;
    graph.elements.emplace(gateId, gate);
    Element gated;
    gated.id = graph.nextElementId();
    gated.kind = ElementKind::Product;
    gated.name = unusedName(graph, chirpName + QStringLiteral("_gated"));
    gated.inputs = { chirpId, gateId };
    const ElementId gatedId = gated.id;
    for (auto& [id, element] : graph.elements)
        for (ElementId& in : element.inputs)
            if (in == chirpId)
                in = gatedId;
    recorded = gated.name;
    graph.elements.emplace(gatedId, std::move(gated));
    return copy;
}

namespace {

    // The chirp's f_start, f_stop and duration as the compiled model has them (all above 0);
    // its mode from the driven project. Evaluates the grid's bounds into `settings.grid`
    // (errors with the chirp's).
    Result<ChirpSweep> chirpSweepOf(const CompiledModel& model, const Project& driven,
        SweepResponseSettings& settings, const Subject& where)
    {
        const QString& chirp = settings.input.name;
        Diagnostics errors = evaluateGridBounds(settings.grid, model.system.parameters, where);
        const auto number = [&](const char* key) {
            auto v = tableValue(model, chirp + QLatin1Char('.') + QLatin1String(key), where);
            if (!v)
                errors.append(v.errors());
            return v ? v.value() : 0.0;
        };
        ChirpSweep sweep;
        sweep.fStart = number("f_start");
        sweep.fStop = number("f_stop");
        sweep.duration = number("duration");
        if (errors.hasErrors())
            return Result<ChirpSweep>(errors);
        if (!(sweep.fStart > 0.0 && sweep.fStop > 0.0 && sweep.duration > 0.0))
            return Result<ChirpSweep>::failure(where,
                QStringLiteral("the chirp needs f_start, f_stop and duration above 0, got %1 Hz, %2 Hz, %3 s")
                    .arg(sweep.fStart)
                    .arg(sweep.fStop)
                    .arg(sweep.duration));
        const Element* block = driven.graph.elementByName(chirp);
        sweep.logMode = block && block->settings.value(QStringLiteral("mode")) == QLatin1String("log");
        return sweep;
    }

    // What the chirp run records and estimates at, once checked against the experiment.
    struct ChirpRecord {
        double fmax = 0.0;
        std::vector<ResolvedOutput> outputs;
        int inputVariable = -1;
        std::vector<double> grid;
    };

    // The record's checks: the grid below the Nyquist frequency, a record as long as the chirp,
    // the outputs and the chirp signal in the model, the metrics' kinds, the frequency grid.
    Result<ChirpRecord> checkChirpRecord(const Project& driven, const CompiledModel& model,
        const Experiment& experiment, const SweepResponseSettings& settings, const ChirpSweep& sweep,
        const QString& recorded, const Subject& where)
    {
        Diagnostics errors;
        ChirpRecord record;
        const double fmin = settings.grid.fmin.value_or(std::min(sweep.fStart, sweep.fStop));
        record.fmax = settings.grid.frequencies.empty()
            ? settings.grid.fmax.value_or(std::max(sweep.fStart, sweep.fStop))
            : settings.grid.frequencies.back();
        const double nyquist = 0.5 / experiment.outputInterval;
        if (record.fmax >= nyquist)
            errors.error(where,
                QStringLiteral(
                    "fmax = %1 Hz is not below the Nyquist frequency %2 Hz of the output interval; "
                    "record at least twice per period (better ten times)")
                    .arg(record.fmax)
                    .arg(nyquist));
        if (experiment.stop - experiment.start < sweep.duration)
            errors.error(where,
                QStringLiteral("the experiment (%1 s to %2 s) ends before the chirp's duration %3 s")
                    .arg(experiment.start)
                    .arg(experiment.stop)
                    .arg(sweep.duration));
        auto outputs = resolveOutputs(driven, model, settings.outputs, experiment.outputs,
            where.at(QStringLiteral("analysis.outputs")));
        if (!outputs)
            errors.append(outputs.errors());
        record.inputVariable = model.resolveQuantity(recorded);
        if (record.inputVariable < 0)
            errors.error(
                where, QStringLiteral("the chirp signal '%1' has no variable in the model").arg(recorded));
        for (const MetricSpec& spec : experiment.metrics)
            if (!sweepResponseMetricKinds().contains(spec.kind))
                errors.error(where.at(QStringLiteral("metric '%1'").arg(spec.name)),
                    QStringLiteral("unknown metric kind '%1' (a sweep_response experiment computes: %2)")
                        .arg(spec.kind, sweepResponseMetricKinds().join(QStringLiteral(", "))));
        auto grid
            = frequencyPoints(settings.grid, fmin, record.fmax, where.at(QStringLiteral("analysis.fmin")));
        if (!grid)
            errors.append(grid.errors());
        if (errors.hasErrors())
            return Result<ChirpRecord>(errors);
        record.outputs = std::move(outputs.value());
        record.grid = std::move(grid.value());
        return record;
    }

    // Warnings about a record that the estimate is less accurate from.
    void warnAboutChirpRecord(const Experiment& experiment, const SweepResponseSettings& settings,
        double fmax, double switchOff, const Subject& where, Diagnostics& notes)
    {
        if (experiment.outputInterval * fmax > 0.1)
            notes.warning(where,
                QStringLiteral(
                    "fewer than ten samples per period at fmax = %1 Hz; the estimate loses accuracy there")
                    .arg(fmax));
        if (settings.gate && experiment.stop <= switchOff + experiment.outputInterval)
            notes.warning(where,
                QStringLiteral(
                    "the record ends with the chirp: the free decay after it is cut off, which biases "
                    "the estimate at lightly damped resonances; simulate beyond the chirp's duration"));
    }

    // The response of one output to the input, without values yet.
    FrequencyResponse chirpResponseOf(const LinearInput& in, const ResolvedOutput& out)
    {
        FrequencyResponse response;
        response.output = out.name;
        response.input = in.name;
        response.magnitudeUnit = ratioUnit(out.unit, in.unit);
        response.displayScale = in.scale / out.scale;
        response.siUnit = out.dimensionKnown && in.dimensionKnown
            ? units::resultText(out.dimension / in.dimension)
            : QString();
        return response;
    }

    // Starts the live estimate (`liveFrf`) that follows the simulation as it records.
    void followChirpLive(std::optional<LiveFrf>& liveFrf, LiveResult& live, const Experiment& experiment,
        const LinearInput& in, const ChirpSweep& sweep, const ChirpRecord& record,
        solve::SimulationRequest& request)
    {
        ExperimentResult shape;
        shape.experiment = experiment.name;
        shape.kind = experiment.kind;
        shape.independentName = QStringLiteral("frequency");
        shape.independentUnit = QStringLiteral("Hz");
        std::vector<FrequencyResponse> responses;
        ResultTable signals;
        signals.name = QStringLiteral("signals");
        signals.columns.push_back({ QStringLiteral("time"), QStringLiteral("s"), 1.0, {} });
        signals.columns.push_back({ in.name, in.unit, in.scale, {} });
        for (const ResolvedOutput& out : record.outputs) {
            responses.push_back(chirpResponseOf(in, out));
            signals.columns.push_back({ out.name, out.unit, out.scale, {} });
        }
        liveFrf.emplace(live, shape, experiment.start, experiment.stop, sweep, record.grid,
            std::move(responses), std::move(signals));
        request.onRecord = [&liveFrf](const solve::SimulationResult& soFar) { liveFrf->record(soFar); };
    }

    // Each output's estimated response and peak into `result` (its columns, the table of the
    // recorded signals), the peaks for the details; nullopt-like failure when cancelled.
    Result<std::vector<Estimated>> estimateChirpResponses(const solve::SimulationResult& simulated,
        const LinearInput& in, const ChirpRecord& record, const SweepResponseSettings& settings,
        const std::atomic<bool>* cancel, const Subject& where, ExperimentResult& result, QJsonArray& peaks,
        Diagnostics& notes)
    {
        const std::vector<double>& t = simulated.times;
        const std::vector<double>& x = simulated.columns[0];
        std::vector<Estimated> estimates;
        ResultTable signals;
        signals.name = QStringLiteral("signals");
        signals.columns.push_back({ QStringLiteral("time"), QStringLiteral("s"), 1.0, t });
        OutputColumn inputColumn { in.name, in.unit, in.scale, x };
        for (double& v : inputColumn.values)
            v /= in.scale;
        signals.columns.push_back(std::move(inputColumn));
        for (std::size_t o = 0; o < record.outputs.size(); ++o) {
            if (cancel && cancel->load())
                return Result<std::vector<Estimated>>::failure(where, QStringLiteral("cancelled"));
            const ResolvedOutput& out = record.outputs[o];
            const std::vector<double>& y = simulated.columns[o + 1];
            Estimated e;
            e.response = chirpResponseOf(in, out);
            for (double f : record.grid)
                e.response.h.push_back(transferEstimate(t, x, y, f));
            e.peak = findPeak(record.grid, e.response.h, settings.grid.log,
                [&](double f) { return transferEstimate(t, x, y, f); });
            appendResponseColumns(result, e.response, false);
            peaks.append(QJsonObject { { QStringLiteral("output"), out.name },
                { QStringLiteral("input"), in.name }, { QStringLiteral("frequency"), e.peak.frequency },
                { QStringLiteral("magnitude"), e.peak.magnitude },
                { QStringLiteral("unit"), e.response.siUnit },
                { QStringLiteral("interior"), e.peak.interior } });
            if (!e.peak.interior)
                notes.warning(where,
                    QStringLiteral("the largest |H| of %1 is at the end of the frequency grid (%2 Hz): no "
                                   "resonance peak inside it")
                        .arg(out.name)
                        .arg(e.peak.frequency));
            OutputColumn column { out.name, out.unit, out.scale, y };
            for (double& v : column.values)
                v /= out.scale;
            signals.columns.push_back(std::move(column));
            estimates.push_back(std::move(e));
        }
        result.tables.push_back(std::move(signals));
        return estimates;
    }

    // The standard metrics (of the first output) and the experiment's own, each of the output it
    // names; a metric of an output the analysis does not estimate is an error.
    void setChirpMetrics(const Experiment& experiment, const std::vector<Estimated>& estimates,
        const Subject& where, ExperimentResult& result, Diagnostics& errors)
    {
        result.metrics.set(Metric { .name = QStringLiteral("frf_peak_frequency"),
            .value = estimates.front().peak.frequency,
            .unit = QStringLiteral("Hz") });
        result.metrics.set(magnitudeMetric(QStringLiteral("frf_peak_magnitude"),
            estimates.front().peak.magnitude, estimates.front().response));
        for (const MetricSpec& spec : experiment.metrics) {
            const Estimated* chosen = &estimates.front();
            if (!spec.output.isEmpty()) {
                chosen = nullptr;
                for (const auto& e : estimates)
                    if (e.response.output == spec.output)
                        chosen = &e;
            }
            if (!chosen) {
                errors.error(where.at(QStringLiteral("metric '%1'").arg(spec.name)),
                    QStringLiteral("output '%1' is not among the analysis's outputs").arg(spec.output));
                continue;
            }
            result.metrics.set(spec.kind == QLatin1String("frf_peak_frequency")
                    ? Metric { .name = spec.name,
                        .value = chosen->peak.frequency,
                        .unit = QStringLiteral("Hz") }
                    : magnitudeMetric(spec.name, chosen->peak.magnitude, chosen->response));
        }
    }

} // namespace

Result<ExperimentResult> runSweepResponse(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, LiveResult* live)
{
    const Subject where = Subject::experiment(experiment.name);
    Diagnostics notes;
    auto settings = readSweepResponseSettings(experiment, notes);
    if (!settings)
        return Result<ExperimentResult>(settings.errors());
    QString recorded, gate;
    auto driven = chirpProject(project, settings.value(), where, recorded, gate);
    if (!driven)
        return Result<ExperimentResult>(driven.errors());
    QMap<QString, QString> combined = experiment.parameters;
    for (auto it = overrides.begin(); it != overrides.end(); ++it)
        combined.insert(it.key(), it.value());
    auto compiled = CompiledModel::build(driven.value(), combined);
    if (!compiled)
        return Result<ExperimentResult>(compiled.errors());

    auto sweep = chirpSweepOf(compiled.value(), driven.value(), settings.value(), where);
    if (!sweep)
        return Result<ExperimentResult>(sweep.errors());
    double switchOff = sweep->duration;
    if (!gate.isEmpty()) {
        // Switch off at a zero of the sine: the gated signal then has no jump. The gate's time is
        // a number only known now, so the model is built once more with it.
        switchOff = gateTime(sweep->fStart, sweep->fStop, sweep->duration, sweep->logMode);
        combined.insert(gate + QStringLiteral(".time"), QString::number(switchOff, 'g', 17));
        compiled = CompiledModel::build(driven.value(), combined);
        if (!compiled)
            return Result<ExperimentResult>(compiled.errors());
    }
    CompiledModel& model = compiled.value();
    notes.append(model.notes);
    auto record = checkChirpRecord(
        driven.value(), model, experiment, settings.value(), sweep.value(), recorded, where);
    if (!record)
        return Result<ExperimentResult>(record.errors());
    warnAboutChirpRecord(experiment, settings.value(), record->fmax, switchOff, where, notes);

    solve::SimulationRequest request;
    request.start = experiment.start;
    request.stop = experiment.stop;
    request.outputInterval = experiment.outputInterval;
    request.settings = experiment.solver;
    request.cancel = cancel;
    request.record.push_back(record->inputVariable);
    for (const auto& o : record->outputs)
        request.record.push_back(o.variable);
    const LinearInput& in = settings->input;
    std::optional<LiveFrf> liveFrf;
    if (live)
        followChirpLive(liveFrf, *live, experiment, in, sweep.value(), record.value(), request);
    auto simulated = solve::simulate(model.system, model.tape, request);
    if (!simulated) {
        Diagnostics failure;
        for (const auto& d : simulated.errors())
            failure.error(where, d.message);
        return Result<ExperimentResult>(failure);
    }

    ExperimentResult result;
    result.experiment = experiment.name;
    result.kind = experiment.kind;
    result.independentName = QStringLiteral("frequency");
    result.independentUnit = QStringLiteral("Hz");
    result.independent = record->grid;
    result.statistics = simulated->statistics;
    QJsonArray peaks;
    auto estimates = estimateChirpResponses(
        simulated.value(), in, record.value(), settings.value(), cancel, where, result, peaks, notes);
    if (!estimates)
        return Result<ExperimentResult>(estimates.errors());
    result.details = QJsonObject { { QStringLiteral("peaks"), peaks },
        { QStringLiteral("estimator"),
            QStringLiteral("H1 = Sxy/Sxx over the whole record (Y/X by trapezoidal Fourier integrals at each "
                           "grid frequency)") },
        { QStringLiteral("chirp"),
            QJsonObject { { QStringLiteral("block"), settings->input.name },
                { QStringLiteral("recorded"), recorded }, { QStringLiteral("f_start"), sweep->fStart },
                { QStringLiteral("f_stop"), sweep->fStop }, { QStringLiteral("duration"), sweep->duration },
                { QStringLiteral("gated"), settings->gate }, { QStringLiteral("switchOff"), switchOff } } } };
    Diagnostics errors;
    setChirpMetrics(experiment, estimates.value(), where, result, errors);
    if (errors.hasErrors())
        return Result<ExperimentResult>(errors);
    result.notes = notes;
    if (live)
        live->publishFinal(result);
    return result;
}

} // namespace paynter::analysis
