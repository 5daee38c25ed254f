#pragma once
// A result's standard plot to work with: zoom (wheel) and pan (drag) each panel, double-
// click or "Fit" to rescale, click a legend entry to hide or show its curve, two cursors
// (click: A, Shift+click: B) with the values of every curve at each and their differences,
// a display unit per axis (right-click an axis: m, mm, um, ...; readable ones by default),
// ticks spaced for the panel's size, export to PNG, SVG, PDF and CSV and a copy to the
// clipboard (the picture and the CSV), measured data (CSV) drawn over a time plot as
// markers (widgets/plots/measured_overlay). Earlier runs can be drawn under the current one,
// faint, in the same units. While a run goes, show() is called again and again: a view
// the user zoomed stays where it is.
#include "core/analysis/plot_spec.h"
#include "widgets/plots/display_units.h"
#include "widgets/plots/measured_overlay.h"
#include "widgets/plots/plot_export.h"

#include <QWidget>

#include <functional>
#include <map>
#include <optional>

class QCustomPlot;
class QCPAxis;
class QCPAxisRect;
class QCPGraph;
class QLabel;
class QMouseEvent;
class QScrollArea;
class QToolButton;

namespace paynter::widgets {

struct PlotOverlay {
    ExperimentResult result;
    QString label; // "run 2 (k = 50)"
};

class InteractivePlot : public QWidget {
    Q_OBJECT

public:
    explicit InteractivePlot(QWidget* parent = nullptr);

    // Plots `result` (its standardPlot). `live`: a partial result of a run that goes on,
    // so a zoomed view is kept and the axes are not refitted unless the user has not touched them.
    void showResult(const ExperimentResult& result, bool live = false);
    void setOverlays(std::vector<PlotOverlay> overlays);
    void clear();

    QCustomPlot* plot() const { return m_plot; }
    const analysis::PlotSpec& shownSpec() const { return m_shown; } // in the display units
    bool hasResult() const { return m_result.has_value(); }

    // The unit an axis is shown in; setting one the axis cannot take returns false.
    QString axisUnit(const AxisRef& axis) const;
    bool setAxisUnit(const AxisRef& axis, const QString& unit);

    // Cursors in the x units of `panel`; the read-out names every curve of the panels
    // that share that x axis.
    void setCursor(int which, int panel, double x); // which: 0 = A, 1 = B
    QString readout() const;
    void setCursorsEnabled(bool enabled);

    void fit(); // rescales every panel to its data (what double-click does)

    // Measured data over a time plot ("Measured" button): kept across runs until removed.
    // The file to add is asked for with a dialog, or by `prompt` when set (tests answer it).
    bool addMeasured(const QString& path);
    void removeMeasured();
    const std::vector<MeasuredOverlay>& measured() const { return m_measured; }
    void setMeasuredPrompt(std::function<QString()> prompt) { m_measuredPrompt = std::move(prompt); }
    Diagnostics exportTo(const QString& path) const; // by suffix: png, svg, pdf, csv
    void copyToClipboard() const;

Q_SIGNALS:
    void replotted();
    void message(const QString& text); // for the window's messages (a file that did not read)

private:
    void render();
    void drawOverlays();
    void widenToShow(QCPGraph* overlay);
    void drawCursors();
    void updateReadout();
    void spaceTicks();
    void axisMenu(QCPAxis* axis, const QPoint& globalPosition);
    void pressed(QMouseEvent* event);
    void chooseExport();
    int panelOf(const QCPAxisRect* rect) const;
    std::optional<AxisRef> refOf(const QCPAxis* axis) const;

    QCustomPlot* m_plot = nullptr;
    QScrollArea* m_scroll = nullptr;
    QLabel* m_readout = nullptr;
    QToolButton* m_cursorButton = nullptr;
    std::optional<ExperimentResult> m_result;
    analysis::PlotSpec m_spec; // as standardPlot() made it
    analysis::PlotSpec m_shown; // in the display units
    std::map<AxisRef, QString> m_units; // the user's choices
    std::vector<PlotOverlay> m_overlays;
    std::vector<MeasuredOverlay> m_measured;
    std::function<QString()> m_measuredPrompt;
    QStringList m_unplacedMeasured; // labels of measured data no panel of the plot shows
    struct Cursor {
        int panel = 0;
        double x = 0.0;
    };
    std::optional<Cursor> m_cursors[2];
    bool m_userView = false; // zoomed or panned since the last fit
};

} // namespace paynter::widgets
