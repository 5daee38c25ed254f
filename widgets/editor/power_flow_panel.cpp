#include "widgets/editor/power_flow_panel.h"

#include "widgets/editor/power_flow_layer.h"
#include "widgets/plots/display_units.h"

#include <QGraphicsScene>
#include <QHeaderView>
#include <QLabel>
#include <QMetaObject>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace paynter::widgets {

namespace {

    QString joules(double value)
    {
        return std::isfinite(value) ? formatQuantity(value, QStringLiteral("J")) : QStringLiteral("-");
    }

    QString roleText(analysis::EnergyRole role)
    {
        switch (role) {
        case analysis::EnergyRole::Source:
            return QObject::tr("source");
        case analysis::EnergyRole::Storage:
            return QObject::tr("storage");
        case analysis::EnergyRole::Dissipator:
            return QObject::tr("dissipates");
        case analysis::EnergyRole::Conserving:
            return QObject::tr("conserves");
        }
        return {};
    }

} // namespace

PowerFlowPanel::PowerFlowPanel(QWidget* parent)
    : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    m_summary = new QLabel(tr("Compute the power flow of a transient (Simulation menu)"), this);
    m_summary->setObjectName(QStringLiteral("energySummary"));
    m_summary->setWordWrap(true);
    layout->addWidget(m_summary);
    m_slider = new QSlider(Qt::Horizontal, this);
    m_slider->setObjectName(QStringLiteral("powerTime"));
    m_slider->setEnabled(false);
    layout->addWidget(m_slider);
    m_time = new QLabel(this);
    layout->addWidget(m_time);
    m_table = new QTableWidget(0, 6, this);
    m_table->setObjectName(QStringLiteral("energyTable"));
    m_table->setHorizontalHeaderLabels({ tr("Element"), tr("Role"), tr("Supplied"), tr("Dissipated"),
        tr("Stored at start"), tr("Stored at end") });
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    layout->addWidget(m_table, 1);
    connect(m_slider, &QSlider::valueChanged, this, &PowerFlowPanel::showRow);
}

PowerFlowPanel::~PowerFlowPanel()
{
    cancel();
    join();
}

void PowerFlowPanel::setScene(QGraphicsScene* scene, ItemRect itemRect)
{
    m_scene = scene;
    m_layer = nullptr; // the old scene deletes its layer
    if (scene) {
        m_layer = new PowerFlowLayer(std::move(itemRect));
        scene->addItem(m_layer); // the scene owns it
        m_layer->setBalance(m_balance);
        m_layer->setRow(static_cast<std::size_t>(std::max(0, m_slider->value())));
    }
}

bool PowerFlowPanel::compute(Project project, const QString& experiment, const QString& sourceDirectory)
{
    if (m_running)
        return false;
    join();
    m_running = true;
    m_cancel = false;
    m_summary->setText(tr("Computing the power flow of %1...").arg(experiment));
    m_worker = std::thread([this, project = std::move(project), experiment, sourceDirectory] {
        std::shared_ptr<const Result<analysis::EnergyBalance>> result;
        if (const Experiment* e = project.experiment(experiment))
            result = std::make_shared<const Result<analysis::EnergyBalance>>(
                analysis::computeEnergyBalance(project, *e, {}, &m_cancel, sourceDirectory));
        else
            result = std::make_shared<const Result<analysis::EnergyBalance>>(
                Result<analysis::EnergyBalance>::failure(
                    QStringLiteral("experiment '%1'").arg(experiment), QStringLiteral("no such experiment")));
        // The destructor joins before `this` goes.
        QMetaObject::invokeMethod(
            this,
            [this, result, experiment] {
                m_running = false;
                if (!*result) {
                    m_summary->setText(tr("No power flow for %1: %2").arg(experiment, result->errorText()));
                    Q_EMIT computed(false, result->errorText());
                    return;
                }
                show(std::make_shared<const analysis::EnergyBalance>(result->value()), experiment);
                Q_EMIT computed(true, m_summary->text());
            },
            Qt::QueuedConnection);
    });
    return true;
}

void PowerFlowPanel::cancel()
{
    m_cancel = true;
}

void PowerFlowPanel::showTime(double time)
{
    if (!m_balance || m_balance->times.empty())
        return;
    const auto& times = m_balance->times;
    const auto after = std::lower_bound(times.begin(), times.end(), time);
    auto nearest = after == times.end() ? times.end() - 1 : after;
    if (after != times.begin() && after != times.end() && time - *(after - 1) < *after - time)
        nearest = after - 1;
    m_slider->setValue(static_cast<int>(nearest - times.begin()));
}

void PowerFlowPanel::join()
{
    if (m_worker.joinable())
        m_worker.join();
}

void PowerFlowPanel::show(std::shared_ptr<const analysis::EnergyBalance> balance, const QString& experiment)
{
    m_balance = std::move(balance);
    const auto& b = *m_balance;
    m_summary->setText(
        tr("%1: supplied %2, dissipated %3, stored change %4; balance residual %5 (%6 of the largest energy)")
            .arg(experiment, joules(b.supplied), joules(b.dissipated), joules(b.storedChange),
                joules(b.residual))
            .arg(b.relativeResidual, 0, 'g', 3));
    m_table->setRowCount(0);
    for (const auto& e : b.elements) {
        const int row = m_table->rowCount();
        m_table->insertRow(row);
        const bool storage = e.role == analysis::EnergyRole::Storage;
        const QStringList cells { e.element + QStringLiteral(" (") + e.type + QLatin1Char(')'),
            roleText(e.role), e.role == analysis::EnergyRole::Source ? joules(e.supplied) : QString(),
            e.role == analysis::EnergyRole::Dissipator ? joules(e.dissipated) : QString(),
            storage ? joules(e.storedStart) : QString(), storage ? joules(e.storedEnd) : QString() };
        for (int c = 0; c < cells.size(); ++c) {
            auto* item = new QTableWidgetItem(cells[c]); // the table owns it
            if (c >= 2)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_table->setItem(row, c, item);
        }
    }
    m_table->resizeColumnsToContents();
    if (m_layer)
        m_layer->setBalance(m_balance);
    m_slider->setRange(0, std::max(0, static_cast<int>(b.times.size()) - 1));
    m_slider->setEnabled(!b.times.empty());
    m_slider->setValue(m_slider->maximum());
    showRow(m_slider->value());
}

void PowerFlowPanel::showRow(int row)
{
    if (!m_balance || row < 0 || static_cast<std::size_t>(row) >= m_balance->times.size())
        return;
    m_time->setText(tr("t = %1 s").arg(m_balance->times[static_cast<std::size_t>(row)], 0, 'g', 6));
    if (m_layer)
        m_layer->setRow(static_cast<std::size_t>(row));
}

} // namespace paynter::widgets
