#include "widgets/editor/graph_scene.h"

#include "core/io/library.h"
#include "core/io/project_format.h"
#include "core/model/flatten.h"
#include "core/model/fragment.h"
#include "core/model/validation.h"
#include "widgets/editor/connection_layer.h"
#include "widgets/editor/edit_commands.h"
#include "widgets/editor/element_item.h"
#include "widgets/editor/placement.h"

#include <QApplication>
#include <QFileInfo>
#include <QGraphicsLineItem>
#include <QGraphicsSceneDragDropEvent>
#include <QGraphicsSceneHelpEvent>
#include <QGraphicsSceneMouseEvent>
#include <QKeyEvent>
#include <QLineF>
#include <QMimeData>
#include <QToolTip>

#include <algorithm>

namespace paynter::widgets {

namespace {

    constexpr QLatin1String kLibraryPrefix("library:");

    // "pzt-actuator" -> "pzt_actuator": an element name from a file name.
    QString nameFromFile(const QString& file)
    {
        QString name;
        for (const QChar c : file)
            name += c.isLetterOrNumber() ? c : QChar(u'_');
        return name.isEmpty() || !name.front().isLetter() ? QStringLiteral("m") + name : name;
    }

    // The drawn element a flattened element belongs to: itself, or the instance it came from ("pzt.Kp" ->
    // "pzt").
    const Element* drawnElement(const Graph& drawn, const QString& flatName)
    {
        if (const Element* e = drawn.elementByName(flatName))
            return e;
        const qsizetype dot = flatName.indexOf(u'.');
        return dot > 0 ? drawn.elementByName(flatName.left(dot)) : nullptr;
    }

} // namespace

GraphScene::GraphScene(Document& document, QUndoStack& undoStack, QObject* parent)
    : QGraphicsScene(parent)
    , m_document(document)
    , m_undoStack(undoStack)
{
    for (const auto& [id, element] : m_document.project().graph.elements)
        addElementItem(id);
    m_connections = new ConnectionLayer(
        m_document, [this](ElementId id) { return itemFor(id); }, [this]() { return causalityOrNull(); },
        definitions()); // the scene owns it
    addItem(m_connections);
    refreshConnections();
    // A canvas larger than any drawing, so the view does not re-centre as elements are added.
    setSceneRect(itemsBoundingRect().united(QRectF(-3000, -2000, 6000, 4000)));
    m_typedTimer.setSingleShot(true);
    m_typedTimer.setInterval(800);
    connect(&m_typedTimer, &QTimer::timeout, this, [this] {
        // The typed text is a kind only as typed in full ("s" could become step, sine, sum...).
        for (const QString& type : allTypeNames())
            if (type.compare(m_typed, Qt::CaseInsensitive) == 0 && type != QStringLiteral("submodel"))
                addElement(type, m_cursor);
        m_typed.clear();
    });

    // One item per element, added and removed one at a time (an undo of a large deletion
    // re-adds many); bonds are drawn by the connection layer and need no items.
    connect(&m_document, &Document::elementAdded, this, [this](ElementId id) {
        addElementItem(id);
        refreshConnections();
    });
    connect(&m_document, &Document::elementRemoved, this, [this](ElementId id) {
        const auto it = m_items.find(id);
        if (it == m_items.end())
            return;
        std::unique_ptr<ElementItem> item(it->second); // taken back from the scene
        if (m_target == item.get())
            m_target = nullptr;
        m_items.erase(it);
        m_dragStart.erase(id);
        removeItem(item.get());
        const bool readSignal
            = std::erase_if(m_selectedSignals, [id](const SignalRef& s) { return s.consumer == id; }) > 0;
        if (readSignal)
            m_connections->setSelectedSignals(m_selectedSignals);
        if (std::erase(m_selectionOrder, id) > 0 || readSignal)
            Q_EMIT elementSelectionChanged();
        refreshConnections();
    });
    connect(&m_document, &Document::elementChanged, this, [this](ElementId id, ElementChange change) {
        ElementItem* item = itemFor(id);
        const Element* element = m_document.project().graph.element(id);
        if (!item || !element)
            return;
        if (change == ElementChange::Position)
            item->setPos(element->position);
        else
            item->show(*element);
        if (change == ElementChange::Inputs && !m_selectedSignals.empty()) { // their indices may have moved
            m_selectedSignals.clear();
            m_connections->setSelectedSignals({});
            Q_EMIT elementSelectionChanged();
        }
        refreshConnections();
    });
    connect(&m_document, &Document::bondRemoved, this, [this](BondId id) {
        if (m_selectedBonds.erase(id) > 0) {
            m_connections->setSelectedBonds(m_selectedBonds);
            Q_EMIT elementSelectionChanged();
        }
    });
    // Causality is assigned again when it is next needed (the next paint), so a burst of
    // changes (an undo that puts back many bonds) costs one assignment.
    m_causalityTimer.setSingleShot(true);
    m_causalityTimer.setInterval(0);
    connect(&m_causalityTimer, &QTimer::timeout, this, [this] { causality(); });
    connect(&m_document, &Document::modelChanged, this, [this] {
        m_causalityStale = true;
        refreshConnections();
        m_causalityTimer.start();
    });
}

ElementItem* GraphScene::itemFor(ElementId id) const
{
    const auto it = m_items.find(id);
    return it == m_items.end() ? nullptr : it->second;
}

void GraphScene::refreshConnections()
{
    if (!m_connections)
        return;
    placeInstancePorts();
    m_connections->refresh();
}

void GraphScene::placeInstancePorts()
{
    const Graph& graph = m_document.project().graph;
    std::map<ElementId, std::map<QString, std::pair<QPointF, int>>> sums; // instance -> port -> partners
    auto partner = [&](ElementId instance, const QString& port, ElementId other) {
        const Element* e = graph.element(instance);
        const ElementItem* item = itemFor(other);
        if (port.isEmpty() || !e || !isSubmodelInstance(e->kind) || !item)
            return;
        auto& [sum, count] = sums[instance][port];
        sum += item->pos();
        ++count;
    };
    for (const auto& [id, bond] : graph.bonds) {
        partner(bond.from.element, bond.from.port, bond.to.element);
        partner(bond.to.element, bond.to.port, bond.from.element);
    }
    const DefinitionLookup lookup = definitions();
    for (const auto& [id, e] : graph.elements)
        for (std::size_t k = 0; k < e.inputs.size(); ++k) {
            const SignalEnds ends = signalEnds(graph, e, k, lookup);
            partner(e.inputs[k], ends.sourcePort, e.id);
            partner(e.id, ends.inputPort, e.inputs[k]);
        }
    for (const auto& [id, item] : m_items) {
        const Element* e = graph.element(id);
        if (!e || !isSubmodelInstance(e->kind))
            continue;
        std::map<QString, QPointF> partners;
        for (const auto& [port, sum] : sums[id])
            partners.emplace(port, sum.first / sum.second);
        item->setPortPartners(std::move(partners));
    }
}

void GraphScene::selectionOf(ElementId id, bool selected)
{
    std::erase(m_selectionOrder, id);
    if (selected)
        m_selectionOrder.push_back(id);
    Q_EMIT elementSelectionChanged();
}

void GraphScene::selectBond(BondId id)
{
    clearSelection();
    clearConnectionSelection();
    if (m_document.project().graph.bond(id))
        m_selectedBonds.insert(id);
    m_connections->setSelectedBonds(m_selectedBonds);
    Q_EMIT elementSelectionChanged();
}

void GraphScene::selectSignal(SignalRef signalConnection)
{
    clearSelection();
    clearConnectionSelection();
    const Element* consumer = m_document.project().graph.element(signalConnection.consumer);
    if (consumer && signalConnection.input >= 0
        && signalConnection.input < static_cast<int>(consumer->inputs.size()))
        m_selectedSignals.insert(signalConnection);
    m_connections->setSelectedSignals(m_selectedSignals);
    Q_EMIT elementSelectionChanged();
}

void GraphScene::clearConnectionSelection()
{
    m_selectedBonds.clear();
    m_selectedSignals.clear();
    m_connections->setSelectedBonds({});
    m_connections->setSelectedSignals({});
}

void GraphScene::addElementItem(ElementId id)
{
    const Element* element = m_document.project().graph.element(id);
    if (!element || m_items.contains(id))
        return;
    auto* item = new ElementItem(*element); // the scene owns it
    if (isSubmodelInstance(element->kind))
        if (const auto definition = definitions()(*element)) {
            InstancePorts ports;
            for (const SubmodelPort& port : definition->ports)
                (port.kind == PortKind::Power          ? ports.power
                        : port.kind == PortKind::Input ? ports.inputs
                                                       : ports.outputs)
                    << port.name;
            item->setPorts(std::move(ports));
        }
    addItem(item);
    m_items.emplace(id, item);
    if (!sceneRect().contains(item->sceneBoundingRect()))
        setSceneRect(sceneRect().united(item->sceneBoundingRect().adjusted(-500, -500, 500, 500)));
}

DefinitionLookup GraphScene::definitions() const
{
    return [this](const Element& instance) -> const SubmodelDefinition* {
        if (const SubmodelDefinition* local = localDefinition(m_document.project(), instance))
            return local;
        const QString library = instance.settings.value(kLibrarySetting);
        if (library.isEmpty())
            return nullptr;
        auto cached = m_libraryCache.find(library);
        if (cached == m_libraryCache.end()) {
            std::optional<SubmodelDefinition> definition;
            const QString directory = m_document.filePath().isEmpty()
                ? QString()
                : QFileInfo(m_document.filePath()).absolutePath();
            if (auto component = io::findLibraryComponent(library, directory)) {
                const Project& p = *component->project;
                definition = SubmodelDefinition { library, p.description, p.parameters, p.graph, p.ports };
            }
            cached = m_libraryCache.emplace(library, std::move(definition)).first;
        }
        return cached->second ? &*cached->second : nullptr; // a map's nodes stay where they are
    };
}

QString GraphScene::uniqueName(const QString& base) const
{
    const Graph& graph = m_document.project().graph;
    int n = 1;
    while (graph.elementByName(base + QString::number(n)))
        ++n;
    return base + QString::number(n);
}

ElementId GraphScene::addElement(const QString& kind, QPointF at)
{
    Element element;
    if (kind.startsWith(kLibraryPrefix)) {
        const QString library = kind.mid(kLibraryPrefix.size());
        element.kind = ElementKind::Submodel;
        element.settings.insert(QString(kLibrarySetting), library);
        element.name = uniqueName(nameFromFile(library));
    } else {
        const auto type = kindFromTypeName(kind);
        if (!type || isSubmodelInstance(*type)) {
            Q_EMIT message(tr("There is no element kind '%1'").arg(kind));
            return {};
        }
        element.kind = *type;
        // "C1", "Se2"; junctions "zero1", "one1" (a name starts with a letter).
        element.name = uniqueName(*type == ElementKind::ZeroJunction ? QStringLiteral("zero")
                : *type == ElementKind::OneJunction                  ? QStringLiteral("one")
                                                                     : kind);
    }
    // Never on another element: the nearest free spot on the grid.
    element.position = freeSpotNear(at, footprintOf(element).size(), occupiedRects());
    auto* command = new AddElementCommand(m_document, std::move(element));
    m_undoStack.push(command); // the stack owns it
    const ElementId id = command->elementId();
    if (ElementItem* item = itemFor(id)) {
        clearSelection();
        clearConnectionSelection();
        item->setSelected(true);
    }
    return id;
}

QRectF GraphScene::footprintOf(const Element& element) const
{
    ElementItem probe(element);
    if (isSubmodelInstance(element.kind))
        if (const auto definition = definitions()(element)) {
            InstancePorts ports;
            for (const SubmodelPort& port : definition->ports)
                (port.kind == PortKind::Power          ? ports.power
                        : port.kind == PortKind::Input ? ports.inputs
                                                       : ports.outputs)
                    << port.name;
            probe.setPorts(std::move(ports));
        }
    return probe.symbolSceneRect();
}

std::vector<QRectF> GraphScene::occupiedRects() const
{
    std::vector<QRectF> occupied;
    for (const auto& [id, item] : m_items)
        occupied.push_back(item->symbolSceneRect());
    return occupied;
}

QByteArray GraphScene::copySelection() const
{
    if (m_selectionOrder.empty())
        return {};
    return io::writeProject(fragmentOf(m_document.project(), m_selectionOrder));
}

bool GraphScene::paste(const QByteArray& fragmentJson)
{
    if (m_readOnly) {
        Q_EMIT message(tr("A submodel's definition is read-only here: paste into the main graph"));
        return false;
    }
    auto fragment = io::readProject(fragmentJson, tr("the clipboard"));
    if (!fragment || fragment->graph.elements.empty()) {
        Q_EMIT message(tr("The clipboard holds no elements to paste"));
        return false;
    }
    // Down and to the right of where it was copied, two grid steps at a time, until the
    // copy's outline, with a margin, covers no element already drawn: a copy beside the
    // original, not threaded through it.
    const std::vector<QRectF> occupied = occupiedRects();
    const auto lands = [&](const PastePlan& plan) {
        QRectF outline;
        for (const Element& e : plan.elements)
            outline = outline.united(footprintOf(e));
        outline.adjust(-kGrid, -kGrid, kGrid, kGrid);
        return std::any_of(
            occupied.begin(), occupied.end(), [&](const QRectF& o) { return o.intersects(outline); });
    };
    PastePlan plan;
    for (int step = 1; step <= 200; ++step) {
        plan = planPaste(m_document.project(), *fragment, QPointF(step * 2 * kGrid, step * 2 * kGrid),
            m_document.nextElementId(), m_document.nextBondId());
        if (!lands(plan))
            break;
    }
    for (const QString& note : plan.notes)
        Q_EMIT message(note);
    if (plan.elements.empty())
        return false;
    auto* command = new PasteCommand(m_document, std::move(plan));
    const int before = m_undoStack.count();
    m_undoStack.push(command); // the stack owns it
    if (m_undoStack.count() == before) {
        Q_EMIT message(tr("The document refused the pasted elements"));
        return false;
    }
    clearSelection();
    clearConnectionSelection();
    for (ElementId id : command->elements())
        if (ElementItem* item = itemFor(id))
            item->setSelected(true);
    return true;
}

bool GraphScene::alignSelection(Alignment how)
{
    if (m_readOnly || m_selectionOrder.size() < 2) {
        Q_EMIT message(tr("To align, select two or more elements: the first one selected stays, the others "
                          "line up with it"));
        return false;
    }
    std::vector<PlacedSymbol> symbols;
    for (ElementId id : m_selectionOrder)
        if (const Element* e = m_document.project().graph.element(id); e && itemFor(id))
            symbols.push_back({ id, e->position, itemFor(id)->symbolSceneRect() });
    std::vector<ElementMove> moves = alignmentMoves(symbols, how);
    if (moves.empty())
        return false; // already in line
    m_undoStack.push(new MoveElementsCommand(m_document, std::move(moves))); // the stack owns it
    return true;
}

bool GraphScene::connectElements(ElementId from, const QString& fromPort, ElementId to, const QString& toPort)
{
    const Graph& graph = m_document.project().graph;
    const Element* a = graph.element(from);
    const Element* b = graph.element(to);
    if (!a || !b)
        return false;
    const int before = m_undoStack.count();
    if (isSignalConnection(*a, fromPort, *b, toPort, definitions())) {
        auto plan = planSignal(graph, from, fromPort, to, toPort, definitions());
        if (!plan) {
            Q_EMIT message(tr("No signal connection: %1").arg(plan.errorText()));
            return false;
        }
        m_undoStack.push(new SetInputsCommand(m_document, to, std::move(plan->inputs),
            std::move(plan->sourcePorts))); // the stack owns it
    } else {
        auto bond = planBond(graph, from, fromPort, to, toPort, definitions());
        if (!bond) {
            Q_EMIT message(tr("No bond: %1").arg(bond.errorText()));
            return false;
        }
        m_undoStack.push(new AddBondCommand(m_document, std::move(bond.value()))); // the stack owns it
    }
    if (m_undoStack.count() == before) {
        Q_EMIT message(tr("The document refused the connection from '%1' to '%2'").arg(a->name, b->name));
        return false;
    }
    return true;
}

bool GraphScene::deleteSelection()
{
    if (m_selectionOrder.empty() && m_selectedBonds.empty() && m_selectedSignals.empty())
        return false;
    m_undoStack.push(
        new RemoveCommand(m_document, m_selectionOrder, { m_selectedBonds.begin(), m_selectedBonds.end() },
            { m_selectedSignals.begin(), m_selectedSignals.end() })); // the stack owns it
    return true;
}

bool GraphScene::reverseSelectedBonds()
{
    if (m_selectedBonds.empty()) {
        Q_EMIT message(tr("To reverse a bond, click it first"));
        return false;
    }
    m_undoStack.push(new ReverseBondsCommand(
        m_document, { m_selectedBonds.begin(), m_selectedBonds.end() })); // the stack owns it
    return true;
}

void GraphScene::setReadOnly(bool readOnly)
{
    m_readOnly = readOnly;
    setPlacing({});
    for (const auto& [id, item] : m_items)
        item->setFlag(QGraphicsItem::ItemIsMovable, !readOnly);
}

void GraphScene::setPlacing(const QString& kind)
{
    if (kind != m_placing) {
        m_placing = kind;
        Q_EMIT placingChanged(kind);
    }
}

ElementItem* GraphScene::elementAt(QPointF p, ElementId except) const
{
    for (QGraphicsItem* item : items(p))
        if (auto* element = qgraphicsitem_cast<ElementItem*>(item); element && element->elementId() != except)
            return element;
    return nullptr;
}

bool GraphScene::pressTool(QGraphicsSceneMouseEvent* event)
{
    const QPointF p = event->scenePos();
    m_cursor = p;
    if (m_readOnly)
        return false; // selection and double clicks only
    if (!m_placing.isEmpty() && event->button() == Qt::LeftButton) {
        addElement(m_placing, p);
        if (!(event->modifiers() & Qt::ShiftModifier)) // Shift keeps placing the same kind
            setPlacing({});
        return true;
    }
    ElementItem* item = elementAt(p);
    if (item
        && (event->button() == Qt::RightButton
            || (event->button() == Qt::LeftButton && (m_connectMode || item->startsConnection(p))))) {
        m_connectFrom = item->elementId();
        m_connectPort = item->portAt(p);
        m_rightPress
            = event->button() == Qt::RightButton ? std::optional<QPointF>(event->screenPos()) : std::nullopt;
        const QPointF start = item->portAnchor(m_connectPort).value_or(item->symbolSceneRect().center());
        m_rubberLine = addLine(QLineF(start, p), QPen(QColor(0, 90, 200), 1.4, Qt::DashLine));
        m_rubberLine->setZValue(3);
        return true;
    }
    if (!item && event->button() == Qt::LeftButton) {
        if (const BondId bond = m_connections->bondAt(p); bond.valid()) {
            selectBond(bond);
            return true;
        }
        if (const auto signalConnection = m_connections->signalAt(p)) {
            selectSignal(*signalConnection);
            return true;
        }
    }
    if ((!m_selectedBonds.empty() || !m_selectedSignals.empty())
        && !(event->modifiers() & Qt::ControlModifier)) {
        clearConnectionSelection();
        Q_EMIT elementSelectionChanged();
    }
    return false;
}

void GraphScene::rememberDragStart()
{
    // A drag may follow: where everything selected is now.
    m_dragStart.clear();
    for (ElementId id : m_selectionOrder)
        if (const ElementItem* selected = itemFor(id))
            m_dragStart.emplace(id, selected->pos());
}

void GraphScene::mousePressEvent(QGraphicsSceneMouseEvent* event)
{
    if (pressTool(event)) {
        event->accept();
        return;
    }
    QGraphicsScene::mousePressEvent(event);
    rememberDragStart();
}

void GraphScene::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event)
{
    // The second press of a double click may also start a drag or a bond (a quick re-grab).
    if (pressTool(event)) {
        event->accept();
        return;
    }
    ElementItem* item = elementAt(event->scenePos());
    const Element* element = item ? m_document.project().graph.element(item->elementId()) : nullptr;
    QGraphicsScene::mouseDoubleClickEvent(event);
    rememberDragStart();
    if (!element || event->button() != Qt::LeftButton)
        return;
    if (isSubmodelInstance(element->kind))
        Q_EMIT instanceOpened(element->id);
    else if (const auto line = item->labelLineAt(event->scenePos()); line && !m_readOnly)
        Q_EMIT labelEditRequested(element->id, *line);
}

void GraphScene::mouseMoveEvent(QGraphicsSceneMouseEvent* event)
{
    m_cursor = event->scenePos();
    if (!m_rubberLine) {
        QGraphicsScene::mouseMoveEvent(event);
        return;
    }
    QLineF line = m_rubberLine->line();
    line.setP2(m_cursor);
    m_rubberLine->setLine(line);
    ElementItem* target = elementAt(m_cursor, m_connectFrom);
    if (target != m_target) {
        if (m_target)
            m_target->setHighlighted(false);
        m_target = target;
        if (m_target)
            m_target->setHighlighted(true);
    }
    event->accept();
}

void GraphScene::mouseReleaseEvent(QGraphicsSceneMouseEvent* event)
{
    m_cursor = event->scenePos();
    // A right click in place is a context menu, not a connection to nowhere.
    if (m_rubberLine && m_rightPress && event->button() == Qt::RightButton
        && QLineF(*m_rightPress, event->screenPos()).length() < QApplication::startDragDistance()) {
        const ElementId clicked = m_connectFrom;
        finishConnection(std::nullopt);
        Q_EMIT contextMenuRequested(clicked, event->screenPos());
        event->accept();
        return;
    }
    if (m_rubberLine) {
        finishConnection(event->scenePos());
        event->accept();
        return;
    }
    QGraphicsScene::mouseReleaseEvent(event);
    finishMove();
}

void GraphScene::finishMove()
{
    // One step for everything the drag moved, snapped to the grid.
    std::vector<ElementMove> moves;
    for (const auto& [id, start] : m_dragStart)
        if (ElementItem* item = itemFor(id); item && item->pos() != start) {
            const QPointF to = m_snapToGrid ? snapToGrid(item->pos()) : item->pos();
            item->setPos(to);
            if (to != start)
                moves.push_back({ id, start, to });
        }
    m_dragStart.clear();
    if (!moves.empty())
        m_undoStack.push(new MoveElementsCommand(m_document, std::move(moves))); // the stack owns it
}

void GraphScene::finishConnection(std::optional<QPointF> at)
{
    std::unique_ptr<QGraphicsLineItem> line(m_rubberLine); // taken back from the scene
    removeItem(line.get());
    m_rubberLine = nullptr;
    m_rightPress.reset();
    if (m_target)
        m_target->setHighlighted(false);
    m_target = nullptr;
    const ElementId from = m_connectFrom;
    m_connectFrom = {};
    if (!at)
        return; // given up
    ElementItem* target = elementAt(*at, from);
    if (!target) {
        Q_EMIT message(tr("Drop the bond on the element it goes to"));
        return;
    }
    connectElements(from, m_connectPort, target->elementId(), target->portAt(*at));
}

void GraphScene::keyPressEvent(QKeyEvent* event)
{
    if (focusItem() || m_readOnly) {
        QGraphicsScene::keyPressEvent(event);
        return;
    }
    if (event->key() == Qt::Key_F2 && m_selectionOrder.size() == 1) {
        Q_EMIT labelEditRequested(m_selectionOrder.front(), ElementItem::LabelLine::Name);
        event->accept();
        return;
    }
    if (event->key() == Qt::Key_Escape) {
        setPlacing({});
        m_typed.clear();
        event->accept();
        return;
    }
    const QString text = event->text();
    if (text.size() != 1 || !text.front().isLetterOrNumber()
        || (event->modifiers() & (Qt::ControlModifier | Qt::AltModifier))) {
        QGraphicsScene::keyPressEvent(event);
        return;
    }
    m_typed += text;
    placeTyped();
    event->accept();
}

void GraphScene::placeTyped()
{
    // Placed at once when no longer kind starts with the typed text ("C", "1", "TF");
    // otherwise after a pause ("S" could become "Se" or "Sf").
    QStringList candidates;
    for (const QString& type : allTypeNames())
        if (type != QStringLiteral("submodel") && type.startsWith(m_typed, Qt::CaseSensitive))
            candidates << type;
    if (candidates.size() == 1 && candidates.front() == m_typed) {
        m_typedTimer.stop();
        m_typed.clear();
        addElement(candidates.front(), m_cursor);
        return;
    }
    const QStringList types = allTypeNames();
    const bool anyPrefix = std::any_of(types.begin(), types.end(),
        [&](const QString& type) { return type.startsWith(m_typed, Qt::CaseInsensitive); });
    if (!anyPrefix) {
        Q_EMIT message(tr("No element kind starts with '%1'").arg(m_typed));
        m_typed.clear();
        m_typedTimer.stop();
        return;
    }
    m_typedTimer.start();
}

void GraphScene::dragEnterEvent(QGraphicsSceneDragDropEvent* event)
{
    event->setAccepted(!m_readOnly && event->mimeData()->hasFormat(QString::fromLatin1(kElementMimeType)));
}

void GraphScene::dragMoveEvent(QGraphicsSceneDragDropEvent* event)
{
    event->setAccepted(!m_readOnly && event->mimeData()->hasFormat(QString::fromLatin1(kElementMimeType)));
}

void GraphScene::dropEvent(QGraphicsSceneDragDropEvent* event)
{
    const QByteArray kind = event->mimeData()->data(QString::fromLatin1(kElementMimeType));
    if (kind.isEmpty() || m_readOnly) {
        event->ignore();
        return;
    }
    addElement(QString::fromUtf8(kind), event->scenePos());
    event->acceptProposedAction();
}

void GraphScene::helpEvent(QGraphicsSceneHelpEvent* event)
{
    if (elementAt(event->scenePos())) {
        QGraphicsScene::helpEvent(event);
        return;
    }
    const BondId id = m_connections->bondAt(event->scenePos());
    const Bond* bond = m_document.project().graph.bond(id);
    if (!bond) {
        const auto signalConnection = m_connections->signalAt(event->scenePos());
        if (!signalConnection) {
            QToolTip::hideText();
            return;
        }
        QToolTip::showText(event->screenPos(), signalText(*signalConnection), event->widget());
        event->accept();
        return;
    }
    const Graph& graph = m_document.project().graph;
    QString text = tr("bond %1from '%2' to '%3' (power to '%3')")
                       .arg(bond->name.isEmpty() ? QString() : bond->name + QLatin1Char(' '),
                           graph.element(bond->from.element)->name, graph.element(bond->to.element)->name);
    if (const auto& assignment = causality(); assignment && assignment->effortSetter.contains(id))
        text += tr("\neffort set by '%1'")
                    .arg(graph
                             .element(assignment->effortSetter.at(id) == causality::End::Tail
                                     ? bond->from.element
                                     : bond->to.element)
                             ->name);
    for (const Diagnostic& d : m_causalityProblems)
        text += QStringLiteral("\n") + d.toString();
    QToolTip::showText(event->screenPos(), text, event->widget());
    event->accept();
}

QString GraphScene::signalText(SignalRef signalConnection) const
{
    const Graph& graph = m_document.project().graph;
    const Element* consumer = graph.element(signalConnection.consumer);
    const auto k = static_cast<std::size_t>(signalConnection.input);
    const Element* source
        = consumer && k < consumer->inputs.size() ? graph.element(consumer->inputs[k]) : nullptr;
    if (!source)
        return {};
    const SignalEnds ends = signalEnds(graph, *consumer, k, definitions());
    return tr("signal from '%1'%2 to '%3'%4 (click to select, Delete removes it)")
        .arg(source->name,
            ends.sourcePort.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(ends.sourcePort),
            consumer->name,
            ends.inputPort.isEmpty() ? tr(", input %1").arg(k + 1)
                                     : QStringLiteral(" (%1)").arg(ends.inputPort));
}

const std::optional<causality::Assignment>& GraphScene::causality() const
{
    if (m_causalityStale) {
        m_causalityStale = false;
        m_causality.reset();
        m_causalityProblems = {};
        const Project& project = m_document.project();
        // The flattened model's causality: top-level bonds keep their ids in it.
        std::optional<FlatModel> flat;
        if (!isFlat(project.graph)) {
            const QString directory = m_document.filePath().isEmpty()
                ? QString()
                : QFileInfo(m_document.filePath()).absolutePath();
            auto flattened = io::flattenProject(project, {}, directory);
            if (flattened)
                flat = std::move(flattened.value());
            else
                m_causalityProblems = flattened.errors();
        }
        const Graph* graph = flat ? &flat->project.graph : isFlat(project.graph) ? &project.graph : nullptr;
        bool assignable = false;
        if (graph) {
            const Diagnostics structure = validateStructure(*graph);
            assignable = !structure.hasErrors();
            if (!assignable)
                m_causalityProblems = structure; // not drawable yet: a graph being drawn
            else if (auto assignment = causality::assign(*graph))
                m_causality = std::move(assignment.value());
            else
                m_causalityProblems = assignment.errors();
        }
        // Problems in colour, on the drawn elements (an inner element shows on its instance).
        std::map<ElementId, std::pair<QString, bool>> problems;
        std::map<BondId, bool> bondProblems;
        auto mark = [&](const Element* drawn, const QString& text, bool conflict) {
            if (!drawn)
                return;
            auto& entry = problems[drawn->id];
            entry.first += (entry.first.isEmpty() ? QString() : QStringLiteral("\n")) + text;
            entry.second = entry.second || conflict;
            for (BondId b : project.graph.bondsOf(drawn->id))
                bondProblems[b] = bondProblems[b] || conflict;
        };
        if (m_causality)
            for (ElementId storage : m_causality->derivativeStorage)
                if (const Element* e = graph->element(storage))
                    mark(drawnElement(project.graph, e->name),
                        tr("derivative causality: the neighbours of %1 '%2' impose its %3, so its state is "
                           "not independent (Paynter differentiates it symbolically)")
                            .arg(kindInfo(e->kind).displayName, e->name,
                                e->kind == ElementKind::C ? tr("effort") : tr("flow")),
                        false);
        const bool conflict = !m_causality && assignable;
        if (conflict)
            for (const Diagnostic& d : m_causalityProblems)
                if (d.subject.kind == Subject::Kind::Element)
                    if (const Element* e = project.graph.elementByName(d.subject.topLevelName()))
                        mark(e, d.message, true);
        for (const auto& [id, item] : m_items) {
            const auto it = problems.find(id);
            item->setProblem(it == problems.end() ? QString() : it->second.first,
                it != problems.end() && it->second.second);
        }
        m_connections->setProblemBonds(std::move(bondProblems));
    }
    return m_causality;
}

const Diagnostics& GraphScene::causalityProblems() const
{
    causality();
    return m_causalityProblems;
}

const causality::Assignment* GraphScene::causalityOrNull() const
{
    const auto& assignment = causality();
    return assignment ? &*assignment : nullptr;
}

} // namespace paynter::widgets
