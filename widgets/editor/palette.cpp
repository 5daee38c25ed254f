#include "widgets/editor/palette.h"

#include "core/io/library.h"
#include "core/model/element_kind.h"
#include "widgets/editor/graph_scene.h"

#include <QDir>
#include <QHeaderView>
#include <QMimeData>
#include <QPainter>

namespace paynter::widgets {

namespace {

    constexpr int kKindRole = Qt::UserRole;

    // The symbol as drawn on the canvas: "Se", "0"; blocks in a (light) box. A bare symbol is
    // written in `ink`, the theme's text colour, so it reads on a dark panel too.
    QIcon symbolIcon(const QString& symbol, bool boxed, const QColor& ink)
    {
        QPixmap pixmap(40, 22);
        pixmap.fill(Qt::transparent);
        QPainter painter(&pixmap);
        painter.setRenderHint(QPainter::Antialiasing);
        if (boxed) {
            painter.setPen(QColor(90, 90, 90));
            painter.setBrush(QColor(245, 247, 250));
            painter.drawRoundedRect(QRectF(1.5, 1.5, 37, 19), 3, 3);
        }
        QFont font = painter.font();
        font.setPointSizeF(symbol.size() > 3 ? 6.5 : 9);
        font.setBold(!boxed);
        painter.setFont(font);
        painter.setPen(boxed ? QColor(Qt::black) : ink);
        painter.drawText(QRectF(0, 0, 40, 22), Qt::AlignCenter, symbol);
        return QIcon(pixmap);
    }

    struct Group {
        QString title;
        std::vector<ElementKind> kinds;
    };

    std::vector<Group> groups()
    {
        using K = ElementKind;
        return {
            { QObject::tr("Sources"), { K::Se, K::Sf, K::MSe, K::MSf } },
            { QObject::tr("Storage"), { K::C, K::I } },
            { QObject::tr("Dissipation"), { K::R } },
            { QObject::tr("Transformers and gyrators"), { K::TF, K::MTF, K::GY, K::MGY } },
            { QObject::tr("Junctions"), { K::ZeroJunction, K::OneJunction } },
            { QObject::tr("Signal blocks and sensors"),
                { K::Constant, K::Step, K::Ramp, K::Sine, K::CycloidalStep, K::Chirp, K::Table, K::Gain,
                    K::Sum, K::Product, K::Integrator, K::Sensor } },
        };
    }

} // namespace

Palette::Palette(QWidget* parent)
    : QTreeWidget(parent)
{
    setHeaderHidden(true);
    setIconSize(QSize(40, 22));
    setDragEnabled(true);
    setDragDropMode(QAbstractItemView::DragOnly);
    setRootIsDecorated(false);
    setIndentation(6);
    for (const Group& group : groups()) {
        auto* heading = new QTreeWidgetItem(this, { group.title }); // the tree owns it
        heading->setFlags(Qt::ItemIsEnabled);
        QFont bold = heading->font(0);
        bold.setBold(true);
        heading->setFont(0, bold);
        for (ElementKind kind : group.kinds) {
            const ElementKindInfo& info = kindInfo(kind);
            auto* entry = new QTreeWidgetItem(heading, { info.displayName }); // the tree owns it
            entry->setIcon(
                0, symbolIcon(info.typeName, isSignalBlock(kind), palette().color(QPalette::Text)));
            entry->setData(0, kKindRole, info.typeName);
            entry->setToolTip(0,
                QStringLiteral("%1 (type '%2'; type %2 on the canvas to place one at the cursor)")
                    .arg(info.displayName, info.typeName));
            entry->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled);
        }
    }
    m_library = new QTreeWidgetItem(this, { tr("Library components") }); // the tree owns it
    m_library->setFlags(Qt::ItemIsEnabled);
    QFont bold = m_library->font(0);
    bold.setBold(true);
    m_library->setFont(0, bold);
    showLibrary({});
    expandAll();
    connect(this, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
        const QString kind = item->data(0, kKindRole).toString();
        if (!kind.isEmpty())
            Q_EMIT kindChosen(kind);
    });
}

void Palette::showLibrary(const QString& projectDirectory)
{
    qDeleteAll(m_library->takeChildren());
    QStringList seen;
    for (const QString& folder : io::librarySearchPath(projectDirectory))
        for (const QFileInfo& file :
            QDir(folder).entryInfoList({ QStringLiteral("*.bgproj") }, QDir::Files, QDir::Name)) {
            const QString name = file.completeBaseName();
            if (seen.contains(name))
                continue; // the first on the search path is the one instances get
            auto component = io::findLibraryComponent(name, projectDirectory);
            if (!component)
                continue;
            seen << name;
            QStringList ports;
            for (const SubmodelPort& port : component->project->ports)
                ports << QStringLiteral("%1 (%2)").arg(port.name, portKindName(port.kind));
            auto* entry = new QTreeWidgetItem(m_library, { name }); // the tree owns it
            entry->setIcon(0, symbolIcon(QStringLiteral("sub"), true, palette().color(QPalette::Text)));
            entry->setData(0, kKindRole, QStringLiteral("library:") + name);
            entry->setToolTip(0,
                QStringLiteral("%1\n%2\nports: %3")
                    .arg(
                        component->project->name, file.absoluteFilePath(), ports.join(QStringLiteral(", "))));
            entry->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled);
        }
}

QTreeWidgetItem* Palette::entry(const QString& kind) const
{
    for (int g = 0; g < topLevelItemCount(); ++g)
        for (int i = 0; i < topLevelItem(g)->childCount(); ++i)
            if (topLevelItem(g)->child(i)->data(0, kKindRole).toString() == kind)
                return topLevelItem(g)->child(i);
    return nullptr;
}

QStringList Palette::mimeTypes() const
{
    return { QString::fromLatin1(kElementMimeType) };
}

QMimeData* Palette::mimeData(const QList<QTreeWidgetItem*>& items) const
{
    if (items.isEmpty() || items.front()->data(0, kKindRole).toString().isEmpty())
        return nullptr;
    auto* data = new QMimeData; // the drag owns it
    data->setData(
        QString::fromLatin1(kElementMimeType), items.front()->data(0, kKindRole).toString().toUtf8());
    data->setText(items.front()->data(0, kKindRole).toString());
    return data;
}

} // namespace paynter::widgets
