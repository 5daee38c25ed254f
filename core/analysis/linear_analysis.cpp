#include "core/analysis/linear_analysis.h"

#include "core/analysis/hessenberg_response.h"
#include "core/analysis/parallel_children.h"
#include "core/analysis/resolved_outputs.h"
#include "core/units/unit.h"

#include <QJsonArray>

#include <cmath>
#include <numbers>

namespace paynter::analysis {

namespace {

    QJsonArray matrixJson(const Eigen::MatrixXd& m)
    {
        QJsonArray rows;
        for (Eigen::Index i = 0; i < m.rows(); ++i) {
            QJsonArray row;
            for (Eigen::Index j = 0; j < m.cols(); ++j)
                row.append(jsonNumber(m(i, j)));
            rows.append(row);
        }
        return rows;
    }

    ResultTable modesTable(const std::vector<Mode>& modes)
    {
        ResultTable table;
        table.name = QStringLiteral("modes");
        table.columns = { { QStringLiteral("real part"), QStringLiteral("1/s"), 1.0, {} },
            { QStringLiteral("imaginary part"), QStringLiteral("rad/s"), 1.0, {} },
            { QStringLiteral("natural frequency"), QStringLiteral("Hz"), 1.0, {} },
            { QStringLiteral("damped frequency"), QStringLiteral("Hz"), 1.0, {} },
            { QStringLiteral("damping ratio"), QStringLiteral("1"), 1.0, {} } };
        for (const Mode& m : modes) {
            table.columns[0].values.push_back(m.eigenvalue.real());
            table.columns[1].values.push_back(m.eigenvalue.imag());
            table.columns[2].values.push_back(m.naturalFrequency);
            table.columns[3].values.push_back(m.dampedFrequency);
            table.columns[4].values.push_back(m.dampingRatio);
        }
        return table;
    }

    QJsonArray modesJson(const std::vector<Mode>& modes)
    {
        QJsonArray array;
        for (const Mode& m : modes)
            array.append(QJsonObject { { QStringLiteral("real"), m.eigenvalue.real() },
                { QStringLiteral("imag"), m.eigenvalue.imag() },
                { QStringLiteral("naturalFrequency"), m.naturalFrequency },
                { QStringLiteral("dampedFrequency"), m.dampedFrequency },
                { QStringLiteral("dampingRatio"), jsonNumber(m.dampingRatio) },
                { QStringLiteral("lightlyDamped"), isLightlyDamped(m) } });
        return array;
    }

    // The default grid spans a decade below the slowest and above the fastest mode.
    std::pair<double, double> defaultBand(const std::vector<Mode>& modes)
    {
        double lo = INFINITY, hi = 0.0;
        for (const Mode& m : modes)
            if (m.naturalFrequency > 0.0) {
                lo = std::min(lo, m.naturalFrequency);
                hi = std::max(hi, m.naturalFrequency);
            }
        if (hi == 0.0)
            return { 0.01, 100.0 };
        return { std::pow(10.0, std::floor(std::log10(lo)) - 1.0),
            std::pow(10.0, std::ceil(std::log10(hi)) + 1.0) };
    }

    struct Channel {
        int output = 0;
        int input = 0;
        FrequencyResponse response;
        Peak peak;
    };

    QString responseSiUnit(const ResolvedOutput& out, const LinearInput& in)
    {
        if (!out.dimensionKnown || !in.dimensionKnown)
            return QString();
        return units::resultText(out.dimension / in.dimension);
    }

    // The metrics the experiment lists; natural_frequency/damping_ratio take option "mode".
    void userMetrics(const Experiment& experiment, const std::vector<Mode>& modes,
        const std::vector<Channel>& channels, const std::vector<ResolvedOutput>& outputs,
        const std::vector<LinearInput>& inputs, ExperimentResult& result, Diagnostics& errors)
    {
        for (const MetricSpec& spec : experiment.metrics) {
            const Subject where
                = Subject::experiment(experiment.name, QStringLiteral("metric '%1'").arg(spec.name));
            if (!linearMetricKinds().contains(spec.kind)) {
                errors.error(where,
                    QStringLiteral("unknown metric kind '%1' (a linear experiment computes: %2)")
                        .arg(spec.kind, linearMetricKinds().join(QStringLiteral(", "))));
                continue;
            }
            if (spec.kind == QLatin1String("natural_frequency")
                || spec.kind == QLatin1String("damping_ratio")) {
                bool ok = true;
                const int n = spec.options.value(QStringLiteral("mode"), QStringLiteral("1")).toInt(&ok);
                if (!ok || n < 1) {
                    errors.error(where,
                        QStringLiteral("option 'mode' must be 1, 2, ... (the n-th lightly damped mode)"));
                    continue;
                }
                const auto mode = lightlyDampedMode(modes, n);
                if (!mode) {
                    errors.error(where,
                        QStringLiteral("the model has no lightly damped mode number %1 (damping ratio < 0.7)")
                            .arg(n));
                    continue;
                }
                result.metrics.set(spec.kind == QLatin1String("damping_ratio")
                        ? Metric { .name = spec.name,
                            .value = mode->dampingRatio,
                            .unit = QStringLiteral("1") }
                        : Metric { .name = spec.name,
                            .value = mode->naturalFrequency,
                            .unit = QStringLiteral("Hz") });
                continue;
            }
            int o = 0, i = 0;
            if (!spec.output.isEmpty()) {
                o = -1;
                for (std::size_t k = 0; k < outputs.size(); ++k)
                    if (outputs[k].name == spec.output)
                        o = static_cast<int>(k);
            }
            const QString inputName = spec.options.value(QStringLiteral("input"));
            if (!inputName.isEmpty()) {
                i = -1;
                for (std::size_t k = 0; k < inputs.size(); ++k)
                    if (inputs[k].name == inputName)
                        i = static_cast<int>(k);
            }
            if (o < 0 || i < 0) {
                errors.error(where,
                    o < 0 ? QStringLiteral("output '%1' is not among the analysis's outputs").arg(spec.output)
                          : QStringLiteral("input '%1' is not among the analysis's inputs").arg(inputName));
                continue;
            }
            const Channel& channel
                = channels[static_cast<std::size_t>(o) * inputs.size() + static_cast<std::size_t>(i)];
            result.metrics.set(spec.kind == QLatin1String("frf_peak_frequency")
                    ? Metric { .name = spec.name,
                        .value = channel.peak.frequency,
                        .unit = QStringLiteral("Hz") }
                    : magnitudeMetric(spec.name, channel.peak.magnitude, channel.response));
        }
    }

} // namespace

Result<LinearInput> readInputSpec(const QJsonValue& v, const Subject& where)
{
    // A key of the input's object, as a JSON path: analysis.inputs[0].unit.
    const auto member = [&](const char* key) {
        Subject field = where;
        field.part += QLatin1Char('.') + QLatin1String(key);
        return field;
    };
    LinearInput input;
    if (v.isString()) {
        input.name = v.toString();
    } else if (v.isObject()) {
        const QJsonObject o = v.toObject();
        input.name = o.value(QStringLiteral("name")).toString();
        input.unit = o.value(QStringLiteral("unit")).toString();
        if (!o.value(QStringLiteral("name")).isString())
            return Result<LinearInput>::failure(member("name"), QStringLiteral("expected the input's name"));
    } else {
        return Result<LinearInput>::failure(
            where, QStringLiteral("expected a name or {\"name\": ..., \"unit\": ...}"));
    }
    if (!input.unit.isEmpty()) {
        auto unit = units::parse(input.unit);
        if (!unit)
            return Result<LinearInput>::failure(member("unit"), unit.errorText());
        input.scale = unit->scale;
        input.dimension = unit->dimension;
        input.dimensionKnown = true;
        input.siUnit = units::format(unit->dimension);
    }
    return input;
}

QStringList linearMetricKinds()
{
    return { QStringLiteral("natural_frequency"), QStringLiteral("damping_ratio"),
        QStringLiteral("frf_peak_frequency"), QStringLiteral("frf_peak_magnitude") };
}

std::vector<kinds::SettingField> linearSettings()
{
    using kinds::SettingType;
    std::vector<kinds::SettingField> fields {
        { .key = "inputs",
            .type = SettingType::Inputs,
            .help = "the inputs: a signal source block (\"force\"), an Se's effort (\"Vs.e\") or an Sf's "
                    "flow (\"Is.f\"); "
                    "a unit only labels and scales |H|",
            .required = true },
        { .key = "outputs",
            .type = SettingType::TextList,
            .help = "output names",
            .defaultText = "the experiment's outputs, else all" },
        { .key = "operatingPoint",
            .type = SettingType::Choice,
            .help = "initial: the states' initial values; steady: the steady state for the inputs' values at "
                    "`time`",
            .defaultText = "initial",
            .choices = { "initial", "steady" } },
        { .key = "time",
            .type = SettingType::Number,
            .help = "when the source values are taken",
            .defaultText = "the experiment's start",
            .unit = "s" },
    };
    for (auto& field :
        frequencyGridSettings("a decade below the slowest mode", "a decade above the fastest mode"))
        fields.push_back(std::move(field));
    return fields;
}

Result<LinearSettings> readLinearSettings(const Experiment& experiment, Diagnostics& notes)
{
    SettingsReader reader(experiment);
    LinearSettings settings;
    Diagnostics errors;
    const QJsonValue inputs = reader.value(QStringLiteral("inputs"));
    if (inputs.isString() || inputs.isObject()) {
        auto input = readInputSpec(inputs, reader.subject(QStringLiteral("inputs")));
        if (input)
            settings.inputs.push_back(input.value());
        else
            errors.append(input.errors());
    } else if (inputs.isArray()) {
        const QJsonArray array = inputs.toArray();
        for (int i = 0; i < array.size(); ++i) {
            auto input = readInputSpec(array[i], reader.subject(QStringLiteral("inputs[%1]").arg(i)));
            if (input)
                settings.inputs.push_back(input.value());
            else
                errors.append(input.errors());
        }
    }
    if (settings.inputs.empty() && !errors.hasErrors())
        errors.error(reader.subject(QStringLiteral("inputs")),
            QStringLiteral("missing; name at least one input: a signal source block (\"force\"), an Se's "
                           "effort (\"Vs.e\") or an Sf's flow (\"Is.f\")"));
    settings.outputs = reader.stringList(QStringLiteral("outputs"));
    settings.operatingPoint = reader.choice(QStringLiteral("operatingPoint"), QStringLiteral("initial"),
                                  { QStringLiteral("initial"), QStringLiteral("steady") })
            == QLatin1String("steady")
        ? OperatingPoint::Steady
        : OperatingPoint::Initial;
    settings.time = reader.number(QStringLiteral("time"), experiment.start);
    settings.grid = readFrequencyGrid(reader);
    reader.warnUnknownKeys(kinds::settingKeys(linearSettings()), notes);
    errors.append(reader.errors());
    if (errors.hasErrors())
        return Result<LinearSettings>(errors);
    return settings;
}

Result<int> resolveInputVariable(const CompiledModel& model, const QString& name, const Subject& where)
{
    const int variable = model.resolveQuantity(name);
    if (variable < 0)
        return Result<int>::failure(where, QStringLiteral("unknown input '%1'").arg(name));
    if (model.system.variables[static_cast<std::size_t>(variable)].kind != equations::VariableKind::Input)
        return Result<int>::failure(where,
            QStringLiteral(
                "'%1' is not a source value; an input is a signal source block (step, sine, chirp, ...), the "
                "effort of an Se (\"Vs.e\") or the flow of an Sf (\"Is.f\"); for a modulated source name the "
                "block that drives it")
                .arg(name));
    return variable;
}

namespace {

    // What a linear analysis needs before it linearises: its settings, the compiled model and
    // the input and output variables; every problem with them (located) in between.
    struct PreparedLinear {
        LinearSettings settings;
        CompiledModel model;
        std::vector<int> inputVariables;
        std::vector<int> outputVariables;
        std::vector<ResolvedOutput> outputs;
        Diagnostics notes;
    };

    Result<PreparedLinear> prepareLinear(
        const Project& project, const Experiment& experiment, const QMap<QString, QString>& overrides)
    {
        const Subject where = Subject::experiment(experiment.name);
        Diagnostics notes;
        auto settings = readLinearSettings(experiment, notes);
        if (!settings)
            return Result<PreparedLinear>(settings.errors());
        QMap<QString, QString> combined = experiment.parameters;
        for (auto it = overrides.begin(); it != overrides.end(); ++it)
            combined.insert(it.key(), it.value());
        auto compiled = CompiledModel::build(project, combined);
        if (!compiled)
            return Result<PreparedLinear>(compiled.errors());
        CompiledModel& model = compiled.value();
        notes.append(model.notes);

        Diagnostics errors = evaluateGridBounds(settings->grid, model.system.parameters, where);
        std::vector<int> inputVariables;
        for (std::size_t i = 0; i < settings->inputs.size(); ++i) {
            auto v = resolveInputVariable(
                model, settings->inputs[i].name, where.at(QStringLiteral("analysis.inputs[%1]").arg(i)));
            if (v)
                inputVariables.push_back(v.value());
            else
                errors.append(v.errors());
            LinearInput& input = settings->inputs[i];
            if (const auto si = model.dimensions.quantity(input.name); si && !input.dimensionKnown) {
                input.dimension = si->dimension; // an Se's effort or Sf's flow: its domain's unit
                input.dimensionKnown = true;
                input.siUnit = si->unit;
            }
        }
        auto outputs = resolveOutputs(project, model, settings->outputs, experiment.outputs,
            where.at(QStringLiteral("analysis.outputs")));
        if (!outputs)
            errors.append(outputs.errors());
        if (errors.hasErrors())
            return Result<PreparedLinear>(errors);
        std::vector<int> outputVariables;
        for (const auto& o : outputs.value())
            outputVariables.push_back(o.variable);
        return PreparedLinear { std::move(settings.value()), std::move(model), std::move(inputVariables),
            std::move(outputVariables), std::move(outputs.value()), std::move(notes) };
    }

} // namespace

Diagnostics checkLinear(
    const Project& project, const Experiment& experiment, const QMap<QString, QString>& overrides)
{
    auto prepared = prepareLinear(project, experiment, overrides);
    return prepared ? prepared->notes : prepared.errors();
}

Result<ExperimentResult> runLinear(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel)
{
    const Subject where = Subject::experiment(experiment.name);
    auto prepared = prepareLinear(project, experiment, overrides);
    if (!prepared)
        return Result<ExperimentResult>(prepared.errors());
    CompiledModel& model = prepared->model;
    LinearSettings* settings = &prepared->settings;
    Diagnostics& notes = prepared->notes;
    const std::vector<int>& inputVariables = prepared->inputVariables;
    const std::vector<int>& outputVariables = prepared->outputVariables;

    auto linear
        = linearise(model, settings->operatingPoint, settings->time, inputVariables, outputVariables, where);
    if (!linear)
        return Result<ExperimentResult>(linear.errors());
    const std::vector<Mode> modes = modesOf(linear->a);

    const auto [bandLow, bandHigh] = defaultBand(modes);
    auto grid = frequencyPoints(settings->grid, bandLow, bandHigh, where.at(QStringLiteral("analysis.fmin")));
    if (!grid)
        return Result<ExperimentResult>(grid.errors());

    const auto& ins = settings->inputs;
    const auto& outs = prepared->outputs;
    std::vector<Channel> channels;
    for (std::size_t o = 0; o < outs.size(); ++o)
        for (std::size_t i = 0; i < ins.size(); ++i) {
            Channel channel;
            channel.output = static_cast<int>(o);
            channel.input = static_cast<int>(i);
            channel.response.output = outs[o].name;
            channel.response.input = ins[i].name;
            channel.response.magnitudeUnit = ratioUnit(outs[o].unit, ins[i].unit);
            channel.response.displayScale = ins[i].scale / outs[o].scale;
            channel.response.siUnit = responseSiUnit(outs[o], ins[i]);
            channels.push_back(std::move(channel));
        }
    const HessenbergResponse response(linear.value()); // one reduction, then O(n^2) per frequency
    for (double f : grid.value()) {
        if (cancel && cancel->load())
            return Result<ExperimentResult>::failure(where, QStringLiteral("cancelled"));
        const Eigen::MatrixXcd h = response.at(f);
        for (auto& channel : channels)
            channel.response.h.push_back(h(channel.output, channel.input));
    }
    for (auto& channel : channels)
        channel.peak = findPeak(grid.value(), channel.response.h, settings->grid.log,
            [&](double f) { return response.at(f)(channel.output, channel.input); });

    ExperimentResult result;
    result.experiment = experiment.name;
    result.kind = experiment.kind;
    result.independentName = QStringLiteral("frequency");
    result.independentUnit = QStringLiteral("Hz");
    result.independent = grid.value();
    result.statistics.method = QStringLiteral("linearisation");
    for (const auto& channel : channels)
        appendResponseColumns(result, channel.response, ins.size() > 1);
    result.tables.push_back(modesTable(modes));

    QJsonObject operatingPoint { { QStringLiteral("kind"),
                                     settings->operatingPoint == OperatingPoint::Steady
                                         ? QStringLiteral("steady")
                                         : QStringLiteral("initial") },
        { QStringLiteral("time"), linear->time } };
    QJsonObject states;
    QJsonArray stateNames, inputNames, outputNames, peaks;
    for (std::size_t i = 0; i < model.system.states.size(); ++i) {
        const QString name
            = model.system.variables[static_cast<std::size_t>(model.system.states[i].variable)].name;
        states.insert(name, linear->operatingPoint[i]);
        stateNames.append(name);
    }
    operatingPoint.insert(QStringLiteral("states"), states);
    for (const auto& in : ins)
        inputNames.append(in.name);
    for (const auto& out : outs)
        outputNames.append(out.name);
    for (const auto& channel : channels)
        peaks.append(QJsonObject { { QStringLiteral("output"), channel.response.output },
            { QStringLiteral("input"), channel.response.input },
            { QStringLiteral("frequency"), channel.peak.frequency },
            { QStringLiteral("magnitude"), channel.peak.magnitude },
            { QStringLiteral("unit"), channel.response.siUnit },
            { QStringLiteral("interior"), channel.peak.interior } });
    result.details = QJsonObject { { QStringLiteral("operatingPoint"), operatingPoint },
        { QStringLiteral("modes"), modesJson(modes) }, { QStringLiteral("peaks"), peaks },
        { QStringLiteral("linearModel"),
            QJsonObject { { QStringLiteral("states"), stateNames }, { QStringLiteral("inputs"), inputNames },
                { QStringLiteral("outputs"), outputNames }, { QStringLiteral("A"), matrixJson(linear->a) },
                { QStringLiteral("B"), matrixJson(linear->b) },
                { QStringLiteral("C"), matrixJson(linear->c) },
                { QStringLiteral("D"), matrixJson(linear->d) } } } };

    if (!linear->inputDerivatives.empty()) { // derivative causality at an input: B(s), D(s)
        QJsonArray terms;
        for (const InputDerivativeTerm& term : linear->inputDerivatives)
            terms.append(QJsonObject { { QStringLiteral("order"), term.order },
                { QStringLiteral("B"), matrixJson(term.b) }, { QStringLiteral("D"), matrixJson(term.d) } });
        QJsonObject model = result.details.value(QStringLiteral("linearModel")).toObject();
        model.insert(QStringLiteral("inputDerivatives"), terms);
        result.details.insert(QStringLiteral("linearModel"), model);
    }
    if (const auto mode = lightlyDampedMode(modes)) {
        result.metrics.set(Metric { .name = QStringLiteral("natural_frequency"),
            .value = mode->naturalFrequency,
            .unit = QStringLiteral("Hz") });
        result.metrics.set(Metric { .name = QStringLiteral("damping_ratio"),
            .value = mode->dampingRatio,
            .unit = QStringLiteral("1") });
    } else {
        notes.warning(where,
            QStringLiteral("no lightly damped mode (damping ratio < 0.7), so no natural_frequency metric"));
    }
    const Channel& first = channels.front();
    result.metrics.set(Metric { .name = QStringLiteral("frf_peak_frequency"),
        .value = first.peak.frequency,
        .unit = QStringLiteral("Hz") });
    result.metrics.set(
        magnitudeMetric(QStringLiteral("frf_peak_magnitude"), first.peak.magnitude, first.response));
    for (const auto& channel : channels)
        if (!channel.peak.interior)
            notes.warning(where,
                QStringLiteral("the largest |H| of %1/%2 is at the end of the frequency grid (%3 Hz): no "
                               "resonance peak inside it")
                    .arg(channel.response.output, channel.response.input)
                    .arg(channel.peak.frequency));
    Diagnostics errors;
    userMetrics(experiment, modes, channels, outs, ins, result, errors);
    if (errors.hasErrors())
        return Result<ExperimentResult>(errors);
    result.notes = notes;
    return result;
}

} // namespace paynter::analysis
