#pragma once
// The editable project: the only way the editor changes a Project. Every setter is guarded:
// one that would change nothing, or that is refused, returns false and emits nothing; one
// that changes something emits a typed signal, then modelChanged() unless only a position
// changed, and marks the document modified.
//
// The Document keeps the project loadable: it refuses edits the file reader would reject
// (duplicate or invalid names, bonds to missing elements or ports, signal inputs from missing
// elements), so whatever it holds can be saved and opened again. Cross references by name
// (output quantities, sensor "of" settings, parameter expressions) are not rewritten on
// rename; the model checker reports the ones left dangling.
#include "core/io/project_format.h"
#include "core/model/project.h"
#include "core/util/result.h"

#include <QObject>
#include <QPointF>
#include <QString>

#include <memory>
#include <optional>
#include <vector>

namespace paynter {

enum class ElementChange { Name, Position, Parameters, Law, Inputs, Settings, Notes };

class Document : public QObject {
    Q_OBJECT

public:
    explicit Document(Project project = {}, QObject* parent = nullptr);

    // Opens a project file for editing (io::openProjectForEditing: an older format version is
    // backed up, then upgraded); the document remembers the path and starts unmodified, or
    // modified if the file was upgraded.
    static Result<std::unique_ptr<Document>> open(const QString& path);
    // A document holding the recovered autosave of the file at `path`: it belongs to that
    // file and starts modified, since its edits are not in the file yet.
    static std::unique_ptr<Document> recovered(Project project, const QString& path);
    // Saves atomically, as an edit of the text last opened or saved (io::writeProject with a
    // previous text), so that only the lines of what changed differ. On success the path and
    // the text are remembered and the document is unmodified; on failure nothing changes.
    Diagnostics save(const QString& path);
    // The file's text as last opened or saved, and the project it holds; nullptr for a new
    // document or one opened from an older format version. Autosaves are written against it.
    const io::ProjectText* savedText() const { return m_savedText ? &*m_savedText : nullptr; }

    const Project& project() const { return m_project; }
    // The path last opened or saved, "" for a new document.
    const QString& filePath() const { return m_filePath; }

    bool isModified() const { return m_modified; }
    void setModified(bool modified);

    // Elements. addElement assigns a fresh id if the element has none and returns it; it
    // returns an invalid id if the id is taken, the name is invalid or taken, or an input
    // does not exist. Ids are never reused within a document, except that an element may be
    // added back with the id it had (undo of a removal).
    ElementId addElement(Element element);
    // The ids addElement and addBond give out next (ids are never reused).
    ElementId nextElementId() const;
    BondId nextBondId() const;
    // Removes the element's bonds first (bondRemoved each), then drops it from other
    // elements' inputs (elementChanged ... Inputs each), then emits elementRemoved.
    bool removeElement(ElementId id);
    bool setElementName(ElementId id, const QString& name); // refuses duplicates and invalid names

    // Renames with every reference to the name (core/model/rename.h: outputs, expressions,
    // overrides, experiments, study settings) as one edit; refused with the reason, and then
    // nothing changes. Renaming back is the exact inverse (undo).
    Diagnostics renameElement(ElementId id, const QString& name);
    Diagnostics renameParameter(const QString& from, const QString& to);
    Diagnostics renameOutput(const QString& from, const QString& to);
    Diagnostics renamePort(const QString& definition, const QString& from, const QString& to);
    // Takes a whole new project as one edit (making a submodel from a selection, and its
    // undo): removed bonds and elements are signalled first, then added elements and bonds,
    // then changed ones and the tables. The caller vouches that it is loadable. False if it
    // equals the current project.
    bool replaceProject(Project project);
    bool setElementPosition(ElementId id, QPointF position); // refuses non-finite coordinates
    // An empty expression removes the entry, so the kind's default applies again.
    bool setElementParameter(ElementId id, const QString& name, const QString& expression);
    bool setElementLaw(ElementId id, const QString& law);
    bool setElementNotes(ElementId id, const QString& notes); // no effect on the equations
    // Refuses missing elements. `sourcePorts` names the output each input reads from a submodel
    // instance (Element::setInputs), "" or none for the instance's only one.
    bool setElementInputs(ElementId id, std::vector<ElementId> inputs, std::vector<QString> sourcePorts = {});
    // An empty value removes the setting.
    bool setElementSetting(ElementId id, const QString& key, const QString& value);

    // Bonds. addBond assigns a fresh id if the bond has none; it returns an invalid id if the
    // id is taken, an end names a missing element or a port its kind lacks, both ends are the
    // same element, or the name is invalid or taken. An empty port is filled in when the
    // element has only one.
    BondId addBond(Bond bond);
    bool removeBond(BondId id);
    bool setBondName(BondId id, const QString& name); // "" clears it
    bool reverseBond(BondId id); // swaps the ends, i.e. the assumed power direction

    // Global parameters. Names must be non-empty and unique. addParameter returns the new
    // index, or -1 if refused.
    bool setParameters(std::vector<params::Parameter> parameters);
    bool setParameter(int index, params::Parameter parameter);
    int addParameter(params::Parameter parameter);
    bool removeParameter(int index);

    // Output and experiment names must be non-empty and unique.
    bool setOutputs(std::vector<OutputSpec> outputs);
    bool setExperiments(std::vector<Experiment> experiments);

    // Free-form editor state stored with the project (view, zoom, ...). Not part of the model,
    // so it emits only uiChanged().
    bool setUi(const QJsonObject& ui);

Q_SIGNALS:
    void elementAdded(paynter::ElementId id);
    void elementRemoved(paynter::ElementId id);
    void elementChanged(paynter::ElementId id, paynter::ElementChange change);
    void bondAdded(paynter::BondId id);
    void bondRemoved(paynter::BondId id);
    void bondChanged(paynter::BondId id);
    void parametersChanged();
    void outputsChanged();
    void experimentsChanged();
    void uiChanged();
    void modifiedChanged(bool modified);
    // After any change that can affect the equations or their results: everything except
    // positions and ui state.
    void modelChanged();

private:
    Element* findElement(ElementId id);
    Bond* findBond(BondId id);
    bool nameIsFree(const QString& name, ElementId except) const;
    bool bondNameIsFree(const QString& name, BondId except) const;
    bool inputsExist(const std::vector<ElementId>& inputs) const;
    bool resolvePort(PortRef& end) const;
    void elementChangedInModel(ElementId id, ElementChange change);
    void changedModel();
    // Takes a renamed project, emitting the signals of what it changed.
    Diagnostics adoptRenamed(Result<Project> renamed);

    Project m_project;
    QString m_filePath;
    std::optional<io::ProjectText> m_savedText;
    bool m_modified = false;
    // High-water marks, so that an id freed by a removal is not handed out again.
    std::uint32_t m_nextElementId = 1;
    std::uint32_t m_nextBondId = 1;
};

} // namespace paynter
