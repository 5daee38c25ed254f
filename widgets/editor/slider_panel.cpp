#include "widgets/editor/slider_panel.h"

#include "core/model/element_kind.h"
#include "widgets/editor/edit_commands.h"
#include "widgets/editor/parameter_slider.h"
#include "widgets/editor/slider_target.h"

#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>

namespace paynter::widgets {

SliderPanel::SliderPanel(QWidget* parent)
    : QWidget(parent)
{
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* content = new QWidget(scroll);
    m_rows = new QVBoxLayout(content);
    m_rows->setContentsMargins(2, 2, 2, 2);
    m_hint = new QLabel(
        tr("Right-click a parameter whose expression is a number and choose \"Add slider\"."), content);
    m_hint->setWordWrap(true);
    m_hint->setObjectName(QStringLiteral("slidersHint"));
    m_rows->addWidget(m_hint);
    m_rows->addStretch(1);
    scroll->setWidget(content);
    outer->addWidget(scroll);
}

void SliderPanel::setDocument(Document* document, QUndoStack* undoStack)
{
    disconnect(m_uiConnection);
    disconnect(m_parametersConnection);
    disconnect(m_elementsConnection);
    m_document = document;
    m_undoStack = undoStack;
    if (m_document) {
        m_uiConnection = connect(m_document, &Document::uiChanged, this, &SliderPanel::rebuild);
        m_parametersConnection
            = connect(m_document, &Document::parametersChanged, this, &SliderPanel::refreshValues);
        m_elementsConnection
            = connect(m_document, &Document::elementChanged, this, &SliderPanel::refreshValues);
    }
    rebuild();
}

void SliderPanel::setDefinitions(DefinitionLookup definitions)
{
    m_definitions = std::move(definitions);
    refreshValues();
}

std::optional<double> SliderPanel::numericValue(const QString& parameter, QString* why) const
{
    if (!m_document)
        return std::nullopt;
    const auto target = sliderTarget(m_document->project(), parameter, m_definitions, why);
    if (!target)
        return std::nullopt;
    const auto value = plainNumber(target->expression);
    if (!value && why)
        *why = tr("%1 is not a plain number (%2): a slider sets a number").arg(parameter, target->expression);
    return value;
}

QString SliderPanel::unitOf(const QString& parameter) const
{
    const auto target
        = m_document ? sliderTarget(m_document->project(), parameter, m_definitions) : std::nullopt;
    return target ? target->unit : QString();
}

QMap<QString, QString> SliderPanel::documentExpressions() const
{
    QMap<QString, QString> expressions;
    for (const ParameterSlider* row : m_sliders)
        if (const auto target = m_document
                ? sliderTarget(m_document->project(), row->setting().parameter, m_definitions)
                : std::nullopt)
            expressions.insert(row->setting().parameter, target->expression);
    return expressions;
}

bool SliderPanel::hasSlider(const QString& parameter) const
{
    return sliderFor(parameter) != nullptr;
}

ParameterSlider* SliderPanel::sliderFor(const QString& parameter) const
{
    for (ParameterSlider* s : m_sliders)
        if (s->setting().parameter == parameter)
            return s;
    return nullptr;
}

int SliderPanel::sliderCount() const
{
    return static_cast<int>(m_sliders.size());
}

bool SliderPanel::addSlider(const QString& parameter)
{
    if (!m_document || hasSlider(parameter))
        return false;
    const auto value = numericValue(parameter);
    if (!value)
        return false;
    std::vector<SliderSetting> sliders = slidersOf(m_document->project().ui);
    sliders.push_back(SliderSetting::around(parameter, *value));
    setSliders(std::move(sliders), tr("add slider %1").arg(parameter));
    Q_EMIT sliderAdded(parameter);
    return hasSlider(parameter);
}

void SliderPanel::setSliders(std::vector<SliderSetting> sliders, const QString& text)
{
    m_undoStack->push(new SetUiCommand(
        *m_document, withSliders(m_document->project().ui, sliders), text)); // the stack owns it
}

void SliderPanel::rebuild()
{
    const std::vector<SliderSetting> wanted
        = m_document ? slidersOf(m_document->project().ui) : std::vector<SliderSetting> {};
    // A row whose slider stays keeps its widget (a range edit must not pull the field from
    // under the cursor); the others go, and new ones come in the ui section's order.
    std::vector<ParameterSlider*> rows;
    for (const SliderSetting& s : wanted) {
        ParameterSlider* row = sliderFor(s.parameter);
        if (row) {
            row->setSetting(s);
        } else {
            row = new ParameterSlider(s, unitOf(s.parameter), this); // the panel owns it
            connect(row, &ParameterSlider::valueDragged, this, &SliderPanel::liveValue);
            connect(row, &ParameterSlider::valueReleased, this, &SliderPanel::commit);
            connect(row, &ParameterSlider::valueStepped, this,
                [this](const QString& parameter, const QString& text) {
                    Q_EMIT liveValue(parameter, text);
                    commit(parameter, text);
                });
            connect(row, &ParameterSlider::dragEscaped, this, &SliderPanel::liveRestored);
            connect(row, &ParameterSlider::settingEdited, this, [this](const SliderSetting& edited) {
                std::vector<SliderSetting> sliders = slidersOf(m_document->project().ui);
                for (SliderSetting& s : sliders)
                    if (s.parameter == edited.parameter)
                        s = edited;
                setSliders(std::move(sliders), tr("edit slider %1").arg(edited.parameter));
            });
            connect(row, &ParameterSlider::removeClicked, this, [this](const QString& parameter) {
                std::vector<SliderSetting> sliders = slidersOf(m_document->project().ui);
                std::erase_if(sliders, [&](const SliderSetting& s) { return s.parameter == parameter; });
                setSliders(std::move(sliders), tr("remove slider %1").arg(parameter));
            });
        }
        rows.push_back(row);
    }
    for (ParameterSlider* old : m_sliders)
        if (std::find(rows.begin(), rows.end(), old) == rows.end())
            old->deleteLater(); // it may be the sender of the click that removed it
    for (ParameterSlider* row : rows)
        m_rows->removeWidget(row);
    for (std::size_t i = 0; i < rows.size(); ++i)
        m_rows->insertWidget(static_cast<int>(i), rows[i]);
    for (ParameterSlider* old : m_sliders)
        if (std::find(rows.begin(), rows.end(), old) == rows.end())
            old->hide();
    m_sliders = std::move(rows);
    m_hint->setVisible(m_sliders.empty());
    refreshValues();
}

void SliderPanel::refreshValues()
{
    if (!m_document)
        return;
    for (ParameterSlider* row : m_sliders) {
        const QString& name = row->setting().parameter;
        QString why;
        row->showValue(numericValue(name, &why), unitOf(name));
        row->setToolTip(why); // a disabled slider says why it has no value
    }
}

void SliderPanel::commit(const QString& parameter, const QString& valueText)
{
    if (!m_document)
        return;
    const Project& project = m_document->project();
    QString why;
    const auto target = sliderTarget(project, parameter, m_definitions, &why);
    if (!target) { // the slider was added when it had one; say why the release changes nothing
        Q_EMIT commitRefused(parameter, why);
        return;
    }
    if (target->expression == valueText)
        return;
    if (target->kind == SliderTarget::Kind::Global) {
        params::Parameter edited = project.parameters[static_cast<std::size_t>(target->parameterIndex)];
        edited.expression = valueText;
        m_undoStack->push(new SetParameterCommand(
            *m_document, target->parameterIndex, std::move(edited))); // the stack owns it
        return;
    }
    // An element's own parameter, or the instance's override (as the Element panel sets it).
    m_undoStack->push(new SetElementParameterCommand(
        *m_document, target->element, target->key, valueText)); // the stack owns it
}

} // namespace paynter::widgets
