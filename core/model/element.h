#pragma once
// One element of a bond graph or its signal part, as a plain value.
#include "core/model/element_kind.h"
#include "core/model/ids.h"

#include <QMap>
#include <QPointF>
#include <QString>

#include <utility>
#include <vector>

namespace paynter {

struct Element {
    ElementId id;
    ElementKind kind = ElementKind::ZeroJunction;
    QString name;
    QPointF position;
    // Parameter name -> expression over the parameter table (see ElementKindInfo).
    QMap<QString, QString> parameters;
    // Optional nonlinear constitutive law in the element's port variables, e.g.
    // "e = R*f*abs(f)" for an R, "e = q/C + a*q^3" for a C, "f = p/I" for an I.
    QString law;
    // Signal inputs, in order (modulated elements: exactly one; gain: one; sum/product: any).
    std::vector<ElementId> inputs;
    // Non-numeric settings: sensor "of"/"quantity", sum "signs", chirp "mode".
    QMap<QString, QString> settings;
    // Piecewise-linear table: (time, value) pairs, times increasing.
    std::vector<std::pair<double, double>> table;
    // Free text for whoever reads the model (a source, an assumption); no effect on the equations.
    QString notes;

    bool operator==(const Element&) const = default;

    // The expression of a parameter, or the kind's default if the element does not set it.
    QString parameterExpression(const QString& parameterName) const;

    // The output port each signal input reads when its source is a submodel instance, aligned
    // with `inputs`: the settings "input1", "input2", ... ("" = the instance's only output).
    std::vector<QString> inputSourcePorts() const;
    // Sets the inputs and their source ports together, so that removing or adding an input
    // keeps every "inputK" setting on the input it names.
    void setInputs(std::vector<ElementId> sources, const std::vector<QString>& sourcePorts);
};

// The settings key naming the instance output that signal input k (0-based) reads.
QString inputSourcePortKey(std::size_t k);

} // namespace paynter
