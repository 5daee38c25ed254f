#include "widgets/editor/label_editor.h"

#include <QKeyEvent>

namespace paynter::widgets {

LabelEditor::LabelEditor(const QString& text, QWidget* viewport)
    : QLineEdit(text, viewport)
    , m_original(text)
{
    setObjectName(QStringLiteral("labelEditor"));
    setAlignment(Qt::AlignCenter);
    setAttribute(Qt::WA_DeleteOnClose);
    selectAll();
}

void LabelEditor::finish(bool commit)
{
    if (m_finished)
        return;
    m_finished = true;
    const QString typed = text().trimmed();
    if (commit && typed != m_original)
        Q_EMIT committed(typed);
    close(); // deletes it
}

void LabelEditor::keyPressEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) {
        finish(true);
        return;
    }
    if (event->key() == Qt::Key_Escape) {
        finish(false);
        return;
    }
    QLineEdit::keyPressEvent(event);
}

void LabelEditor::focusOutEvent(QFocusEvent* event)
{
    QLineEdit::focusOutEvent(event);
    finish(true);
}

} // namespace paynter::widgets
