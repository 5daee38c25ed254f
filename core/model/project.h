#pragma once
// Everything a .bgproj file holds, as one value: copyable, comparable, no signals. The
// simulation pipeline works on Projects; the editor edits one through a Document.
#include "core/model/experiment.h"
#include "core/model/graph.h"
#include "core/model/submodel.h"
#include "core/parameters/parameter_table.h"

#include <QJsonObject>

#include <vector>

namespace paynter {

struct Project {
    QString name;
    QString description;
    Graph graph;
    std::vector<params::Parameter> parameters;
    std::vector<OutputSpec> outputs;
    std::vector<Experiment> experiments;
    QJsonObject ui; // free for the GUI; kept as loaded
    // Submodels (core/model/submodel.h): the main graph's external ports, used when this
    // project is a library component, and local definitions that instances and
    // experiments (Experiment::model) name.
    std::vector<SubmodelPort> ports;
    std::vector<SubmodelDefinition> submodels;

    bool operator==(const Project&) const = default;

    const Experiment* experiment(const QString& experimentName) const;
    const OutputSpec* output(const QString& outputName) const;
    const SubmodelDefinition* submodel(const QString& definitionName) const;
};

} // namespace paynter
