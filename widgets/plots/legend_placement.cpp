#include "widgets/plots/legend_placement.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace paynter::widgets {

namespace {

    // Position on the axis from 0 (left, bottom) to 1 (right, top); NaN when not drawable.
    double fraction(double v, const AxisView& axis)
    {
        if (!std::isfinite(v) || (axis.log && v <= 0))
            return std::nan("");
        double f = axis.log
            ? (std::log(v) - std::log(axis.lower)) / (std::log(axis.upper) - std::log(axis.lower))
            : (v - axis.lower) / (axis.upper - axis.lower);
        return axis.reversed ? 1.0 - f : f;
    }

    class Counter {
    public:
        Counter(const AxisView& x, const AxisView& y, double width, double height)
            : x_(x)
            , y_(y)
            , width_(width)
            , height_(height)
        {
        }

        // A point in data coordinates.
        void add(double x, double y) { addFraction(fraction(x, x_), fraction(y, y_)); }

        // A segment, sampled finely enough that a line crossing a corner is seen there.
        void addSegment(double x0, double y0, double x1, double y1)
        {
            const double u0 = fraction(x0, x_), v0 = fraction(y0, y_), u1 = fraction(x1, x_),
                         v1 = fraction(y1, y_);
            constexpr int kSteps = 16;
            for (int i = 0; i <= kSteps; ++i) {
                const double t = static_cast<double>(i) / kSteps;
                addFraction(u0 + t * (u1 - u0), v0 + t * (v1 - v0));
            }
        }

        const std::array<int, 4>& counts() const { return counts_; }

    private:
        void addFraction(double u, double v)
        {
            if (!(u >= 0 && u <= 1 && v >= 0 && v <= 1))
                return;
            const bool right = u >= 1 - width_, left = u <= width_, top = v >= 1 - height_,
                       bottom = v <= height_;
            counts_[0] += right && top;
            counts_[1] += left && top;
            counts_[2] += right && bottom;
            counts_[3] += left && bottom;
        }

        AxisView x_, y_;
        double width_, height_;
        std::array<int, 4> counts_ {}; // top right, top left, bottom right, bottom left
    };

    void addSeries(Counter& counter, const analysis::PlotSeries& s)
    {
        using Style = analysis::SeriesStyle;
        const std::size_t n = std::min(s.x.size(), s.y.size());
        switch (s.style) {
        case Style::Markers:
            for (std::size_t i = 0; i < n; ++i)
                counter.add(s.x[i], s.y[i]);
            break;
        case Style::Line:
        case Style::LineMarkers:
        case Style::Path:
            for (std::size_t i = 0; i + 1 < n; ++i)
                counter.addSegment(s.x[i], s.y[i], s.x[i + 1], s.y[i + 1]);
            if (n == 1)
                counter.add(s.x[0], s.y[0]);
            break;
        case Style::Band:
            for (std::size_t i = 0; i < n && i < s.upper.size(); ++i)
                counter.addSegment(s.x[i], s.y[i], s.x[i], s.upper[i]);
            break;
        case Style::Bars:
            for (std::size_t i = 0; i < n; ++i)
                for (double side : { -0.5, 0.0, 0.5 }) {
                    const double key = s.x[i] + side * s.width;
                    if (s.horizontal)
                        counter.addSegment(0.0, key, s.y[i], key);
                    else
                        counter.addSegment(key, 0.0, key, s.y[i]);
                }
            break;
        }
    }

} // namespace

double legendHeight(int entries)
{
    return std::min(0.7, 0.1 + 0.1 * entries);
}

Qt::Alignment emptiestCorner(
    const analysis::PlotPanel& panel, const AxisView& x, const AxisView& y, double height)
{
    Counter counter(x, y, 0.4, height);
    for (const analysis::PlotSeries& s : panel.series)
        addSeries(counter, s);
    const auto& counts = counter.counts();
    const std::array<Qt::Alignment, 4> corners { Qt::AlignTop | Qt::AlignRight, Qt::AlignTop | Qt::AlignLeft,
        Qt::AlignBottom | Qt::AlignRight, Qt::AlignBottom | Qt::AlignLeft };
    const auto best = std::min_element(counts.begin(), counts.end()); // the first of equals: top right first
    return corners[static_cast<std::size_t>(best - counts.begin())];
}

} // namespace paynter::widgets
