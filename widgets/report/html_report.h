#pragma once
// One self-contained HTML file for a lab notebook (`paynter-cli report`, the editor's File >
// Export report): the bond graph and the experiment's standard plot as inline SVG, the
// parameter table (expression, unit, SI value, the experiment's overrides), the metrics,
// the solver settings and statistics, and the messages of the build and the run. No
// scripts, no external files; the text is well-formed XHTML, so any XML reader can check it.
// Needs a QApplication (the drawings use the widgets' renderers offscreen).
#include "core/experiment/transient.h"

#include <QByteArray>

namespace paynter::widgets {

struct ReportInput {
    const Project& project;
    QString projectPath; // shown in the header; its folder resolves library components
    const Experiment& experiment;
    const ExperimentResult& result;
    QString generator = QStringLiteral("Paynter");
};

Result<QByteArray> htmlReport(const ReportInput& input);

// The bond graph of the project's main graph as an SVG document (the editor's drawing).
QByteArray diagramSvg(const Project& project);

} // namespace paynter::widgets
