#pragma once
// What the slider tests share: where a slider's handle is, the curves the run panel plots,
// the curves runExperiment gives for the same overrides, and comparing them at a tolerance.
#include "core/kinds/run_experiment.h"
#include "support/testsupport.h"
#include "widgets/editor/drag_slider.h"
#include "widgets/editor/editor_window.h"
#include "widgets/editor/parameter_slider.h"
#include "widgets/editor/run_panel.h"
#include "widgets/plots/interactive_plot.h"
#include "widgets/plots/qcustomplot_include.h"

#include <QStyleOptionSlider>

#include <cmath>
#include <vector>

namespace paynter::test {

using widgets::DragSlider;
using widgets::EditorWindow;
using widgets::ParameterSlider;

inline QPoint handleCentre(DragSlider* slider)
{
    QStyleOptionSlider option;
    option.initFrom(slider);
    option.orientation = slider->orientation();
    option.minimum = slider->minimum();
    option.maximum = slider->maximum();
    option.sliderPosition = slider->sliderPosition();
    option.sliderValue = slider->value();
    option.singleStep = slider->singleStep();
    option.pageStep = slider->pageStep();
    option.subControls = QStyle::SC_SliderGroove | QStyle::SC_SliderHandle;
    return slider->style()
        ->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, slider)
        .center();
}

// The curves the window's plot draws for its current result (the faint overlays left out).
inline std::vector<std::vector<double>> plottedCurves(QCustomPlot* plot)
{
    std::vector<std::vector<double>> curves;
    for (int i = 0; i < plot->plottableCount(); ++i) {
        auto* graph = qobject_cast<QCPGraph*>(plot->plottable(i));
        if (!graph || graph->property("overlay").toBool())
            continue;
        std::vector<double> values;
        for (auto it = graph->data()->constBegin(); it != graph->data()->constEnd(); ++it) {
            values.push_back(it->key);
            values.push_back(it->value);
        }
        curves.push_back(std::move(values));
    }
    return curves;
}

inline bool sameCurves(
    const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b, double relTol)
{
    if (a.size() != b.size() || a.empty())
        return false;
    for (std::size_t c = 0; c < a.size(); ++c) {
        if (a[c].size() != b[c].size() || a[c].empty())
            return false;
        for (std::size_t i = 0; i < a[c].size(); ++i)
            if (!test::closeRelative(a[c][i], b[c][i], relTol, 1e-300))
                return false;
    }
    return true;
}

// What runExperiment() gives for the window's project with the overrides, drawn as the
// window's plot draws it.
inline std::vector<std::vector<double>> expectedCurves(EditorWindow& window, const QString& experiment,
    const QMap<QString, QString>& overrides, ExperimentResult* result = nullptr)
{
    const Project& project = window.document()->project();
    const Experiment* e = project.experiment(experiment);
    if (!e)
        return {};
    auto run = runExperiment(
        project, *e, overrides, nullptr, QFileInfo(window.document()->filePath()).absolutePath());
    if (!run)
        return {};
    if (result)
        *result = run.value();
    widgets::InteractivePlot plot;
    plot.resize(window.runPanel()->plotView()->size());
    plot.showResult(run.value());
    return plottedCurves(plot.plot());
}

inline bool sameColumns(const ExperimentResult& a, const ExperimentResult& b, double relTol)
{
    if (a.independent.size() != b.independent.size() || a.columns.size() != b.columns.size()
        || a.independent.empty())
        return false;
    for (std::size_t c = 0; c < a.columns.size(); ++c)
        for (std::size_t i = 0; i < a.independent.size(); ++i)
            if (!test::closeRelative(a.columns[c].values[i], b.columns[c].values[i], relTol, 1e-300))
                return false;
    return true;
}

// The value text a slider stands at.
inline QString textAt(ParameterSlider* slider)
{
    return slider->setting().text(slider->setting().valueAt(slider->slider()->value()));
}

} // namespace paynter::test
