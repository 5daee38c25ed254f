#pragma once
// The text of a BondGraphTools model file (.bg, file format version 0.1), read with yaml-cpp
// into plain lines with their line numbers; what they mean is core/io/bgt_import's job.
//
//   version: 0.1
//   root: NAME                 the model's name; its definition is models["/"] (else models[NAME])
//   models:
//     KEY:
//       components: [ "NAME TEMPLATE [VALUE | PARAM=VALUE]...", ... ]
//       netlist:    [ "TAIL HEAD", ... ]          each COMPONENT or COMPONENT.PORT
//       ports:      [ "SS_COMPONENT LABEL", ... ] a compound model's external ports
#include "core/util/result.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <utility>
#include <vector>

namespace paynter::io::bgt {

struct ComponentLine {
    int line = 0;
    QString name;
    QString templateName; // "base/C" or the key of a compound model
    QStringList positional; // values in the template's parameter order
    std::vector<std::pair<QString, QString>> named; // PARAM=VALUE, in file order
};

struct PortEnd {
    QString component;
    QString port; // "" when the line names no port
};

struct BondLine {
    int line = 0;
    PortEnd tail;
    PortEnd head;
};

struct PortLine {
    int line = 0;
    QString component;
    QString label;
};

struct Model {
    QString key;
    int line = 0;
    std::vector<ComponentLine> components;
    std::vector<BondLine> netlist;
    std::vector<PortLine> ports;
};

struct File {
    QString rootName;
    QString rootKey; // "/" or rootName
    std::vector<Model> models;

    const Model* model(const QString& key) const;
};

// "NAME.bg:LINE", the location every message of the import carries.
QString lineLocation(const QString& sourceName, int line);

// Parses the YAML and the lines. Errors: malformed YAML (with its line), a version other
// than 0.1, a missing root model, a line that does not split as above.
Result<File> parseFile(const QByteArray& text, const QString& sourceName);

} // namespace paynter::io::bgt
