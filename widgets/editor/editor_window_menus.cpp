// The window's File, View and Help menus and what they do: new, open, recent files
// (QSettings), revert, save, export of the diagram, zoom, the docks, About; the Edit menu's
// Align submenu and Make submodel action; the canvas's context menu.
#include "core/io/library.h"
#include "core/io/project_file.h"
#include "core/io/project_format.h"
#include "core/model/embed_component.h"
#include "widgets/editor/editor_window.h"
#include "widgets/editor/messages_pane.h"
#include "widgets/editor/placement.h"

#include "core/experiment/compiled_model.h"
#include "widgets/editor/element_commands.h"
#include "widgets/editor/element_item.h"
#include "widgets/editor/equation_view.h"
#include "widgets/editor/experiments_panel.h"
#include "widgets/editor/graph_scene.h"
#include "widgets/editor/graph_view.h"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPdfWriter>
#include <QPlainTextEdit>
#include <QSettings>
#include <QStatusBar>
#include <QSvgGenerator>
#include <QTableView>

#include <algorithm>

namespace paynter::widgets {

void raiseDockOf(QWidget* widget)
{
    for (QWidget* w = widget; w; w = w->parentWidget())
        if (auto* dock = qobject_cast<QDockWidget*>(w)) {
            dock->raise();
            return;
        }
}

namespace {

    constexpr int kMaxRecentFiles = 8;
    const QString kRecentKey = QStringLiteral("recentFiles");
    constexpr char kSnapKey[] = "editor/snapToGrid";

    // File > New: nothing drawn yet, and a transient experiment so Run works once it is.
    Project blankProject()
    {
        Project project;
        project.name = QStringLiteral("untitled");
        Experiment transient;
        transient.name = QStringLiteral("transient");
        transient.description = QStringLiteral("1 s from rest");
        transient.stop = 1.0;
        transient.outputInterval = 1e-3;
        project.experiments.push_back(transient);
        return project;
    }

} // namespace

void EditorWindow::buildFileMenu(QMenu* file)
{
    QAction* create = file->addAction(tr("&New"), QKeySequence::New, this, [this] { newProject(); });
    create->setObjectName(QStringLiteral("new"));
    QMenu* fromLibrary = file->addMenu(tr("New from &library component"));
    fromLibrary->setObjectName(QStringLiteral("newFromLibraryMenu"));
    connect(fromLibrary, &QMenu::aboutToShow, this, [this, fromLibrary] {
        fromLibrary->clear();
        const QString directory = m_document && !m_document->filePath().isEmpty()
            ? QFileInfo(m_document->filePath()).absolutePath()
            : QString();
        QStringList seen;
        for (const QString& folder : io::librarySearchPath(directory))
            for (const QFileInfo& file :
                QDir(folder).entryInfoList({ QStringLiteral("*.bgproj") }, QDir::Files, QDir::Name))
                if (!seen.contains(file.completeBaseName())) { // the first on the path is the one used
                    seen << file.completeBaseName();
                    QAction* action = fromLibrary->addAction(file.completeBaseName(), this,
                        [this, path = file.absoluteFilePath()] { newFromComponent(path); });
                    action->setToolTip(file.absoluteFilePath());
                }
        if (seen.isEmpty())
            fromLibrary->addAction(tr("(no components found)"))->setEnabled(false);
    });
    file->addAction(tr("&Open..."), QKeySequence::Open, this, [this] {
        const QString path = m_chooseOpen(tr("Open project"), tr("Bond graph projects (*.bgproj)"), {});
        if (!path.isEmpty())
            openProject(path);
    });
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    connect(m_recentMenu, &QMenu::aboutToShow, this, [this] {
        m_recentMenu->clear();
        for (const QString& path : recentFiles())
            m_recentMenu->addAction(path, this, [this, path] { openProject(path); });
        if (m_recentMenu->isEmpty())
            m_recentMenu->addAction(tr("(none)"))->setEnabled(false);
    });
    file->addAction(tr("Re&vert"), this, [this] { revertProject(); })
        ->setObjectName(QStringLiteral("revert"));
    file->addSeparator();
    QAction* import = file->addAction(tr("&Import BondGraphTools model..."), this, [this] {
        const QString path
            = m_chooseOpen(tr("Import a BondGraphTools model"), tr("BondGraphTools models (*.bg)"), {});
        if (!path.isEmpty())
            importBondGraphTools(path);
    });
    import->setObjectName(QStringLiteral("import"));
    file->addAction(tr("&Save"), QKeySequence::Save, this, [this] {
        if (!m_document)
            return;
        if (m_document->filePath().isEmpty()) // new or imported: not saved anywhere yet
            saveAs();
        else
            saveProject(m_document->filePath());
    });
    file->addAction(tr("Save &As..."), QKeySequence::SaveAs, this, &EditorWindow::saveAs);
    file->addAction(tr("&Export diagram..."), this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Export diagram"), {}, tr("SVG (*.svg);;PNG (*.png);;PDF (*.pdf)"));
        if (!path.isEmpty())
            exportDiagram(path);
    });
    QAction* exportReport = file->addAction(tr("Export &report of the last run..."), this, [this] {
        const QString path = m_chooseSave(tr("Export report"), tr("HTML reports (*.html)"), {});
        if (!path.isEmpty())
            writeReport(path);
    });
    exportReport->setObjectName(QStringLiteral("report"));
    file->addSeparator();
    file->addAction(tr("Import &parameters from CSV..."), this, &EditorWindow::chooseParameterImport);
    file->addAction(tr("Export para&meters to CSV..."), this, &EditorWindow::chooseParameterExport);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

void EditorWindow::buildViewAndHelpMenus()
{
    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Fit to window"), Qt::CTRL | Qt::Key_0, this, [this] { m_view->fitGraph(); });
    view->addAction(tr("&Actual size (100 %)"), Qt::CTRL | Qt::Key_1, this, [this] { m_view->setZoom(1.0); });
    view->addAction(
        tr("Zoom &in"), QKeySequence::ZoomIn, this, [this] { m_view->setZoom(m_view->zoom() * 1.25); });
    view->addAction(
        tr("Zoom &out"), QKeySequence::ZoomOut, this, [this] { m_view->setZoom(m_view->zoom() / 1.25); });
    view->addSeparator();
    QAction* snap = view->addAction(tr("&Snap to grid"));
    snap->setObjectName(QStringLiteral("snapToGrid"));
    snap->setCheckable(true);
    snap->setChecked(snapsToGrid());
    snap->setToolTip(tr("A moved element ends on the %1-unit grid").arg(kGrid));
    connect(snap, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue(QString::fromLatin1(kSnapKey), on);
        if (m_scene)
            m_scene->setSnapToGrid(on);
        for (const auto& level : m_levels)
            level->scene->setSnapToGrid(on);
    });
    view->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        view->addAction(dock->toggleViewAction());

    buildHelpMenu();
}

bool EditorWindow::snapsToGrid() const
{
    return QSettings().value(QString::fromLatin1(kSnapKey), true).toBool();
}

void EditorWindow::buildAlignMenu(QMenu* edit)
{
    QMenu* align = edit->addMenu(tr("&Align"));
    align->setToolTipsVisible(true);
    const std::pair<Alignment, QString> entries[] = { { Alignment::Left, tr("&Left edges") },
        { Alignment::HorizontalCentre, tr("&Centres, one above another") },
        { Alignment::Right, tr("&Right edges") }, { Alignment::Top, tr("&Top edges") },
        { Alignment::VerticalCentre, tr("&Middles, side by side") },
        { Alignment::Bottom, tr("&Bottom edges") } };
    const char* names[]
        = { "alignLeft", "alignCentre", "alignRight", "alignTop", "alignMiddle", "alignBottom" };
    for (std::size_t i = 0; i < std::size(entries); ++i) {
        const Alignment how = entries[i].first;
        QAction* action = align->addAction(entries[i].second, this, [this, how] {
            if (GraphScene* scene = shownScene())
                scene->alignSelection(how);
        });
        action->setObjectName(QString::fromLatin1(names[i]));
        action->setToolTip(tr("Lines the selection up with the element selected first"));
    }
}

void EditorWindow::buildSubmodelAction(QMenu* edit)
{
    m_makeSubmodelAction
        = edit->addAction(tr("Make &submodel from selection"), this, [this] { makeSubmodelFromSelection(); });
    m_makeSubmodelAction->setObjectName(QStringLiteral("makeSubmodel"));
    m_makeSubmodelAction->setShortcut(Qt::CTRL | Qt::Key_G);
    m_makeSubmodelAction->setToolTip(tr("Puts the selected elements into a new submodel; the bonds and "
                                        "signals across the border become its ports"));
    m_makeSubmodelAction->setEnabled(false); // nothing is selected yet
}

void EditorWindow::showCanvasMenu(ElementId element, QPoint screenPosition)
{
    if (!m_scene)
        return;
    const auto& selected = m_scene->selectedElements();
    if (std::find(selected.begin(), selected.end(), element) == selected.end()) {
        m_scene->clearSelection();
        if (ElementItem* item = m_scene->itemFor(element))
            item->setSelected(true);
    }
    auto* menu = new QMenu(this);
    menu->setObjectName(QStringLiteral("canvasMenu"));
    menu->setAttribute(Qt::WA_DeleteOnClose);
    for (const char* name : { "cut", "copy", "duplicate", "makeSubmodel" })
        if (QAction* action = findChild<QAction*>(QString::fromLatin1(name)))
            menu->addAction(action);
    QMenu* outputs = menu->addMenu(tr("Add &output"));
    outputs->setObjectName(QStringLiteral("addOutputMenu"));
    for (const QString& quantity :
        { QStringLiteral("state"), QStringLiteral("effort"), QStringLiteral("flow") })
        outputs->addAction(quantity, this, [this, quantity] { addOutputOfSelection(quantity); });
    const Element* e = m_document->project().graph.element(element);
    if (e && !e->settings.value(kLibrarySetting).isEmpty() && definitionDepth() == 0) {
        QAction* embed
            = menu->addAction(tr("&Embed %1 in the project").arg(e->settings.value(kLibrarySetting)), this,
                [this, element] { embedComponentOf(element); });
        embed->setObjectName(QStringLiteral("embedComponent"));
        embed->setToolTip(tr("A copy of the component becomes one of the project's own definitions, "
                             "edited in place; the library file is no longer read for this instance"));
    }
    menu->popup(screenPosition); // not exec(): the window goes on while it is open
}

bool EditorWindow::embedComponentOf(ElementId instance)
{
    const Element* e = m_document ? m_document->project().graph.element(instance) : nullptr;
    if (!e)
        return false;
    const QString directory
        = m_document->filePath().isEmpty() ? QString() : QFileInfo(m_document->filePath()).absolutePath();
    auto component = io::findLibraryComponent(e->settings.value(kLibrarySetting), directory);
    auto embedded = component ? embedLibraryComponent(m_document->project(), instance, component.value())
                              : Result<EmbeddedComponent>(component.errors());
    if (!embedded) {
        report(embedded.errors(), tr("Cannot embed the component of %1").arg(e->name));
        return false;
    }
    const QString definition = embedded->definition;
    const QString name = e->name;
    m_undoStack.push(new ReplaceProjectCommand(*m_document, std::move(embedded->project),
        tr("embed %1 of %2").arg(definition, name))); // the stack owns it
    statusBar()->showMessage(
        tr("%1 now uses the project's definition %2: double-click it to edit it").arg(name, definition));
    return true;
}

bool EditorWindow::newProject()
{
    if (!maySwitchAway())
        return false;
    m_messages->clear();
    adopt(std::make_unique<Document>(blankProject()));
    m_view->setZoom(1.0);
    statusBar()->showMessage(
        tr("New project: drag elements from the palette, then bonds from element to element"));
    return true;
}

bool EditorWindow::newFromComponent(const QString& componentPath)
{
    if (!maySwitchAway())
        return false;
    auto component = io::loadProjectFile(componentPath);
    if (!component) {
        report(component.errors(), tr("Cannot read the component %1").arg(componentPath));
        return false;
    }
    // A copy to build on, untitled: Save asks where, the library file stays as it is.
    Project project = std::move(component).value();
    if (project.experiments.empty())
        project.experiments = blankProject().experiments;
    m_messages->clear();
    adopt(std::make_unique<Document>(std::move(project)));
    m_view->fitGraph();
    statusBar()->showMessage(tr("New project from the component %1: Save As writes it where you choose")
                                 .arg(QFileInfo(componentPath).completeBaseName()));
    return true;
}

bool EditorWindow::revertProject()
{
    if (!m_document || m_document->filePath().isEmpty() || !m_document->isModified())
        return false;
    const auto answer = QMessageBox::question(this, tr("Revert"),
        tr("Discard every unsaved edit of %1?").arg(QFileInfo(m_document->filePath()).fileName()));
    if (answer != QMessageBox::Yes)
        return false;
    const QString path = m_document->filePath();
    m_document->setModified(false); // the user discarded the edits: no second question
    return openProject(path);
}

bool EditorWindow::exportDiagram(const QString& path)
{
    if (!m_scene)
        return false;
    m_scene->clearSelection();
    const QRectF source = m_scene->itemsBoundingRect().adjusted(-20, -20, 20, 20);
    const QString suffix = QFileInfo(path).suffix().toLower();
    bool ok = false;
    if (suffix == QLatin1String("svg")) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(source.size().toSize());
        svg.setViewBox(QRectF(QPointF(0, 0), source.size()));
        svg.setTitle(m_document->project().name);
        QPainter painter(&svg);
        m_scene->render(&painter, QRectF(QPointF(0, 0), source.size()), source);
        ok = painter.end();
    } else if (suffix == QLatin1String("pdf")) {
        QPdfWriter pdf(path);
        pdf.setPageSize(QPageSize(source.size() * 0.75, QPageSize::Point)); // 96 dpi pixels to points
        pdf.setPageMargins({});
        QPainter painter(&pdf);
        m_scene->render(&painter, {}, source);
        ok = painter.end();
    } else if (suffix == QLatin1String("png")) {
        QImage image((source.size() * 2).toSize(), QImage::Format_ARGB32);
        image.fill(Qt::white);
        QPainter painter(&image);
        m_scene->render(&painter, {}, source);
        painter.end();
        ok = image.save(path);
    } else {
        m_messages->appendPlainText(
            tr("Cannot export to '%1': the name must end in .svg, .png or .pdf").arg(path));
        return false;
    }
    if (!ok)
        m_messages->appendPlainText(tr("Cannot write %1").arg(path));
    else
        statusBar()->showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()));
    return ok;
}

QStringList EditorWindow::recentFiles() const
{
    return QSettings().value(kRecentKey).toStringList();
}

void EditorWindow::addRecentFile(const QString& path)
{
    QStringList files = recentFiles();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    QSettings().setValue(kRecentKey, files);
}

bool EditorWindow::selectDrawnElement(const QString& flattenedName)
{
    // "R1.e" is R1's; "pzt_I.h_slider_1.f" is inside the instance pzt_I, which the canvas shows.
    const QStringList parts = flattenedName.split(QLatin1Char('.'));
    for (qsizetype n = parts.size(); n >= 1; --n) {
        const Element* e = m_document->project().graph.elementByName(parts.mid(0, n).join(QLatin1Char('.')));
        ElementItem* item = e ? m_scene->itemFor(e->id) : nullptr;
        if (!item)
            continue;
        m_scene->clearSelection();
        item->setSelected(true);
        m_view->centerOn(item);
        return true;
    }
    return false;
}

void EditorWindow::showSubject(const Subject& subject)
{
    if (!m_document || !m_scene)
        return;
    bool shown = false;
    switch (subject.kind) {
    case Subject::Kind::None:
        return;
    case Subject::Kind::Element:
        shown = selectDrawnElement(subject.name);
        break;
    case Subject::Kind::Bond:
        for (const auto& [id, bond] : m_document->project().graph.bonds)
            if (bond.name == subject.name
                || (bond.name.isEmpty() && QString::number(id.value) == subject.name)) {
                m_scene->selectBond(id);
                shown = true;
            }
        break;
    case Subject::Kind::Parameter:
        shown = showParameter(subject.name);
        break;
    case Subject::Kind::Output:
        if (const OutputSpec* output = m_document->project().output(subject.name))
            shown = selectDrawnElement(output->quantity);
        break;
    case Subject::Kind::Experiment:
        if (m_document->project().experiment(subject.name)) {
            raiseDockOf(m_experimentsPanel);
            m_experimentsPanel->selectExperiment(subject.name);
            shown = true;
        }
        break;
    }
    if (!shown)
        statusBar()->showMessage(tr("%1 is not on this canvas").arg(subject.text()), 5000);
}

void EditorWindow::refreshEquations()
{
    if (!m_document)
        return;
    if (m_document->project().graph.elements.empty()) {
        showBuildInParameters(nullptr);
        m_equations->showMessage(tr("(no elements yet)"));
        return;
    }
    const QString directory
        = m_document->filePath().isEmpty() ? QString() : QFileInfo(m_document->filePath()).absolutePath();
    auto model = CompiledModel::build(m_document->project(), {}, {}, directory);
    showBuildInParameters(model ? &model.value() : nullptr); // the same build, for the table
    if (model)
        m_equations->showSystem(model->system);
    else
        m_equations->showMessage(tr("No equations yet:\n%1").arg(model.errorText()));
}

} // namespace paynter::widgets
