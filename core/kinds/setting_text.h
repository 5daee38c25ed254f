#pragma once
// A setting's value as the text a form shows and the user types, and back: "0, 5, 10" for
// a list of numbers, "force [N]" for an input with a unit, "k = 50; m = 2" for assignments.
// An empty text is an absent key (the default applies).
#include "core/kinds/setting_field.h"

#include <QJsonValue>

#include <optional>

namespace paynter::kinds {

QString settingText(const SettingField& field, const QJsonValue& value);

struct ParsedSetting {
    QJsonValue value = QJsonValue::Undefined; // Undefined: remove the key
    QString problem; // not empty: the text is not a value of the field
    bool ok() const { return problem.isEmpty(); }
};

ParsedSetting parseSetting(const SettingField& field, const QString& text);

} // namespace paynter::kinds
