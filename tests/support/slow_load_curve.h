#pragma once
// A flagship whose load curve takes over a second, for the tests that watch a run grow, stop
// it, or rerun it: load-z cut to 4 load masses on one thread, each point cut to its first
// 0.3 s (a sixth of that under the sanitizers, which run the code six times slower) and solved
// by CVODE, about a third of a second a point in either suite (the exact solver, chosen by
// "auto", finishes all four in milliseconds). Longer points would only slow the suite: 1 s
// points made the tests that use this take three minutes each under the sanitizers.
#include "support/sanitizer_slowdown.h"
#include "support/testsupport.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

namespace paynter::test {

inline QString slowLoadCurveFlagship(const QTemporaryDir& dir)
{
    QFile in(sourcePath(QStringLiteral("projects/piezo-platform.bgproj")));
    if (!in.open(QIODevice::ReadOnly))
        qFatal("cannot read the flagship");
    QJsonObject project = QJsonDocument::fromJson(in.readAll()).object();
    QJsonArray experiments = project.value(QStringLiteral("experiments")).toArray();
    for (qsizetype i = 0; i < experiments.size(); ++i) {
        QJsonObject e = experiments[i].toObject();
        const QString name = e.value(QStringLiteral("name")).toString();
        if (name == QLatin1String("load-z-point")) {
            e.insert(QStringLiteral("stop"), 0.3 / kSanitizerSlowdown);
            QJsonObject solver = e.value(QStringLiteral("solver")).toObject();
            solver.insert(QStringLiteral("method"), QStringLiteral("bdf"));
            e.insert(QStringLiteral("solver"), solver);
        }
        if (name == QLatin1String("load-z")) {
            QJsonObject analysis = e.value(QStringLiteral("analysis")).toObject();
            analysis.insert(QStringLiteral("threads"), 1);
            analysis.insert(QStringLiteral("parameters"),
                QJsonArray { QJsonObject { { QStringLiteral("name"), QStringLiteral("m_load") },
                    { QStringLiteral("values"), QJsonArray { 0.0, 0.1, 0.2, 0.3 } } } });
            e.insert(QStringLiteral("analysis"), analysis);
        }
        experiments[i] = e;
    }
    project.insert(QStringLiteral("experiments"), experiments);
    const QString path = dir.filePath(QStringLiteral("piezo-platform.bgproj"));
    if (!writeFile(path, QJsonDocument(project).toJson()))
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

} // namespace paynter::test
