#include "widgets/editor/messages_pane.h"

#include <QMouseEvent>
#include <QTextBlock>
#include <QTextBlockUserData>

namespace paynter::widgets {

namespace {

    // Rides on the text block, which owns it: the subject goes when the line goes (clear,
    // a block limit), so there is nothing to keep in step.
    class SubjectData : public QTextBlockUserData {
    public:
        explicit SubjectData(Subject subject)
            : subject(std::move(subject))
        {
        }
        const Subject subject;
    };

} // namespace

MessagesPane::MessagesPane(QWidget* parent)
    : QPlainTextEdit(parent)
{
    setReadOnly(true);
    setMouseTracking(true);
    viewport()->setMouseTracking(true);
    setToolTip(tr("Double-click an underlined message to show what it is about"));
}

void MessagesPane::appendLine(const QString& text)
{
    appendPlainText(text);
}

void MessagesPane::appendDiagnostic(const Diagnostic& diagnostic, const QString& indent)
{
    const int before = document()->blockCount();
    const bool wasEmpty = document()->isEmpty();
    appendPlainText(indent + diagnostic.toString());
    if (diagnostic.subject.kind == Subject::Kind::None)
        return;
    // The first append fills the empty first block instead of adding one.
    QTextBlock block = document()->findBlockByNumber(wasEmpty ? 0 : before);
    QTextCharFormat underlined;
    underlined.setFontUnderline(true);
    underlined.setUnderlineStyle(QTextCharFormat::DotLine);
    for (; block.isValid(); block = block.next()) {
        block.setUserData(new SubjectData(diagnostic.subject)); // the block owns it
        QTextCursor cursor(block);
        cursor.movePosition(QTextCursor::EndOfBlock, QTextCursor::KeepAnchor);
        cursor.mergeCharFormat(underlined);
    }
}

std::optional<Subject> MessagesPane::subjectAt(const QPoint& viewportPoint) const
{
    const QTextBlock block = cursorForPosition(viewportPoint).block();
    if (!blockBoundingGeometry(block).translated(contentOffset()).contains(viewportPoint))
        return std::nullopt; // below the last line
    if (const auto* data = dynamic_cast<const SubjectData*>(block.userData()))
        return data->subject;
    return std::nullopt;
}

void MessagesPane::mouseDoubleClickEvent(QMouseEvent* event)
{
    if (const auto subject = subjectAt(event->position().toPoint())) {
        event->accept();
        Q_EMIT subjectActivated(*subject);
        return;
    }
    QPlainTextEdit::mouseDoubleClickEvent(event);
}

void MessagesPane::mouseMoveEvent(QMouseEvent* event)
{
    viewport()->setCursor(subjectAt(event->position().toPoint()) ? Qt::PointingHandCursor : Qt::IBeamCursor);
    QPlainTextEdit::mouseMoveEvent(event);
}

} // namespace paynter::widgets
