#include "fmu/fmu_instance.h"

#include "core/fmi/fmu_export.h"
#include "core/io/project_format.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QUrl>
#include <QUuid>

#include <cmath>
#include <limits>

namespace paynter::fmu {

Instance::Instance(Project project, Experiment experiment, Logger logger)
    : m_project(std::move(project))
    , m_experiment(std::move(experiment))
    , m_log(std::move(logger))
    , m_overrides(m_experiment.parameters)
    , m_settings(m_experiment.solver)
    , m_start(m_experiment.start)
    , m_stop(m_experiment.stop)
{
}

std::unique_ptr<Instance> Instance::instantiate(const QString& resources, const QString& guid, Logger logger)
{
    const QUrl url(resources);
    const QString folder = url.isLocalFile() ? url.toLocalFile() : resources;
    const QString path = QDir(folder).filePath(QStringLiteral("model.bgproj"));
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        logger(Status::Fatal, QStringLiteral("logStatusFatal"),
            QStringLiteral("%1: cannot read: %2").arg(path, file.errorString()));
        return nullptr;
    }
    const QByteArray bytes = file.readAll();
    // The GUID is the model's fingerprint (core/fmi/fmu_export): a description of another model is refused.
    const QString own = QUuid::fromRfc4122(QCryptographicHash::hash(bytes, QCryptographicHash::Md5))
                            .toString(QUuid::WithBraces);
    if (!guid.isEmpty() && guid != own) {
        logger(Status::Fatal, QStringLiteral("logStatusFatal"),
            QStringLiteral("GUID %1 is not this FMU's %2").arg(guid, own));
        return nullptr;
    }
    auto project = io::readProject(bytes, path);
    if (!project) {
        logger(Status::Fatal, QStringLiteral("logStatusFatal"), project.errorText());
        return nullptr;
    }
    const Experiment* experiment = project->experiment(QString::fromLatin1(fmi::kFmuExperiment));
    if (!experiment) {
        logger(Status::Fatal, QStringLiteral("logStatusFatal"),
            QStringLiteral("%1: no experiment '%2'").arg(path, QString::fromLatin1(fmi::kFmuExperiment)));
        return nullptr;
    }
    std::unique_ptr<Instance> instance(new Instance(project.value(), *experiment, std::move(logger)));
    if (instance->compile() != Status::Ok)
        return nullptr;
    return instance;
}

Instance::Status Instance::fail(const QString& message, Status status)
{
    if (status == Status::Error || status == Status::Fatal)
        m_phase = Phase::Failed;
    m_log(status,
        status == Status::Discard ? QStringLiteral("logStatusDiscard") : QStringLiteral("logStatusError"),
        message);
    return status;
}

Instance::Status Instance::failWith(const Diagnostics& diagnostics)
{
    return fail(diagnostics.toString());
}

Instance::Status Instance::compile()
{
    auto model = CompiledModel::build(m_project, m_overrides);
    if (!model)
        return failWith(model.errors());
    auto variables = fmi::scalarVariables(*model, m_project, m_experiment);
    if (!variables)
        return failWith(variables.errors());
    m_model = std::make_unique<CompiledModel>(std::move(model.value()));
    m_variables = std::move(variables.value());
    return Status::Ok;
}

Instance::Status Instance::setupExperiment(
    bool toleranceDefined, double tolerance, double start, bool stopDefined, double stop)
{
    if (m_phase != Phase::Instantiated)
        return fail(QStringLiteral("fmi2SetupExperiment is allowed only after fmi2Instantiate"));
    if (toleranceDefined) {
        if (!(tolerance > 0.0))
            return fail(QStringLiteral("tolerance %1 is not positive").arg(tolerance));
        m_settings.relTol = tolerance;
    }
    m_start = start;
    // Without a stop time the integrator may step anywhere ahead; Paynter's runs stop at
    // their stop time, so a defined one reproduces them.
    m_stop = stopDefined ? stop : std::numeric_limits<double>::max();
    if (!(m_stop >= m_start))
        return fail(QStringLiteral("stop time %1 is before the start time %2").arg(stop).arg(start));
    return Status::Ok;
}

Instance::Status Instance::enterInitialization()
{
    if (m_phase != Phase::Instantiated)
        return fail(
            QStringLiteral("fmi2EnterInitializationMode is allowed only once, after fmi2Instantiate"));
    m_phase = Phase::Initializing;
    return Status::Ok;
}

Instance::Status Instance::exitInitialization()
{
    if (m_phase != Phase::Initializing)
        return fail(QStringLiteral("fmi2ExitInitializationMode without fmi2EnterInitializationMode"));
    if (compile() != Status::Ok)
        return Status::Error;
    auto stepper = solve::Stepper::start(m_model->system, m_model->tape, m_settings, m_start, m_stop);
    if (!stepper)
        return failWith(stepper.errors());
    m_stepper = std::move(stepper.value());
    m_phase = Phase::Stepping;
    return Status::Ok;
}

Instance::Status Instance::doStep(double current, double step)
{
    if (m_phase != Phase::Stepping)
        return fail(QStringLiteral("fmi2DoStep before initialisation ended or after an error"));
    const double now = m_stepper->time();
    if (std::abs(current - now) > 1e-12 * std::max(1.0, std::abs(now)))
        return fail(QStringLiteral("fmi2DoStep from t = %1 s, but the FMU is at t = %2 s")
                        .arg(current, 0, 'g', 17)
                        .arg(now, 0, 'g', 17));
    if (!(step >= 0.0))
        return fail(QStringLiteral("negative communication step %1").arg(step));
    const Diagnostics problems = m_stepper->advanceTo(current + step);
    if (problems.hasErrors())
        return failWith(problems);
    return Status::Ok;
}

Instance::Status Instance::terminate()
{
    m_phase = Phase::Terminated;
    return Status::Ok;
}

Instance::Status Instance::reset()
{
    m_stepper.reset();
    m_overrides = m_experiment.parameters;
    m_settings = m_experiment.solver;
    m_start = m_experiment.start;
    m_stop = m_experiment.stop;
    m_phase = Phase::Instantiated;
    return compile();
}

Instance::Status Instance::getReal(unsigned int reference, double& value)
{
    if (reference >= m_variables.size())
        return fail(QStringLiteral("no variable with value reference %1").arg(reference));
    const fmi::ScalarVariable& v = m_variables[reference];
    if (v.causality == fmi::Causality::Output) {
        if (!m_stepper
            && !m_model->tape.evaluateAll(m_start, m_model->tape.initialState(m_model->system).data()))
            return fail(m_model->tape.failure()); // before initialisation ends: the model at its start
        value = m_model->tape.value(v.variable);
    } else {
        value = m_model->system.parameters.value(v.parameter);
    }
    return Status::Ok;
}

Instance::Status Instance::setReal(unsigned int reference, double value)
{
    if (reference >= m_variables.size())
        return fail(QStringLiteral("no variable with value reference %1").arg(reference));
    const fmi::ScalarVariable& v = m_variables[reference];
    if (v.causality != fmi::Causality::Parameter)
        return fail(QStringLiteral("%1 cannot be set (it is calculated)").arg(v.name));
    if (m_phase != Phase::Instantiated && m_phase != Phase::Initializing)
        return fail(QStringLiteral("parameter %1 is fixed once initialisation has ended").arg(v.name));
    if (!std::isfinite(value))
        return fail(QStringLiteral("parameter %1: %2 is not finite").arg(v.name).arg(value));
    // The table reads an entry's numbers in the entry's unit; the FMU's values are SI.
    const double scale = m_model->system.parameters.scale(v.parameter);
    m_overrides.insert(v.name, QString::number(value / scale, 'g', 17));
    return compile(); // dependent (calculated) parameters follow at once
}

} // namespace paynter::fmu
