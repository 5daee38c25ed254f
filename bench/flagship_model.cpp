#include "flagship_model.h"

#include "core/io/project_file.h"
#include "core/io/project_format.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

namespace paynter::bench {

namespace {

    Eigen::MatrixXd matrixFrom(const QJsonArray& rows)
    {
        const Eigen::Index cols = rows.isEmpty() ? 0 : rows.first().toArray().size();
        Eigen::MatrixXd m(rows.size(), cols);
        for (Eigen::Index i = 0; i < m.rows(); ++i)
            for (Eigen::Index j = 0; j < cols; ++j)
                m(i, j) = rows[static_cast<qsizetype>(i)].toArray()[static_cast<qsizetype>(j)].toDouble(
                    std::nan(""));
        return m;
    }

    double relativeDifference(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y)
    {
        if (x.rows() != y.rows() || x.cols() != y.cols())
            return std::nan("");
        const double scale = std::max(x.cwiseAbs().maxCoeff(), y.cwiseAbs().maxCoeff());
        return scale > 0 ? (x - y).cwiseAbs().maxCoeff() / scale : 0.0;
    }

    // A, B, C, D as `paynter-cli run` reports them for a `linear` experiment about the
    // initial state, added to a copy of the project; the issue asks that the peers solve
    // the matrices the command line exports.
    bool matricesFromCli(const BenchContext& context, FlagshipModel& f, QString& why)
    {
        const Experiment* transient = f.project.experiment(f.experiment);
        Project copy = f.project;
        Experiment linear;
        linear.name = QStringLiteral("bench-linear");
        linear.kind = QStringLiteral("linear");
        linear.parameters = transient->parameters;
        linear.analysis = QJsonObject { { QStringLiteral("inputs"), QJsonArray { f.model.inputName } },
            { QStringLiteral("outputs"), QJsonArray { f.model.outputName } },
            { QStringLiteral("operatingPoint"), QStringLiteral("initial") },
            { QStringLiteral("time"), f.model.start }, { QStringLiteral("fmin"), 1.0 },
            { QStringLiteral("fmax"), 100.0 }, { QStringLiteral("points"), 10 } };
        copy.experiments.push_back(linear);
        const QString projectPath = QDir(context.workDir).filePath(QStringLiteral("flagship-linear.bgproj"));
        if (const auto saved = io::saveProjectFile(copy, projectPath); saved.hasErrors()) {
            why = saved.toString();
            return false;
        }
        const QString outDir = QDir(context.workDir).filePath(QStringLiteral("cli-linear"));
        const auto run = runProcess({ context.cliPath, QStringLiteral("run"), projectPath,
            QStringLiteral("--experiment"), linear.name, QStringLiteral("--out"), outDir });
        if (run.exitCode != 0) {
            why = QStringLiteral("paynter-cli run of a linear experiment failed: %1")
                      .arg(run.errors.trimmed());
            return false;
        }
        QFile json(QDir(outDir).filePath(linear.name + QStringLiteral(".json")));
        if (!json.open(QIODevice::ReadOnly)) {
            why = QStringLiteral("no %1").arg(json.fileName());
            return false;
        }
        const QJsonObject lm = QJsonDocument::fromJson(json.readAll())
                                   .object()
                                   .value(QStringLiteral("details"))
                                   .toObject()
                                   .value(QStringLiteral("linearModel"))
                                   .toObject();
        if (lm.isEmpty()) {
            why = QStringLiteral("the linear result's JSON has no details.linearModel");
            return false;
        }
        const Eigen::MatrixXd a = matrixFrom(lm.value(QStringLiteral("A")).toArray());
        const Eigen::MatrixXd b = matrixFrom(lm.value(QStringLiteral("B")).toArray());
        const Eigen::MatrixXd c = matrixFrom(lm.value(QStringLiteral("C")).toArray());
        const Eigen::MatrixXd d = matrixFrom(lm.value(QStringLiteral("D")).toArray());
        const double worst = std::max({ relativeDifference(a, f.model.a), relativeDifference(b, f.model.b),
            relativeDifference(c, f.model.c), relativeDifference(d, f.model.d) });
        if (!(worst <= 1e-12)) {
            why = QStringLiteral("paynter-cli's A, B, C, D differ from Tape::linearise by %1 (relative)")
                      .arg(worst);
            return false;
        }
        f.model.a = a;
        f.model.b = b;
        f.model.c = c;
        f.model.d = d;
        f.matrixSource = QStringLiteral(
            "paynter-cli run (linear kind, details.linearModel); equal to Tape::linearise to %1")
                             .arg(worst, 0, 'g', 2);
        return true;
    }

    Result<FlagshipModel> tryModel(const BenchContext& context, QString path, const QString& experiment)
    {
        auto project = io::loadProjectFile(path);
        if (!project)
            return Result<FlagshipModel>(project.errors());
        Experiment* e = nullptr;
        for (auto& candidate : project->experiments)
            if (candidate.name == experiment)
                e = &candidate;
        if (!e)
            return Result<FlagshipModel>::failure(path, QStringLiteral("no experiment '%1'").arg(experiment));
        // Rows 1 and 2 compare CVODE with CVODE: a copy of the project forces BDF where the
        // file leaves the choice to the exact solver (row 7 measures that).
        if (e->solver.method == SolverMethod::Auto || e->solver.method == SolverMethod::Exact) {
            e->solver.method = SolverMethod::Bdf;
            const QString copy
                = QDir(context.workDir)
                      .filePath(QFileInfo(path).completeBaseName() + QStringLiteral("-cvode-bdf.bgproj"));
            if (const Diagnostics saved = io::saveProjectFile(project.value(), copy); saved.hasErrors())
                return Result<FlagshipModel>(saved);
            path = copy;
        }
        auto ss = exportStateSpace(project.value(), *e);
        if (!ss)
            return Result<FlagshipModel>(ss.errors());
        FlagshipModel f;
        f.path = path;
        f.experiment = experiment;
        f.project = std::move(project.value());
        f.model = std::move(ss.value());
        f.matrixSource = QStringLiteral("Tape::linearise in paynter-bench");
        return f;
    }

} // namespace

Result<FlagshipModel> prepareFlagship(const BenchContext& context)
{
    const QString flagship
        = QDir(context.sourceDir).filePath(QStringLiteral("projects/piezo-platform.bgproj"));
    QString note;
    std::optional<FlagshipModel> chosen;
    if (QFileInfo::exists(flagship)) {
        auto f = tryModel(context, flagship, QStringLiteral("travel-x"));
        if (f) {
            chosen = std::move(f.value());
            chosen->standIn = false;
            chosen->label = QStringLiteral("flagship travel-x");
        } else {
            note
                = QStringLiteral("projects/piezo-platform.bgproj travel-x not usable: %1").arg(f.errorText());
        }
    } else {
        note = QStringLiteral("projects/piezo-platform.bgproj does not exist yet");
    }
    if (!chosen) {
        auto f = tryModel(context,
            QDir(context.sourceDir).filePath(QStringLiteral("bench/models/flagship-standin.bgproj")),
            QStringLiteral("travel-x"));
        if (!f)
            return f;
        chosen = std::move(f.value());
        chosen->standIn = true;
        chosen->label = QStringLiteral("stand-in travel-x");
        chosen->note = note;
    }
    QString why;
    if (!matricesFromCli(context, *chosen, why))
        chosen->matrixSource += QStringLiteral(" (paynter-cli export unavailable: %1)").arg(why);
    return std::move(*chosen);
}

} // namespace paynter::bench
