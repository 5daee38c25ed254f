#pragma once
// The project's experiments in the window: a list showing each with its kind; New (a menu
// of the kinds from the table core/kinds/experiment_kinds), Duplicate, Delete, Up and Down; a
// name is edited in place (F2 or a double-click). Below the list a form edits the selected
// experiment's settings: the ones every kind has (description, time span, output interval,
// solver, outputs, model) as typed fields validated as you type (a field that does not read
// turns red and is not applied), then the kind's own settings in a form built from the
// kind's description (SettingsForm), then what a run would refuse (checkExperiment) with its
// fields marked, and the same settings as JSON for hand editing (applied with Apply). Every
// change is one SetExperimentsCommand on the window's undo stack, so it is undoable and saved
// with the project.
#include "core/model/experiment.h"

#include <QWidget>

#include <functional>
#include <vector>

class QComboBox;
class QHBoxLayout;
class QLabel;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QPushButton;
class QToolButton;
class QUndoStack;

namespace paynter {
class Document;
}

namespace paynter::widgets {

class SettingsForm;

class ExperimentsPanel : public QWidget {
    Q_OBJECT

public:
    explicit ExperimentsPanel(QWidget* parent = nullptr);

    // The document to edit through `undoStack`; nullptr detaches.
    void setDocument(Document* document, QUndoStack* undoStack);

    // The experiment kinds New offers, in menu order.
    static QStringList kinds();

    QString currentExperiment() const;
    void selectExperiment(const QString& name);

    QListWidget* list() const { return m_list; }

Q_SIGNALS:
    void currentExperimentChanged(const QString& name);

private:
    // The constructor's steps.
    QHBoxLayout* buildToolButtons(); // New (with its menu of kinds), Duplicate, Delete, Up, Down
    QWidget* buildForm(); // the selected experiment's fields and its kind's settings, scrolling
    void connectListAndButtons();
    void connectFormEdits(); // each field's edit becomes one undoable step

    void rebuildList();
    void showForm();
    void push(std::vector<Experiment> after, const QString& text);
    void edit(const QString& text, const std::function<void(Experiment&)>& change);
    void create(const QString& kind);
    void duplicate();
    void remove();
    void moveCurrent(int by);
    void renamed(const QString& oldName, const QString& newName);
    void commitNumber(QLineEdit* field, double Experiment::*member, const QString& what);
    void showProblems(const Experiment& experiment);
    void checkAnalysis();
    void applyAnalysis();
    const Experiment* current() const;

    Document* m_document = nullptr;
    QUndoStack* m_undoStack = nullptr;
    QString m_current;
    bool m_filling = false; // the form is being filled from the document: no edits

    QListWidget* m_list = nullptr;
    QToolButton* m_new = nullptr;
    QToolButton* m_duplicate = nullptr;
    QToolButton* m_delete = nullptr;
    QToolButton* m_up = nullptr;
    QToolButton* m_down = nullptr;
    QWidget* m_form = nullptr;
    QLabel* m_kind = nullptr;
    QLineEdit* m_description = nullptr;
    QLineEdit* m_start = nullptr;
    QLineEdit* m_stop = nullptr;
    QLineEdit* m_interval = nullptr;
    QComboBox* m_method = nullptr;
    QLineEdit* m_relTol = nullptr;
    QLineEdit* m_absTol = nullptr;
    QLineEdit* m_outputs = nullptr;
    QLineEdit* m_model = nullptr;
    SettingsForm* m_settings = nullptr;
    QLabel* m_settingsTitle = nullptr;
    QLabel* m_problems = nullptr; // what a run would refuse (checkExperiment), as you edit
    QPlainTextEdit* m_analysis = nullptr;
    QLabel* m_analysisStatus = nullptr;
    QPushButton* m_apply = nullptr;
};

} // namespace paynter::widgets
