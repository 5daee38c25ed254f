#include "widgets/editor/slider_mark.h"

#include "widgets/editor/slider_settings.h"

#include <QCoreApplication>
#include <QPainter>
#include <QPalette>
#include <QPixmap>

namespace paynter::widgets {

bool hasSliderFor(const Project& project, const QString& parameter)
{
    const std::vector<SliderSetting> sliders = slidersOf(project.ui);
    return std::any_of(
        sliders.begin(), sliders.end(), [&](const SliderSetting& s) { return s.parameter == parameter; });
}

QIcon sliderMarkIcon()
{
    // Drawn rather than shipped: a groove with a handle, in the palette's colours.
    static const QIcon icon = [] {
        QPixmap pixmap(16, 16);
        pixmap.fill(Qt::transparent);
        QPainter painter(&pixmap);
        painter.setRenderHint(QPainter::Antialiasing);
        const QPalette palette;
        painter.setPen(QPen(palette.color(QPalette::Text), 1.5));
        painter.drawLine(QPointF(1.5, 8), QPointF(14.5, 8));
        painter.setPen(QPen(palette.color(QPalette::Text), 1));
        painter.setBrush(palette.color(QPalette::Highlight));
        painter.drawRoundedRect(QRectF(8.5, 3.5, 4, 9), 1, 1);
        return QIcon(pixmap);
    }();
    return icon;
}

QString sliderMarkToolTip()
{
    return QCoreApplication::translate("SliderMark", "has a slider in the Sliders dock");
}

} // namespace paynter::widgets
