#include "core/fmi/fmu_export.h"

#include "core/io/project_format.h"

#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QUuid>
#include <QXmlStreamWriter>

#include <zip.h>

#include <memory>
#include <set>

namespace paynter::fmi {

namespace {

    QString identifier(const QString& name)
    {
        QString out;
        for (const QChar c : name)
            out += (c.unicode() < 128 && (c.isLetterOrNumber() || c == QLatin1Char('_'))) ? c
                                                                                          : QLatin1Char('_');
        while (out.contains(QStringLiteral("__")))
            out.replace(QStringLiteral("__"), QStringLiteral("_"));
        if (out.isEmpty() || out == QLatin1String("_"))
            return QStringLiteral("paynter_model");
        if (out.front().isDigit() || out.front() == QLatin1Char('_'))
            out.prepend(QStringLiteral("m"));
        return out;
    }

    QString real(double v)
    {
        return QString::number(v, 'g', 17);
    }

    QString causalityName(Causality c)
    {
        switch (c) {
        case Causality::Parameter:
            return QStringLiteral("parameter");
        case Causality::CalculatedParameter:
            return QStringLiteral("calculatedParameter");
        case Causality::Output:
            return QStringLiteral("output");
        }
        return {};
    }

    QByteArray modelDescription(const FmuContents& c, const QString& modelName, const QString& description,
        const QString& tool, const Experiment& experiment, const CompiledModel& model,
        const std::vector<ScalarVariable>& variables)
    {
        QByteArray xml;
        QXmlStreamWriter w(&xml);
        w.setAutoFormatting(true);
        w.writeStartDocument();
        w.writeStartElement(QStringLiteral("fmiModelDescription"));
        w.writeAttribute(QStringLiteral("fmiVersion"), QStringLiteral("2.0"));
        w.writeAttribute(QStringLiteral("modelName"), modelName);
        w.writeAttribute(QStringLiteral("guid"), c.guid);
        if (!description.isEmpty())
            w.writeAttribute(QStringLiteral("description"), description);
        w.writeAttribute(QStringLiteral("generationTool"), tool);
        w.writeAttribute(QStringLiteral("variableNamingConvention"), QStringLiteral("flat"));
        w.writeAttribute(QStringLiteral("numberOfEventIndicators"), QStringLiteral("0"));

        w.writeStartElement(QStringLiteral("CoSimulation"));
        w.writeAttribute(QStringLiteral("modelIdentifier"), c.modelIdentifier);
        w.writeAttribute(QStringLiteral("needsExecutionTool"), QStringLiteral("false"));
        w.writeAttribute(QStringLiteral("canHandleVariableCommunicationStepSize"), QStringLiteral("true"));
        w.writeAttribute(QStringLiteral("canInterpolateInputs"), QStringLiteral("false"));
        w.writeAttribute(QStringLiteral("canBeInstantiatedOnlyOncePerProcess"), QStringLiteral("false"));
        w.writeAttribute(QStringLiteral("canNotUseMemoryManagementFunctions"), QStringLiteral("true"));
        w.writeEndElement();

        std::set<QString> unitNames;
        for (const auto& v : variables)
            if (!v.unit.isEmpty())
                unitNames.insert(v.unit);
        if (!unitNames.empty()) {
            w.writeStartElement(QStringLiteral("UnitDefinitions"));
            for (const QString& u : unitNames) {
                w.writeEmptyElement(QStringLiteral("Unit"));
                w.writeAttribute(QStringLiteral("name"), u);
            }
            w.writeEndElement();
        }

        w.writeEmptyElement(QStringLiteral("DefaultExperiment"));
        w.writeAttribute(QStringLiteral("startTime"), real(experiment.start));
        w.writeAttribute(QStringLiteral("stopTime"), real(experiment.stop));
        w.writeAttribute(QStringLiteral("tolerance"), real(experiment.solver.relTol));
        w.writeAttribute(QStringLiteral("stepSize"), real(experiment.outputInterval));

        w.writeStartElement(QStringLiteral("ModelVariables"));
        for (std::size_t vr = 0; vr < variables.size(); ++vr) {
            const ScalarVariable& v = variables[vr];
            w.writeStartElement(QStringLiteral("ScalarVariable"));
            w.writeAttribute(QStringLiteral("name"), v.name);
            w.writeAttribute(QStringLiteral("valueReference"), QString::number(vr));
            if (!v.description.isEmpty())
                w.writeAttribute(QStringLiteral("description"), v.description);
            w.writeAttribute(QStringLiteral("causality"), causalityName(v.causality));
            w.writeAttribute(QStringLiteral("variability"),
                v.causality == Causality::Output ? QStringLiteral("continuous") : QStringLiteral("fixed"));
            if (v.causality != Causality::Parameter)
                w.writeAttribute(QStringLiteral("initial"), QStringLiteral("calculated"));
            w.writeEmptyElement(QStringLiteral("Real"));
            if (!v.unit.isEmpty())
                w.writeAttribute(QStringLiteral("unit"), v.unit);
            if (v.causality == Causality::Parameter)
                w.writeAttribute(QStringLiteral("start"), real(model.system.parameters.value(v.parameter)));
            w.writeEndElement();
        }
        w.writeEndElement();

        // Indices are 1-based positions in ModelVariables; no dependencies listed = all.
        w.writeStartElement(QStringLiteral("ModelStructure"));
        w.writeStartElement(QStringLiteral("Outputs"));
        for (std::size_t i = 0; i < variables.size(); ++i)
            if (variables[i].causality == Causality::Output) {
                w.writeEmptyElement(QStringLiteral("Unknown"));
                w.writeAttribute(QStringLiteral("index"), QString::number(i + 1));
            }
        w.writeEndElement();
        w.writeStartElement(QStringLiteral("InitialUnknowns"));
        for (std::size_t i = 0; i < variables.size(); ++i)
            if (variables[i].causality != Causality::Parameter) {
                w.writeEmptyElement(QStringLiteral("Unknown"));
                w.writeAttribute(QStringLiteral("index"), QString::number(i + 1));
            }
        w.writeEndElement();
        w.writeEndElement();

        w.writeEndElement();
        w.writeEndDocument();
        return xml;
    }

    struct ArchiveCloser {
        void operator()(zip_t* z) const { zip_discard(z); }
    };

} // namespace

Result<FmuContents> fmuContents(
    const Project& project, const FmuOptions& options, const QString& sourceDirectory)
{
    Experiment experiment;
    if (!options.experiment.isEmpty()) {
        const Experiment* chosen = project.experiment(options.experiment);
        if (!chosen)
            return Result<FmuContents>::failure(
                Subject::experiment(options.experiment), QStringLiteral("no such experiment"));
        if (chosen->kind != QLatin1String("transient"))
            return Result<FmuContents>::failure(Subject::experiment(options.experiment),
                QStringLiteral("an FMU takes a transient experiment's settings, not a %1's")
                    .arg(chosen->kind));
        experiment = *chosen;
    }
    const QString model = options.model.isEmpty() ? experiment.model : options.model;
    auto compiled = CompiledModel::build(project, experiment.parameters, model, sourceDirectory);
    if (!compiled)
        return compiled.errors();
    auto variables = scalarVariables(*compiled, project, experiment);
    if (!variables)
        return variables.errors();

    // What the runtime compiles: the flat model with the experiment (its overrides, solver,
    // times and outputs); the outputs' specs come along.
    Project resource = compiled->flat;
    resource.submodels.clear();
    resource.ports.clear();
    resource.ui = {};
    resource.outputs = project.outputs;
    Experiment stored = experiment;
    stored.name = QString::fromLatin1(kFmuExperiment);
    stored.kind = QStringLiteral("transient");
    stored.model.clear();
    stored.metrics.clear();
    stored.analysis = {};
    resource.experiments = { stored };

    FmuContents c;
    const QString name
        = model.isEmpty() ? (project.name.isEmpty() ? QStringLiteral("model") : project.name) : model;
    c.modelIdentifier = identifier(name);
    c.resourceProject = io::writeProject(resource);
    const QByteArray md5 = QCryptographicHash::hash(c.resourceProject, QCryptographicHash::Md5);
    c.guid = QUuid::fromRfc4122(md5).toString(QUuid::WithBraces);
    c.modelDescription = modelDescription(c, name, model.isEmpty() ? project.description : QString(),
        options.generationTool, experiment, *compiled, *variables);
    return c;
}

Diagnostics writeFmu(
    const Project& project, const FmuOptions& options, const QString& sourceDirectory, const QString& path)
{
    Diagnostics problems;
    auto contents = fmuContents(project, options, sourceDirectory);
    if (!contents)
        return contents.errors();
    if (!QFileInfo(options.runtimeLibrary).isFile()) {
        problems.error(path,
            QStringLiteral("the FMU runtime library '%1' is missing (is Paynter installed completely?)")
                .arg(options.runtimeLibrary));
        return problems;
    }
    const QString temporary = path + QStringLiteral(".part");
    QFile::remove(temporary);
    int code = 0;
    std::unique_ptr<zip_t, ArchiveCloser> archive(
        zip_open(QFile::encodeName(temporary).constData(), ZIP_CREATE | ZIP_TRUNCATE, &code));
    if (!archive) {
        zip_error_t error;
        zip_error_init_with_code(&error, code);
        problems.error(path,
            QStringLiteral("cannot create: %1").arg(QString::fromLocal8Bit(zip_error_strerror(&error))));
        zip_error_fini(&error);
        return problems;
    }
    const auto addBuffer = [&](const char* name, const QByteArray& bytes) {
        // The bytes outlive zip_close: they belong to `contents`.
        zip_source_t* source
            = zip_source_buffer(archive.get(), bytes.constData(), zip_uint64_t(bytes.size()), 0);
        if (!source || zip_file_add(archive.get(), name, source, ZIP_FL_OVERWRITE | ZIP_FL_ENC_UTF_8) < 0) {
            zip_source_free(source);
            return false;
        }
        return true;
    };
    const QByteArray binary
        = QStringLiteral("binaries/linux64/%1.so").arg(contents->modelIdentifier).toUtf8();
    zip_source_t* library
        = zip_source_file(archive.get(), QFile::encodeName(options.runtimeLibrary).constData(), 0, -1);
    bool added = addBuffer("modelDescription.xml", contents->modelDescription)
        && addBuffer("resources/model.bgproj", contents->resourceProject);
    if (library
        && (!added || zip_file_add(archive.get(), binary.constData(), library, ZIP_FL_OVERWRITE) < 0)) {
        zip_source_free(library); // not taken by the archive
        added = false;
    }
    if (!added || !library) {
        problems.error(path,
            QStringLiteral("cannot add to the archive: %1")
                .arg(QString::fromLocal8Bit(zip_strerror(archive.get()))));
        QFile::remove(temporary);
        return problems;
    }
    if (zip_close(archive.get()) != 0) {
        problems.error(path,
            QStringLiteral("cannot write: %1").arg(QString::fromLocal8Bit(zip_strerror(archive.get()))));
        QFile::remove(temporary);
        return problems;
    }
    archive.release(); // zip_close freed it
    QFile::remove(path);
    if (!QFile::rename(temporary, path)) {
        problems.error(path, QStringLiteral("cannot move %1 into place").arg(temporary));
        QFile::remove(temporary);
    }
    return problems;
}

} // namespace paynter::fmi
