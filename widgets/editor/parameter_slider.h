#pragma once
// One parameter's slider in the sliders dock: the name and the value in the parameter's
// unit above the track, then the range (min, max), the log-scale box and a remove button.
// It turns positions into the value's text (SliderSetting::text) and says what the user
// does: drags (valueDragged), lets go (valueReleased), takes the drag back with Escape
// (dragEscaped), steps by keys or the wheel (valueStepped), edits the range or the scale
// (settingEdited: a range that is not valid is refused and the fields show the old one),
// or removes it.
#include "widgets/editor/slider_settings.h"

#include <QFrame>

class QCheckBox;
class QLabel;
class QLineEdit;
class QToolButton;

namespace paynter::widgets {

class DragSlider;

class ParameterSlider : public QFrame {
    Q_OBJECT

public:
    ParameterSlider(SliderSetting setting, QString unit, QWidget* parent = nullptr);

    const SliderSetting& setting() const { return m_setting; }
    void setSetting(const SliderSetting& setting);
    // The parameter's value as the document has it (nothing: not a plain number now, so the
    // slider is disabled); ignored during a drag, which shows its own.
    void showValue(std::optional<double> value, const QString& unit);
    double shownValue() const { return m_value; }

    DragSlider* slider() const { return m_slider; }
    QLineEdit* minimumField() const { return m_min; }
    QLineEdit* maximumField() const { return m_max; }
    QCheckBox* logBox() const { return m_log; }
    QToolButton* removeButton() const { return m_remove; }
    QLabel* valueLabel() const { return m_label; }

Q_SIGNALS:
    void valueDragged(const QString& parameter, const QString& valueText);
    void valueReleased(const QString& parameter, const QString& valueText);
    void valueStepped(const QString& parameter, const QString& valueText);
    void dragEscaped(const QString& parameter);
    void settingEdited(const paynter::widgets::SliderSetting& setting);
    void removeClicked(const QString& parameter);

private:
    void showLabel(double value);
    void placeHandle(double value);
    void editRange();
    QString textAt(int position) const;

    SliderSetting m_setting;
    QString m_unit;
    double m_value = 0.0;
    QLabel* m_label = nullptr;
    DragSlider* m_slider = nullptr;
    QLineEdit* m_min = nullptr;
    QLineEdit* m_max = nullptr;
    QCheckBox* m_log = nullptr;
    QToolButton* m_remove = nullptr;
};

} // namespace paynter::widgets
