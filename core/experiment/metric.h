#pragma once
// A metric of an experiment's result (a stroke, a natural frequency, a sensitivity): one
// named number in SI with its SI unit text, and the unit a person wants to read it in (the
// display unit of the output it measures), so the run panel shows a stroke of 289.8 um while
// result files keep SI (0.00028982985 m). Metrics are kept in name order, the order result
// files and shards list them in.
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace paynter {

struct Metric {
    QString name;
    double value = 0.0; // SI; NaN when there is no number
    QString unit; // SI unit text ("m", "m/V", "Hz", "%", "1"); "" when the dimension is unknown
    QString displayUnit {}; // the unit to show it in ("um"); "" = its SI unit

    // The value and unit it is shown in: the display unit when it is one of the SI unit's
    // quantity, else the SI value and unit.
    double shownValue() const;
    QString shownUnit() const;

    bool operator==(const Metric&) const = default;
};

class Metrics {
public:
    // Adds the metric, or replaces the one of the same name.
    void set(Metric metric);
    const Metric* find(const QString& name) const;
    bool contains(const QString& name) const { return find(name) != nullptr; }
    std::optional<double> value(const QString& name) const; // SI; nullopt when there is none
    QStringList names() const;

    bool isEmpty() const { return m_metrics.empty(); }
    std::size_t size() const { return m_metrics.size(); }
    void clear() { m_metrics.clear(); }
    std::vector<Metric>::const_iterator begin() const { return m_metrics.begin(); }
    std::vector<Metric>::const_iterator end() const { return m_metrics.end(); }

    bool operator==(const Metrics&) const = default;

private:
    std::vector<Metric> m_metrics; // sorted by name
};

} // namespace paynter
