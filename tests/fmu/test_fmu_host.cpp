// An FMI 2.0 co-simulation host of our own for the FMUs `paynter-cli export-fmu` writes: it
// unpacks the .fmu (libzip), reads modelDescription.xml, dlopens the binary and drives it
// as any importer would (fmi2Instantiate, fmi2SetupExperiment, initialisation, a fmi2DoStep
// loop at the experiment's output interval, fmi2GetReal), then compares every output with
// `paynter-cli run` of the same experiment (its CSV, 15 digits) at 1e-8 relative. Covered:
// a first-order circuit, an algebraic loop, a stiff mass-spring-damper with a step input
// (the integrator restarts at its time) and experiment overrides, a motor, a parameter set
// through fmi2SetReal against `run --set`, and the refusals (wrong GUID, calculated
// parameters, a step from the wrong time).
#include "core/units/unit.h"
#include "fmu/fmi2_api.h"
#include "support/project_support.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>
#include <QXmlStreamReader>

#include <zip.h>

#include <dlfcn.h>

#include <cstdarg>
#include <cstdio>

using namespace paynter;

namespace {

struct Cli {
    int exitCode = -1;
    QString err;
};

Cli cli(const QStringList& arguments)
{
    QProcess process;
    process.start(QStringLiteral(PAYNTER_CLI_PATH), arguments);
    if (!process.waitForFinished(120000))
        qFatal("paynter-cli did not finish");
    return { process.exitCode(), QString::fromUtf8(process.readAllStandardError()) };
}

// Unpacks every entry of the zip at `path` under `target`.
bool unzip(const QString& path, const QString& target)
{
    int code = 0;
    zip_t* archive = zip_open(QFile::encodeName(path).constData(), ZIP_RDONLY, &code);
    if (!archive)
        return false;
    bool ok = true;
    const zip_int64_t n = zip_get_num_entries(archive, 0);
    for (zip_int64_t i = 0; i < n && ok; ++i) {
        const QString name = QString::fromUtf8(zip_get_name(archive, zip_uint64_t(i), 0));
        zip_stat_t stat;
        zip_stat_index(archive, zip_uint64_t(i), 0, &stat);
        QByteArray bytes(qsizetype(stat.size), '\0');
        zip_file_t* file = zip_fopen_index(archive, zip_uint64_t(i), 0);
        ok = file && zip_fread(file, bytes.data(), stat.size) == zip_int64_t(stat.size);
        if (file)
            zip_fclose(file);
        const QString out = QDir(target).filePath(name);
        QDir().mkpath(QFileInfo(out).absolutePath());
        QFile f(out);
        ok = ok && f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
    }
    zip_discard(archive);
    return ok;
}

struct Variable {
    QString name;
    unsigned reference = 0;
    QString causality;
    QString unit;
    double start = 0.0;
};

struct Description {
    QString identifier, guid;
    double start = 0, stop = 0, step = 0;
    std::vector<Variable> variables;
    QStringList entries; // element names seen, for structure checks
};

Description readDescription(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        qFatal("no %s", qPrintable(path));
    Description d;
    QXmlStreamReader xml(&file);
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        const auto a = xml.attributes();
        d.entries << xml.name().toString();
        if (xml.name() == QLatin1String("fmiModelDescription")) {
            d.guid = a.value(QLatin1String("guid")).toString();
            if (a.value(QLatin1String("fmiVersion")) != QLatin1String("2.0"))
                qFatal("fmiVersion is not 2.0");
        } else if (xml.name() == QLatin1String("CoSimulation")) {
            d.identifier = a.value(QLatin1String("modelIdentifier")).toString();
        } else if (xml.name() == QLatin1String("DefaultExperiment")) {
            d.start = a.value(QLatin1String("startTime")).toDouble();
            d.stop = a.value(QLatin1String("stopTime")).toDouble();
            d.step = a.value(QLatin1String("stepSize")).toDouble();
        } else if (xml.name() == QLatin1String("ScalarVariable")) {
            Variable v;
            v.name = a.value(QLatin1String("name")).toString();
            v.reference = a.value(QLatin1String("valueReference")).toUInt();
            v.causality = a.value(QLatin1String("causality")).toString();
            d.variables.push_back(v);
        } else if (xml.name() == QLatin1String("Real") && !d.variables.empty()) {
            d.variables.back().unit = a.value(QLatin1String("unit")).toString();
            d.variables.back().start = a.value(QLatin1String("start")).toDouble();
        }
    }
    if (xml.hasError())
        qFatal("%s: %s", qPrintable(path), qPrintable(xml.errorString()));
    return d;
}

QStringList logged; // the FMU's messages, for the refusal checks

void logger(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String message, ...)
{
    char text[2048];
    va_list args;
    va_start(args, message);
    std::vsnprintf(text, sizeof text, message, args);
    va_end(args);
    logged << QString::fromUtf8(text);
}

// The FMU's binary, loaded.
struct Binary {
    void* handle = nullptr;
    fmi2InstantiateTYPE* instantiate = nullptr;
    fmi2FreeInstanceTYPE* freeInstance = nullptr;
    fmi2SetupExperimentTYPE* setup = nullptr;
    fmi2EnterInitializationModeTYPE* enter = nullptr;
    fmi2ExitInitializationModeTYPE* exit = nullptr;
    fmi2DoStepTYPE* doStep = nullptr;
    fmi2GetRealTYPE* getReal = nullptr;
    fmi2SetRealTYPE* setReal = nullptr;
    fmi2TerminateTYPE* terminate = nullptr;
    fmi2GetVersionTYPE* version = nullptr;

    explicit Binary(const QString& path)
    {
        handle = dlopen(QFile::encodeName(path).constData(), RTLD_NOW | RTLD_LOCAL);
        if (!handle)
            qFatal("dlopen %s: %s", qPrintable(path), dlerror());
        instantiate = reinterpret_cast<fmi2InstantiateTYPE*>(symbol("fmi2Instantiate"));
        freeInstance = reinterpret_cast<fmi2FreeInstanceTYPE*>(symbol("fmi2FreeInstance"));
        setup = reinterpret_cast<fmi2SetupExperimentTYPE*>(symbol("fmi2SetupExperiment"));
        enter = reinterpret_cast<fmi2EnterInitializationModeTYPE*>(symbol("fmi2EnterInitializationMode"));
        exit = reinterpret_cast<fmi2ExitInitializationModeTYPE*>(symbol("fmi2ExitInitializationMode"));
        doStep = reinterpret_cast<fmi2DoStepTYPE*>(symbol("fmi2DoStep"));
        getReal = reinterpret_cast<fmi2GetRealTYPE*>(symbol("fmi2GetReal"));
        setReal = reinterpret_cast<fmi2SetRealTYPE*>(symbol("fmi2SetReal"));
        terminate = reinterpret_cast<fmi2TerminateTYPE*>(symbol("fmi2Terminate"));
        version = reinterpret_cast<fmi2GetVersionTYPE*>(symbol("fmi2GetVersion"));
    }
    ~Binary() { dlclose(handle); }
    Binary(const Binary&) = delete;
    Binary& operator=(const Binary&) = delete;
    void* symbol(const char* name)
    {
        void* s = dlsym(handle, name);
        if (!s)
            qFatal("the FMU lacks %s", name);
        return s;
    }
};

const fmi2CallbackFunctions kCallbacks { logger, nullptr, nullptr, nullptr, nullptr };

// An exported and unpacked FMU.
struct Fmu {
    QString folder;
    Description description;
    std::unique_ptr<Binary> binary;
    QString resources() const
    {
        return QUrl::fromLocalFile(QDir(folder).filePath(QStringLiteral("resources"))).toString();
    }
    const Variable* variable(const QString& name) const
    {
        for (const auto& v : description.variables)
            if (v.name == name)
                return &v;
        return nullptr;
    }
};

std::optional<Fmu> exportFmu(const QString& project, const QString& experiment, const QTemporaryDir& dir)
{
    const QString file = dir.filePath(QStringLiteral("model.fmu"));
    const Cli run = cli({ QStringLiteral("export-fmu"), test::sourcePath(project),
        QStringLiteral("--experiment"), experiment, QStringLiteral("--out"), file });
    if (run.exitCode != 0) {
        qWarning("export-fmu: %s", qPrintable(run.err));
        return std::nullopt;
    }
    Fmu fmu;
    fmu.folder = dir.filePath(QStringLiteral("unpacked"));
    if (!unzip(file, fmu.folder))
        return std::nullopt;
    fmu.description = readDescription(QDir(fmu.folder).filePath(QStringLiteral("modelDescription.xml")));
    fmu.binary = std::make_unique<Binary>(
        QDir(fmu.folder).filePath(QStringLiteral("binaries/linux64/%1.so").arg(fmu.description.identifier)));
    return fmu;
}

// `paynter-cli run` of the experiment: time and each output in SI units.
std::map<QString, std::vector<double>> runCli(const QString& project, const QString& experiment,
    const QTemporaryDir& dir, const QStringList& extra = {})
{
    const QString out = dir.filePath(QStringLiteral("run"));
    const Cli run = cli(QStringList { QStringLiteral("run"), test::sourcePath(project),
                            QStringLiteral("--experiment"), experiment, QStringLiteral("--out"), out }
        + extra);
    if (run.exitCode != 0)
        qFatal("run failed: %s", qPrintable(run.err));
    QFile csv(QDir(out).filePath(experiment + QStringLiteral(".csv")));
    if (!csv.open(QIODevice::ReadOnly))
        qFatal("no %s", qPrintable(csv.fileName()));
    const Project loaded = test::loadExample(project);
    const QStringList header = QString::fromUtf8(csv.readLine()).trimmed().split(QLatin1Char(','));
    std::vector<QString> names;
    std::vector<double> scales;
    for (QString field : header) {
        field.remove(QLatin1Char('"'));
        const QString name = field.section(QLatin1Char(' '), 0, 0);
        names.push_back(name);
        const OutputSpec* spec = loaded.output(name);
        double scale = 1.0;
        if (spec && !spec->unit.isEmpty())
            scale = units::parse(spec->unit)->scale;
        scales.push_back(scale);
    }
    std::map<QString, std::vector<double>> columns;
    while (!csv.atEnd()) {
        const QStringList fields = QString::fromUtf8(csv.readLine()).trimmed().split(QLatin1Char(','));
        for (qsizetype i = 0; i < fields.size() && std::size_t(i) < names.size(); ++i)
            columns[names[std::size_t(i)]].push_back(fields[i].toDouble() * scales[std::size_t(i)]);
    }
    return columns;
}

// Steps the FMU over the run's time points and compares its outputs with the run's.
QString compare(Fmu& fmu, const std::map<QString, std::vector<double>>& run,
    const std::vector<std::pair<QString, double>>& set = {})
{
    Binary& b = *fmu.binary;
    fmi2Component c = b.instantiate("host", fmi2CoSimulation, fmu.description.guid.toUtf8().constData(),
        fmu.resources().toUtf8().constData(), &kCallbacks, fmi2False, fmi2False);
    if (!c)
        return QStringLiteral("fmi2Instantiate failed: %1").arg(logged.join(QLatin1Char('\n')));
    const std::vector<double>& times = run.at(QStringLiteral("time"));
    QString problem;
    if (b.setup(c, fmi2False, 0.0, times.front(), fmi2True, times.back()) != fmi2OK || b.enter(c) != fmi2OK)
        problem = QStringLiteral("setup failed");
    for (const auto& [name, value] : set) {
        const fmi2ValueReference vr = fmu.variable(name)->reference;
        if (problem.isEmpty() && b.setReal(c, &vr, 1, &value) != fmi2OK)
            problem = QStringLiteral("fmi2SetReal %1 failed").arg(name);
    }
    if (problem.isEmpty() && b.exit(c) != fmi2OK)
        problem = QStringLiteral("fmi2ExitInitializationMode failed: %1").arg(logged.join(QLatin1Char('\n')));
    std::vector<std::pair<fmi2ValueReference, const std::vector<double>*>> outputs;
    for (const auto& v : fmu.description.variables)
        if (v.causality == QLatin1String("output"))
            outputs.emplace_back(v.reference, &run.at(v.name));
    if (outputs.empty())
        problem = QStringLiteral("no outputs");
    double worst = 0.0;
    for (std::size_t k = 0; k < times.size() && problem.isEmpty(); ++k) {
        if (k > 0 && b.doStep(c, times[k - 1], times[k] - times[k - 1], fmi2True) != fmi2OK) {
            problem = QStringLiteral("fmi2DoStep at t = %1 failed: %2")
                          .arg(times[k - 1])
                          .arg(logged.join(QLatin1Char('\n')));
            break;
        }
        for (const auto& [vr, column] : outputs) {
            double value = 0.0;
            if (b.getReal(c, &vr, 1, &value) != fmi2OK) {
                problem = QStringLiteral("fmi2GetReal failed");
                break;
            }
            // 1e-8 relative; values crossing zero against the column's scale (the CSV has 15 digits).
            double scale = 0.0;
            for (double x : *column)
                scale = std::max(scale, std::abs(x));
            const double expected = (*column)[k];
            const double error = std::abs(value - expected) / (std::abs(expected) + 1e-6 * scale + 1e-300);
            worst = std::max(worst, error);
            if (error > 1e-8) {
                problem = QStringLiteral("output %1 at t = %2: FMU %3, run %4")
                              .arg(vr)
                              .arg(times[k])
                              .arg(value, 0, 'g', 17)
                              .arg(expected, 0, 'g', 17);
                break;
            }
        }
    }
    b.terminate(c);
    b.freeInstance(c);
    if (problem.isEmpty())
        qInfo("%zu time points, %zu outputs, worst relative difference %.3g", times.size(), outputs.size(),
            worst);
    return problem;
}

} // namespace

class TestFmuHost : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void runsLikePaynterCli_data()
    {
        QTest::addColumn<QString>("project");
        QTest::addColumn<QString>("experiment");
        QTest::newRow("rc-circuit") << QStringLiteral("projects/examples/rc-circuit.bgproj")
                                    << QStringLiteral("charge");
        QTest::newRow("resistive-loop")
            << QStringLiteral("projects/examples/resistive-loop.bgproj") << QStringLiteral("charge");
        QTest::newRow("msd step_stiff")
            << QStringLiteral("projects/examples/mass-spring-damper.bgproj") << QStringLiteral("step_stiff");
        QTest::newRow("dc-motor") << QStringLiteral("projects/examples/dc-motor.bgproj")
                                  << QStringLiteral("start-up");
    }

    void runsLikePaynterCli()
    {
        QFETCH(QString, project);
        QFETCH(QString, experiment);
        QTemporaryDir dir;
        auto fmu = exportFmu(project, experiment, dir);
        QVERIFY(fmu);
        QCOMPARE(QString::fromLatin1(fmu->binary->version()), QStringLiteral("2.0"));
        const QString problem = compare(*fmu, runCli(project, experiment, dir));
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }

    // The description: parameters with SI units and their values, formulas as calculated
    // parameters, the outputs; a parameter set before initialisation acts as `run --set`.
    void parametersAreSetLikeRunSet()
    {
        QTemporaryDir dir;
        const QString project = QStringLiteral("projects/examples/rc-circuit.bgproj");
        auto fmu = exportFmu(project, QStringLiteral("charge"), dir);
        QVERIFY(fmu);
        const Variable* r = fmu->variable(QStringLiteral("R"));
        const Variable* tau = fmu->variable(QStringLiteral("tau"));
        const Variable* v = fmu->variable(QStringLiteral("v_C"));
        QVERIFY(r && tau && v);
        QCOMPARE(r->causality, QStringLiteral("parameter"));
        QCOMPARE(r->unit, QStringLiteral("Ohm"));
        QCOMPARE(r->start, 1000.0); // 1 kOhm in SI
        QCOMPARE(tau->causality, QStringLiteral("calculatedParameter"));
        QCOMPARE(v->causality, QStringLiteral("output"));
        QCOMPARE(v->unit, QStringLiteral("V"));
        QVERIFY(fmu->description.entries.contains(QStringLiteral("ModelStructure")));

        // R = 2.5 kOhm through the FMU and through run --set (in the parameter's unit).
        const QString problem = compare(*fmu,
            runCli(
                project, QStringLiteral("charge"), dir, { QStringLiteral("--set"), QStringLiteral("R=2.5") }),
            { { QStringLiteral("R"), 2500.0 } });
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }

    void refusesWhatTheStandardForbids()
    {
        QTemporaryDir dir;
        auto fmu
            = exportFmu(QStringLiteral("projects/examples/rc-circuit.bgproj"), QStringLiteral("charge"), dir);
        QVERIFY(fmu);
        Binary& b = *fmu->binary;
        logged.clear();
        QVERIFY(!b.instantiate("host", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}",
            fmu->resources().toUtf8().constData(), &kCallbacks, fmi2False, fmi2False));
        QVERIFY2(logged.join(QLatin1Char(' ')).contains(QStringLiteral("GUID")),
            qPrintable(logged.join(QLatin1Char(' '))));
        QVERIFY(!b.instantiate("host", fmi2ModelExchange, fmu->description.guid.toUtf8().constData(),
            fmu->resources().toUtf8().constData(), &kCallbacks, fmi2False, fmi2False));

        fmi2Component c = b.instantiate("host", fmi2CoSimulation, fmu->description.guid.toUtf8().constData(),
            fmu->resources().toUtf8().constData(), &kCallbacks, fmi2False, fmi2False);
        QVERIFY(c);
        const fmi2ValueReference tau = fmu->variable(QStringLiteral("tau"))->reference;
        const double one = 1.0;
        logged.clear();
        QCOMPARE(b.setReal(c, &tau, 1, &one), fmi2Error); // calculated
        QVERIFY(logged.join(QLatin1Char(' ')).contains(QStringLiteral("tau")));
        b.freeInstance(c);

        c = b.instantiate("host", fmi2CoSimulation, fmu->description.guid.toUtf8().constData(),
            fmu->resources().toUtf8().constData(), &kCallbacks, fmi2False, fmi2False);
        QVERIFY(c);
        QCOMPARE(b.setup(c, fmi2False, 0.0, 0.0, fmi2True, 1.0), fmi2OK);
        QCOMPARE(b.enter(c), fmi2OK);
        QCOMPARE(b.exit(c), fmi2OK);
        QCOMPARE(b.doStep(c, 0.0, 0.1, fmi2True), fmi2OK);
        logged.clear();
        QCOMPARE(b.doStep(c, 0.5, 0.1, fmi2True), fmi2Error); // the FMU is at 0.1
        QVERIFY(logged.join(QLatin1Char(' ')).contains(QStringLiteral("0.1")));
        b.freeInstance(c);
    }
};

QTEST_GUILESS_MAIN(TestFmuHost)
#include "test_fmu_host.moc"
