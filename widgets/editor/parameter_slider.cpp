#include "widgets/editor/parameter_slider.h"

#include "widgets/editor/drag_slider.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QToolButton>

namespace paynter::widgets {

namespace {
    QString sliderNumber(double value)
    {
        return QString::number(value, 'g', 12);
    }
}

ParameterSlider::ParameterSlider(SliderSetting setting, QString unit, QWidget* parent)
    : QFrame(parent)
    , m_setting(std::move(setting))
    , m_unit(std::move(unit))
{
    setObjectName(QStringLiteral("slider:") + m_setting.parameter);
    setFrameShape(QFrame::StyledPanel);
    auto* layout = new QGridLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->setVerticalSpacing(1);
    m_label = new QLabel(this);
    m_label->setObjectName(QStringLiteral("sliderValue"));
    m_remove = new QToolButton(this);
    m_remove->setObjectName(QStringLiteral("removeSlider"));
    m_remove->setText(QStringLiteral("x"));
    m_remove->setToolTip(tr("Remove the slider of %1").arg(m_setting.parameter));
    m_remove->setAutoRaise(true);
    m_slider = new DragSlider(this);
    m_slider->setRange(0, SliderSetting::kSteps);
    m_slider->setSingleStep(1);
    m_slider->setPageStep(SliderSetting::kSteps / 20);
    m_slider->setToolTip(
        tr("Drag to rerun the selected experiment; release to keep the value, Escape to take it back"));
    m_min = new QLineEdit(this);
    m_min->setObjectName(QStringLiteral("sliderMin"));
    m_min->setToolTip(tr("The slider's lowest value"));
    m_max = new QLineEdit(this);
    m_max->setObjectName(QStringLiteral("sliderMax"));
    m_max->setToolTip(tr("The slider's highest value"));
    m_log = new QCheckBox(tr("log"), this);
    m_log->setObjectName(QStringLiteral("sliderLog"));
    m_log->setToolTip(tr("Logarithmic track, for ranges over decades (above zero)"));
    for (QLineEdit* field : { m_min, m_max })
        field->setMaximumWidth(
            fontMetrics().horizontalAdvance(QStringLiteral("-0.000000000e-00"))); // numbers, not prose
    auto* range = new QHBoxLayout;
    range->addWidget(m_min, 1);
    range->addWidget(new QLabel(QStringLiteral("..."), this));
    range->addWidget(m_max, 1);
    range->addWidget(m_log);
    range->addStretch(1);
    layout->addWidget(m_label, 0, 0);
    layout->addWidget(m_remove, 0, 1);
    layout->addWidget(m_slider, 1, 0, 1, 2);
    layout->addLayout(range, 2, 0, 1, 2);
    setSetting(m_setting);

    connect(m_slider, &DragSlider::dragged, this, [this](int position) {
        const QString text = textAt(position);
        showLabel(text.toDouble());
        Q_EMIT valueDragged(m_setting.parameter, text);
    });
    connect(m_slider, &DragSlider::dragReleased, this, [this](int position) {
        const QString text = textAt(position);
        m_value = text.toDouble();
        showLabel(m_value);
        Q_EMIT valueReleased(m_setting.parameter, text);
    });
    connect(m_slider, &DragSlider::stepped, this, [this](int position) {
        const QString text = textAt(position);
        m_value = text.toDouble();
        showLabel(m_value);
        Q_EMIT valueStepped(m_setting.parameter, text);
    });
    connect(m_slider, &DragSlider::dragEscaped, this, [this] {
        showLabel(m_value);
        placeHandle(m_value);
        Q_EMIT dragEscaped(m_setting.parameter);
    });
    connect(m_min, &QLineEdit::editingFinished, this, &ParameterSlider::editRange);
    connect(m_max, &QLineEdit::editingFinished, this, &ParameterSlider::editRange);
    connect(m_log, &QCheckBox::toggled, this, &ParameterSlider::editRange);
    connect(m_remove, &QToolButton::clicked, this, [this] { Q_EMIT removeClicked(m_setting.parameter); });
}

void ParameterSlider::setSetting(const SliderSetting& setting)
{
    m_setting = setting;
    const QSignalBlocker quietLog(m_log);
    m_min->setText(sliderNumber(setting.minimum));
    m_max->setText(sliderNumber(setting.maximum));
    m_log->setChecked(setting.logScale);
    if (!m_slider->isDragging())
        placeHandle(m_value);
}

void ParameterSlider::showValue(std::optional<double> value, const QString& unit)
{
    m_unit = unit;
    m_slider->setEnabled(value.has_value());
    if (m_slider->isDragging())
        return;
    if (!value) {
        m_label->setText(tr("%1: not a plain number now, or no such parameter").arg(m_setting.parameter));
        return;
    }
    m_value = *value;
    showLabel(m_value);
    placeHandle(m_value);
}

void ParameterSlider::showLabel(double value)
{
    m_label->setText(QStringLiteral("<b>%1</b> = %2 %3")
                         .arg(m_setting.parameter, m_setting.text(value), m_unit)
                         .trimmed());
}

void ParameterSlider::placeHandle(double value)
{
    const QSignalBlocker quiet(m_slider);
    m_slider->setValue(m_setting.positionOf(value));
}

QString ParameterSlider::textAt(int position) const
{
    return m_setting.text(m_setting.valueAt(position));
}

void ParameterSlider::editRange()
{
    bool minOk = false, maxOk = false;
    SliderSetting edited = m_setting;
    edited.minimum = m_min->text().trimmed().toDouble(&minOk);
    edited.maximum = m_max->text().trimmed().toDouble(&maxOk);
    edited.logScale = m_log->isChecked();
    if (!minOk || !maxOk || !edited.isValid()) {
        setSetting(m_setting); // back to the range that works
        return;
    }
    if (edited != m_setting)
        Q_EMIT settingEdited(edited);
}

} // namespace paynter::widgets
