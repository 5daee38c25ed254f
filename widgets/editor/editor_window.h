#pragma once
// Paynter's main window: the bond graph of the open project, its parameter table, the
// experiments with a Run button and the result's standard plot (the same plot as
// `paynter-cli run --plot`), and the messages of loading, checking and running, each naming
// its element or parameter. Edits go through the undo stack; closing or opening another
// project with unsaved edits asks first. Parameter sliders rerun the selected experiment
// live as they move (editor_window_sliders.cpp).
#include "core/experiment/transient.h"
#include "core/io/autosave.h"
#include "core/kinds/run_experiment.h"
#include "core/model/document.h"
#include "widgets/editor/element_item.h"

#include <QMainWindow>
#include <QUndoStack>

#include <functional>
#include <memory>
#include <optional>

class QComboBox;
class QDockWidget;
class QElapsedTimer;
class QMenu;
class QLineEdit;
class QCustomPlot;
class QPlainTextEdit;
class QTableView;
class QTimer;

namespace paynter::widgets {

class ElementInspector;
class EquationView;
class ElementParameterModel;
class ExperimentRunner;
class LiveRerun;
class MessagesPane;
class SliderPanel;
class GraphScene;
class GraphView;
class Palette;
class OutputTableModel;
class ParameterFilterModel;
class ParameterTableModel;
class ExperimentsPanel;
class PowerFlowPanel;
class RunPanel;

// Raises the dock that holds `widget` (a tab behind another comes to the front).
void raiseDockOf(QWidget* widget);

class EditorWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit EditorWindow(QWidget* parent = nullptr);
    ~EditorWindow() override;

    // A blank project with one transient experiment (File > New).
    bool newProject();
    bool newFromComponent(const QString& componentPath); // an untitled copy of a library component
    // Opens a project; on failure the messages say why and the current project stays.
    bool openProject(const QString& path);
    bool revertProject(); // back to the file as saved (asks first when there are edits)
    // The canvas as SVG, PNG or PDF (by the file's suffix); false with a message on failure.
    bool exportDiagram(const QString& path);
    QStringList recentFiles() const;
    bool saveProject(const QString& path);
    // File > Import: a BondGraphTools model (.bg, core/io/bgt_import) as a new, unsaved
    // project; on failure the messages name the file and line and the current project stays.
    bool importBondGraphTools(const QString& path);
    // File > Export report: the last run as one HTML file (widgets/report/html_report).
    bool writeReport(const QString& path);
    // The Parameters dock's Export and Import (and the File menu's): the global parameters as
    // CSV (core/io/parameter_csv.h). An import merges the file into the table (a name already
    // there is replaced, new names are appended) as one undo step; a file with errors changes
    // nothing, and the Messages list each error with its row and column.
    bool exportParameters(const QString& path);
    bool importParameters(const QString& path);
    // Selects a global parameter's row (the filter is cleared if it hides it); false if none.
    bool showParameter(const QString& name);
    // Runs the experiment selected in the tool bar (or `name`); the result arrives with runFinished().
    bool runExperiment(const QString& name = {});
    // Runs every experiment of the project, one after the other (Stop ends the series).
    bool runAllExperiments();

    // Drawing on the graph shown (the project's, or a local definition opened from an
    // instance), each one undoable step (the canvas does the same from the mouse and keys).
    // addElement names the element after its kind ("C1"), places it at the free spot nearest
    // `position` and selects it (in the project's graph when a library component is shown);
    // bondSelected joins the first two selected elements, power from the first;
    // deleteSelection removes the selected elements and bonds.
    ElementId addElement(const QString& typeName, QPointF position);
    bool bondSelected();
    bool deleteSelection();
    // Edit > Make submodel from selection (editor_window_submodel.cpp): the selected elements
    // of the main graph become a new local definition, named by the user (the prompt offers
    // "Submodel<n>"), and one instance of it (core/model/extract_submodel.h), one undo step;
    // the instance ends up selected. False, with the reason in the Messages pane, when it is
    // refused; false and nothing said when the prompt is cancelled.
    bool makeSubmodelFromSelection();
    // The name asked for a new submodel definition (a test answers it): given the suggested
    // name, the chosen one, or "" for cancel.
    using NamePrompt = std::function<QString(const QString& suggested)>;
    void setSubmodelNamePrompt(NamePrompt prompt) { m_askSubmodelName = std::move(prompt); }

    // Submodels (editor_window_definitions.cpp): the definition of an instance of the graph
    // shown on the canvas (double-click), with its causal strokes and a breadcrumb above it
    // back up; false with a message when the definition is not found. A local definition of
    // the project is edited in place (every instance of it changes; one undo step per
    // gesture); a library component's is read-only.
    bool openInstance(ElementId id);
    void showLevel(int depth); // 0 = the project's own graph
    int definitionDepth() const { return static_cast<int>(m_levels.size()); }
    GraphScene* shownScene() const; // the scene on the canvas (the project's, or a definition's)
    const Document* shownDocument() const; // the document of shownScene()

    // Crash safety: every interval (30 s by default) unsaved edits go to a side file next to
    // the project (io/autosave); opening a project whose side file is newer asks the prompt
    // whether to recover it (the default asks the user; declining discards the side file).
    using RecoveryPrompt = std::function<bool(const io::RecoverableFile&)>;
    void setRecoveryPrompt(RecoveryPrompt prompt) { m_recoveryPrompt = std::move(prompt); }
    void setAutosaveInterval(int milliseconds);

    // The file dialogs of File > Open, Import and Save As (a test answers them): the path
    // chosen for (caption, file filter, starting path), or "" for cancel.
    using FileChooser
        = std::function<QString(const QString& caption, const QString& filter, const QString& start)>;
    void setOpenFileChooser(FileChooser chooser) { m_chooseOpen = std::move(chooser); }
    void setSaveFileChooser(FileChooser chooser) { m_chooseSave = std::move(chooser); }
    // Help > About: the program and project file format versions.
    static QString aboutText();
    bool autosaveNow(); // false when there is nothing to save or it failed (the messages say why)
    // Whether the document differs from its file: the undo stack's clean state, the one source
    // of truth (a recovered or upgraded document starts modified). Whenever the stack comes
    // back to clean, by a save or by undoing to the saved state, the autosave is removed.
    bool isModified() const;

    Document* document() const { return m_document.get(); }
    QUndoStack& undoStack() { return m_undoStack; }
    GraphScene* scene() const { return m_scene.get(); }
    ParameterTableModel* parameterModel() const { return m_parameters.get(); }
    ElementParameterModel* elementParameterModel() const { return m_elementParameters.get(); }
    QCustomPlot* plot() const { return m_plot; }
    GraphView* view() const { return m_view; }
    Palette* palette() const { return m_palette; }
    EquationView* equations() const { return m_equations; }
    // Adds an output of the selected element ("effort", "flow", "state"); one undo step.
    bool addOutputOfSelection(const QString& quantity);
    RunPanel* runPanel() const { return m_runPanel; }
    PowerFlowPanel* powerFlowPanel() const { return m_powerFlow; }
    ExperimentsPanel* experimentsPanel() const { return m_experimentsPanel; }
    SliderPanel* sliderPanel() const { return m_sliders; }
    LiveRerun* liveRerun() const { return m_liveRerun; }
    const std::optional<ExperimentResult>& lastResult() const { return m_lastResult; }
    QString messages() const;

Q_SIGNALS:
    void runFinished(bool ok);
    void livePlotUpdated(int rows); // the plot shows the rows (a study: points) a run has so far
    // A slider's rerun is plotted, `milliseconds` after the value change that asked for it.
    void sliderReplotted(double milliseconds);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    // The constructor's steps (editor_window_docks.cpp): each builds a part of the window.
    void installDefaultPrompts(); // the dialogs a user answers (recover, open, save, name)
    QDockWidget* addDock(
        const QString& title, const QString& objectName, QWidget* content, Qt::DockWidgetArea area);
    void buildCanvasAndRunPanel(); // the central splitter: breadcrumb and canvas over the run panel
    // The Parameters dock (editor_window_parameters.cpp): the table through its filter, with
    // Add, Remove, Import and Export above it.
    QDockWidget* buildParametersDock();
    void showParameterModel(); // the table of the document shown
    // The Parameters dock follows the level: a local definition's own parameters while it is open.
    struct DefinitionLevel;
    DefinitionLevel* editedLevel() const; // the open local definition, if one is shown
    ParameterTableModel* shownParameters() const;
    Document* parameterDocument() const;
    QUndoStack& parameterStack();
    void followLevelInParameters();
    // What a build of the main graph found for the table (its dimension problems, the values
    // of the instances' parameters); nullptr when it does not build.
    void showBuildInParameters(const CompiledModel* model);
    void removeOverrideOfCurrentRow(); // the context menu's Remove override; one step
    int currentParameterRow() const; // the clicked row, in the document's table; -1 for none
    void addParameter(); // "p<n>" = 0 at the end, its name opened for typing; one step
    void removeSelectedParameter(); // one step
    void chooseParameterImport(); // asks for the file (m_chooseOpen), then importParameters
    void chooseParameterExport(); // asks for the file (m_chooseSave), then exportParameters
    QString parameterCsvStart() const; // where the CSV file dialogs start
    QDockWidget* buildElementDock(); // name, parameters and "Add output" of the selection
    void renameFromElementPanel(); // the name field's edit: a bond or element rename, one step
    // Of the graph shown (a local definition's: with every path to it in the project); refusals reported.
    bool renameElementTo(ElementId id, const QString& name);
    bool renameDefinitionElementTo(ElementId id, const QString& name);
    void renamePortOfShownDefinition(const QString& from, const QString& to); // one undo step, or why not
    // The instance's library component copied into the project's definitions (one undo step).
    bool embedComponentOf(ElementId instance);
    void editLabel(ElementId id, ElementItem::LabelLine line); // a line edit over the label on the canvas
    QDockWidget* buildPaletteDock();
    QDockWidget* buildEquationsDock();
    void buildHistoryDock();
    void buildPowerFlowDock(QDockWidget* besides); // with the sliders, tabbed with `besides`
    void buildExperimentsDock(QDockWidget* besides);
    void buildOutputsDock(QDockWidget* besides); // the outputs table, with Remove
    QDockWidget* buildMessagesDock(QDockWidget* besides);
    void buildActions();
    void buildFileMenu(QMenu* file);
    void buildClipboardActions(QMenu* edit); // cut, copy, paste, duplicate
    void buildAlignMenu(QMenu* edit);
    void buildSubmodelAction(QMenu* edit);
    // The canvas's context menu on a right click at an element (selected first if it was
    // not): the Edit menu's actions on the selection.
    void showCanvasMenu(ElementId element, QPoint screenPosition);
    // A message double-clicked in the Messages dock: selects its element or bond on the canvas,
    // its parameter's row, or its experiment (whose form marks the setting).
    void showSubject(const Subject& subject);
    // Selects and centres the drawn element a flattened name ("R1.e", "pzt.C_p") belongs to.
    bool selectDrawnElement(const QString& flattenedName);
    bool snapsToGrid() const; // the user's choice (QSettings), on by default
    void showSelection(); // scrolls the canvas to the selected elements (a paste)
    void buildViewAndHelpMenus();
    void addRecentFile(const QString& path);
    void refreshEquations();
    void closeDocument();
    void buildInsertMenu();
    void buildHelpMenu();
    bool saveAs(); // false when cancelled or failed
    // Shows a document that replaced the previous one (opened or imported).
    void adopt(std::unique_ptr<Document> document);
    // A main graph whose elements all sit at one place is laid out, as one undoable edit.
    void layOutIfUnplaced();
    void showSelectedElement();
    void showDocument();
    void showResult(const QString& experiment, const Result<ExperimentResult>& result);
    void showLiveRows(); // while a run goes
    void report(const Diagnostics& diagnostics, const QString& heading);
    bool maySwitchAway(); // saves or discards unsaved edits as the user says; false = cancel
    io::AutosaveSlot autosaveSlot() const;
    // The document for `path`: its newer autosave if the prompt accepts it, else the file.
    Result<std::unique_ptr<Document>> openOrRecover(const QString& path);
    void updateTitle();
    QString documentName() const; // the file name, or the project's name before its first save
    void cleanStateChanged(bool clean);

    // A submodel definition opened from an instance: its own document and scene. A local
    // definition of the project is edited there: each gesture on its canvas lands on the
    // level's own stack, and is then made one step of the window's stack that replaces the
    // definition in the project (EditDefinitionCommand); the level's document follows the
    // project back (undo). A library component's definition is read-only.
    struct DefinitionLevel {
        QString title; // "pzt_I : pzt-actuator"
        QString definition; // the local definition edited here; "" = read-only
        std::unique_ptr<Document> document;
        std::unique_ptr<QUndoStack> gestures; // the canvas's commands on `document`, never undone
        std::unique_ptr<ElementParameterModel> elementParameters; // of the element selected there
        std::unique_ptr<ParameterTableModel> parameters; // a local definition's own, made when shown
        std::unique_ptr<GraphScene> scene;
        ~DefinitionLevel();
    };
    void updateBreadcrumb();
    void showElementPanelOfLevel(); // the Element panel follows the level shown
    // The level's document changed by a gesture: the project's definition takes it, one undo step.
    void commitDefinitionEdit(DefinitionLevel& level);
    // The project changed: each open local definition shows the project's version of it (an undo
    // of an edit inside it), and a level whose definition is gone is closed.
    void followDefinitions();

    // Parameter sliders (editor_window_sliders.cpp): the dock, tabbed with `besides`.
    void buildSliders(QDockWidget* besides);
    void rerunWith(const QMap<QString, QString>& overrides);
    void showRerunProgress(); // a slow rerun's rows or points so far
    void showRerun(const QString& experiment, const QMap<QString, QString>& overrides,
        const std::shared_ptr<const Result<ExperimentResult>>& result,
        const std::shared_ptr<const Result<ExperimentResult>>& baseline, const QElapsedTimer& sinceRequest);

    std::unique_ptr<Document> m_document;
    QUndoStack m_undoStack;
    std::vector<std::unique_ptr<DefinitionLevel>> m_levels; // the open definitions, outermost first
    QWidget* m_breadcrumb = nullptr;
    std::unique_ptr<GraphScene> m_scene;
    std::unique_ptr<ParameterTableModel> m_parameters;
    std::unique_ptr<OutputTableModel> m_outputs;
    std::unique_ptr<ElementParameterModel> m_elementParameters;
    std::optional<ExperimentResult> m_lastResult;
    ExperimentRunner* m_runner = nullptr; // child QObject
    QTimer* m_liveTimer = nullptr; // child QObject
    QTimer* m_autosaveTimer = nullptr; // child QObject
    RecoveryPrompt m_recoveryPrompt;
    FileChooser m_chooseOpen;
    FileChooser m_chooseSave;
    NamePrompt m_askSubmodelName;
    QMetaObject::Connection m_cleanConnection; // the stack's cleanChanged while a document is shown
    std::size_t m_liveRowsShown = 0;
    GraphView* m_view = nullptr;
    QTableView* m_table = nullptr; // the parameter table, showing m_parameterFilter
    ParameterFilterModel* m_parameterFilter = nullptr; // child QObject
    QLineEdit* m_parameterFilterField = nullptr;
    QTableView* m_outputTable = nullptr;
    QTableView* m_elementTable = nullptr;
    QLineEdit* m_elementName = nullptr;
    ElementInspector* m_inspector = nullptr; // law, settings, domain, notes of the selection
    QCustomPlot* m_plot = nullptr; // the run panel's
    RunPanel* m_runPanel = nullptr;
    PowerFlowPanel* m_powerFlow = nullptr; // in its dock
    ExperimentsPanel* m_experimentsPanel = nullptr; // in its dock
    SliderPanel* m_sliders = nullptr; // in its dock
    LiveRerun* m_liveRerun = nullptr; // child QObject
    QTimer* m_rerunTimer = nullptr; // child QObject: polls a slow rerun
    QString m_rerunExperiment; // of the newest rerun asked for
    QMap<QString, QString> m_rerunOverrides;
    bool m_rerunProgressShown = false; // the run panel follows the newest rerun's live result
    QStringList m_runAllQueue; // experiments Run all has still to start
    QComboBox* m_experiments = nullptr;
    MessagesPane* m_messages = nullptr;
    EquationView* m_equations = nullptr;
    QTimer* m_equationsTimer = nullptr; // child QObject
    Palette* m_palette = nullptr;
    QComboBox* m_outputQuantity = nullptr;
    QMenu* m_recentMenu = nullptr;
    QAction* m_makeSubmodelAction = nullptr; // enabled while elements are selected
    QAction* m_runAction = nullptr;
    QAction* m_cancelAction = nullptr;
};

} // namespace paynter::widgets
