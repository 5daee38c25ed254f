#include "plot_output.h"

#include "core/analysis/plot_spec.h"
#include "widgets/plots/plot_export.h"

#include <QDir>

#include <cstring>

namespace paynter::cli {

bool isPlotFormat(const QString& format)
{
    return widgets::plotFormatFromName(format).has_value();
}

bool wantsPlot(int argc, char* argv[])
{
    if (argc > 1 && std::strcmp(argv[1], "report") == 0) // the report draws its plots and diagram
        return true;
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--plot") == 0 || std::strncmp(argv[i], "--plot=", 7) == 0)
            return true;
    return false;
}

Result<QString> writePlot(const ExperimentResult& result, const QString& format, const QString& directory)
{
    const auto kind = widgets::plotFormatFromName(format);
    if (!kind)
        return Result<QString>::failure(
            QString(), QStringLiteral("--plot must be png, svg or pdf, got '%1'").arg(format));
    const QString path
        = QDir(directory).filePath(result.experiment + QLatin1Char('.') + widgets::plotFormatSuffix(*kind));
    const Diagnostics errors = widgets::exportPlot(analysis::standardPlot(result), path, *kind);
    if (errors.hasErrors())
        return Result<QString>(errors);
    return path;
}

} // namespace paynter::cli
