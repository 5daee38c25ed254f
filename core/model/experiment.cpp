#include "core/model/experiment.h"

namespace paynter {

QString methodName(SolverMethod m)
{
    switch (m) {
    case SolverMethod::Auto:
        return QStringLiteral("auto");
    case SolverMethod::Exact:
        return QStringLiteral("exact");
    case SolverMethod::Adams:
        return QStringLiteral("adams");
    case SolverMethod::Bdf:
        return QStringLiteral("bdf");
    case SolverMethod::ArkodeEsdirk:
        return QStringLiteral("arkode-esdirk4");
    case SolverMethod::ArkodeSdirk:
        return QStringLiteral("arkode-sdirk4");
    case SolverMethod::ArkodeKvaerno:
        return QStringLiteral("arkode-kvaerno5");
    case SolverMethod::Rk4:
        return QStringLiteral("rk4");
    }
    return {};
}

bool methodFromName(const QString& name, SolverMethod& m)
{
    const QString lower = name.toLower();
    const QString bare = lower.startsWith(QLatin1String("cvode-")) ? lower.mid(6) : lower;
    for (auto candidate :
        { SolverMethod::Auto, SolverMethod::Exact, SolverMethod::Adams, SolverMethod::Bdf, SolverMethod::Rk4,
            SolverMethod::ArkodeEsdirk, SolverMethod::ArkodeSdirk, SolverMethod::ArkodeKvaerno })
        if (methodName(candidate) == lower
            || (bare != lower && (candidate == SolverMethod::Adams || candidate == SolverMethod::Bdf)
                && methodName(candidate) == bare)) {
            m = candidate;
            return true;
        }
    return false;
}

} // namespace paynter
