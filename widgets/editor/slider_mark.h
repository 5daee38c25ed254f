#pragma once
// The mark a parameter row carries while the parameter has a slider in the Sliders dock: a
// small slider glyph by its name and a tooltip, in the parameter table and in the Element
// panel alike, so that a value that is being varied live is seen where it is typed.
#include "core/model/project.h"

#include <QIcon>
#include <QString>

namespace paynter::widgets {

// Whether the project's ui section keeps a slider for `parameter` (as overrides name it).
bool hasSliderFor(const Project& project, const QString& parameter);
QIcon sliderMarkIcon();
QString sliderMarkToolTip(); // "has a slider in the Sliders dock"

} // namespace paynter::widgets
