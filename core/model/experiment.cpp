#include "core/model/experiment.h"

namespace paynter {

QString methodName(SolverMethod m)
{
    switch (m) {
    case SolverMethod::Adams:
        return QStringLiteral("adams");
    case SolverMethod::Bdf:
        return QStringLiteral("bdf");
    case SolverMethod::Rk4:
        return QStringLiteral("rk4");
    }
    return {};
}

bool methodFromName(const QString& name, SolverMethod& m)
{
    for (auto candidate : { SolverMethod::Adams, SolverMethod::Bdf, SolverMethod::Rk4 })
        if (methodName(candidate) == name.toLower()) {
            m = candidate;
            return true;
        }
    return false;
}

} // namespace paynter
