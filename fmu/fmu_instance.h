#pragma once
// One instance of a Paynter FMU (FMI 2.0 co-simulation): the model in the FMU's
// resources/model.bgproj, compiled by the core at instantiation and again, with the values
// the importer set, when initialisation ends; fmi2DoStep advances a solve::Stepper, which
// integrates exactly as `paynter-cli run` does. The C functions (fmi2_functions.cpp) only
// translate to and from this class.
#include "core/experiment/compiled_model.h"
#include "core/fmi/fmu_variables.h"
#include "core/solve/stepper.h"

#include <QMap>
#include <QString>

#include <functional>
#include <memory>

namespace paynter::fmu {

class Instance {
public:
    enum class Status { Ok, Warning, Discard, Error, Fatal };
    using Logger = std::function<void(Status, const QString& category, const QString& message)>;

    // `resources` is the FMU's resources folder (a path or a file: URI); `guid` must be the
    // one of its modelDescription.xml. Null (after logging why) on failure.
    static std::unique_ptr<Instance> instantiate(
        const QString& resources, const QString& guid, Logger logger);

    Status setupExperiment(
        bool toleranceDefined, double tolerance, double start, bool stopDefined, double stop);
    Status enterInitialization();
    Status exitInitialization();
    Status doStep(double current, double step);
    Status terminate();
    Status reset();
    Status getReal(unsigned int reference, double& value);
    Status setReal(unsigned int reference, double value);
    double time() const { return m_stepper ? m_stepper->time() : m_start; }

private:
    enum class Phase { Instantiated, Initializing, Stepping, Failed, Terminated };
    Instance(Project project, Experiment experiment, Logger logger);
    Status fail(const QString& message, Status status = Status::Error);
    Status failWith(const Diagnostics& diagnostics);
    // Compiles the model with the importer's parameter values.
    Status compile();

    Project m_project;
    Experiment m_experiment; // the stored settings (resources/model.bgproj)
    Logger m_log;
    std::unique_ptr<CompiledModel> m_model;
    std::vector<fmi::ScalarVariable> m_variables;
    QMap<QString, QString> m_overrides; // experiment values, then the importer's
    std::unique_ptr<solve::Stepper> m_stepper;
    SolverSettings m_settings;
    double m_start = 0.0;
    double m_stop = 0.0;
    Phase m_phase = Phase::Instantiated;
};

} // namespace paynter::fmu
