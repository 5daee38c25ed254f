#pragma once
// A line edit laid over one line of an element's label on the canvas: Enter or a click
// elsewhere commits what was typed (once), Escape leaves the label as it was. It closes and
// deletes itself either way, as an item view's cell editor does.
#include <QLineEdit>

namespace paynter::widgets {

class LabelEditor : public QLineEdit {
    Q_OBJECT

public:
    LabelEditor(const QString& text, QWidget* viewport);

Q_SIGNALS:
    void committed(const QString& text); // not emitted when the text is unchanged or on Escape

protected:
    void keyPressEvent(QKeyEvent* event) override;
    void focusOutEvent(QFocusEvent* event) override;

private:
    void finish(bool commit);

    QString m_original;
    bool m_finished = false;
};

} // namespace paynter::widgets
