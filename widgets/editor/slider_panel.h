#pragma once
// The "Sliders" dock: one ParameterSlider per slider the project keeps in its ui section
// (widgets/editor/slider_settings), each for a parameter whose expression is a plain number
// (a global one, "t_h", an element's, "C1.C", or a submodel instance's override, "pzt_I.K_p",
// "Sub.R1.R": widgets/editor/slider_target). Adding, removing and editing the range
// of a slider are undoable edits of the ui section (SetUiCommand); releasing a drag (or a
// step by key) is one undoable edit of the parameter's expression. While the handle moves
// it asks for reruns with the parameter overridden (liveValue); Escape takes the drag back
// and asks for the rerun without the override (liveRestored).
#include "core/model/connection_plan.h"
#include "core/model/document.h"
#include "widgets/editor/slider_settings.h"

#include <QUndoStack>
#include <QWidget>

#include <optional>

class QLabel;
class QVBoxLayout;

namespace paynter::widgets {

class ParameterSlider;

class SliderPanel : public QWidget {
    Q_OBJECT

public:
    explicit SliderPanel(QWidget* parent = nullptr);

    void setDocument(Document* document, QUndoStack* undoStack); // nullptr: no project
    // Where an instance's definition is found (the scene resolves library components).
    void setDefinitions(DefinitionLookup definitions);
    // The plain number a parameter's expression is, and the unit it is in; nothing when it
    // is a formula or there is no such parameter (`why` says which).
    std::optional<double> numericValue(const QString& parameter, QString* why = nullptr) const;
    QString unitOf(const QString& parameter) const;
    // Every slider's parameter with the expression the document gives it now (an instance's
    // definition default included, which the project's own parameter lists do not show).
    QMap<QString, QString> documentExpressions() const;

    // Adds a slider for the parameter (+-50 % of its value), one undo step; false when it is
    // not a plain number or has a slider already.
    bool addSlider(const QString& parameter);
    bool hasSlider(const QString& parameter) const;
    ParameterSlider* sliderFor(const QString& parameter) const;
    int sliderCount() const;

Q_SIGNALS:
    void liveValue(const QString& parameter, const QString& valueText);
    void liveRestored(const QString& parameter);
    void sliderAdded(const QString& parameter); // so the dock shows itself
    // A release or step that cannot be written (the parameter went away since), and why.
    void commitRefused(const QString& parameter, const QString& why);

private:
    void rebuild(); // the rows, from the ui section
    void refreshValues(); // the values, from the parameters
    void setSliders(std::vector<SliderSetting> sliders, const QString& text);
    void commit(const QString& parameter, const QString& valueText);

    Document* m_document = nullptr;
    QUndoStack* m_undoStack = nullptr;
    DefinitionLookup m_definitions;
    QVBoxLayout* m_rows = nullptr;
    QLabel* m_hint = nullptr;
    std::vector<ParameterSlider*> m_sliders; // children, in the order of the ui section
    QMetaObject::Connection m_uiConnection, m_parametersConnection, m_elementsConnection;
};

} // namespace paynter::widgets
