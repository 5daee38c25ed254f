#pragma once
// The Messages dock: what runs, checks and edits report, one line per message. A line from a
// diagnostic about a thing of the project (an element, a bond, a parameter, an output, an
// experiment's setting) keeps that subject; double-clicking the line emits it, so the window
// shows the thing (selects the element, the parameter's row, the experiment).
#include "core/util/diagnostic.h"

#include <QPlainTextEdit>

#include <optional>

namespace paynter::widgets {

class MessagesPane : public QPlainTextEdit {
    Q_OBJECT
public:
    explicit MessagesPane(QWidget* parent = nullptr);

    void appendLine(const QString& text);
    // "  location: message", underlined where the subject can be shown.
    void appendDiagnostic(const Diagnostic& diagnostic, const QString& indent = QStringLiteral("  "));

    // The subject of the line at a point of the viewport, if it has one.
    std::optional<Subject> subjectAt(const QPoint& viewportPoint) const;

Q_SIGNALS:
    void subjectActivated(const paynter::Subject& subject);

protected:
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
};

} // namespace paynter::widgets
