#pragma once
// The part of the Element panel below the parameters: what else a user sets on the selected
// element. Its kind; a nonlinear law (C, I, R); the kind's settings (what a sensor measures and
// which quantity, a sum's signs, a chirp's sweep); the physical domain stated on a power
// element (on each side of a two-port); and free notes. Each change is one step on the undo
// stack of the graph shown (the project's, or an open definition's).
#include "core/model/document.h"

#include <QPointer>
#include <QUndoStack>
#include <QWidget>

class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPlainTextEdit;

namespace paynter::widgets {

enum class ElementText;

class ElementInspector : public QWidget {
    Q_OBJECT

public:
    explicit ElementInspector(QWidget* parent = nullptr);

    // Shows `id` of `document` (nothing for an invalid id or a null document); edits go on
    // `undoStack`. Read-only shows without editing (a library component's inside). Notes
    // being typed are kept first: switching the selection never loses them.
    void showElement(Document* document, QUndoStack* undoStack, ElementId id, bool readOnly);
    // The law or notes being typed, made an edit now (before a save, a close, another selection).
    void commitPendingEdits();
    // The port of the open definition that leads to the element shown ("" = none): shown for
    // renaming, which the window does on the project (the instances' bonds name the port).
    void showPort(const QString& port);

Q_SIGNALS:
    void portRenameRequested(const QString& from, const QString& to);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void refresh(); // every field from the document
    void commit(ElementText property, const QString& text, const QString& settingKey = {});
    void commitLaw();
    void checkLaw(); // the law's problem, if the equation builder has one, under the field
    QComboBox* domainBox(const QString& objectName, const QString& key);
    const Element* element() const;

    QPointer<Document> m_document;
    QPointer<QUndoStack> m_undoStack;
    ElementId m_element;
    bool m_readOnly = false;
    QMetaObject::Connection m_changed;

    QFormLayout* m_form = nullptr;
    QLabel* m_kind = nullptr;
    QLineEdit* m_law = nullptr;
    QLabel* m_lawProblem = nullptr;
    QComboBox* m_sensorOf = nullptr;
    QComboBox* m_sensorQuantity = nullptr;
    QLineEdit* m_signs = nullptr;
    QComboBox* m_chirpMode = nullptr;
    QComboBox* m_domain = nullptr;
    QComboBox* m_domain1 = nullptr;
    QComboBox* m_domain2 = nullptr;
    QPlainTextEdit* m_notes = nullptr;
    QLineEdit* m_port = nullptr;
    QString m_portName;
};

} // namespace paynter::widgets
