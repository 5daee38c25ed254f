#include "core/kinds/setting_field.h"

namespace paynter::kinds {

QStringList settingKeys(const std::vector<SettingField>& fields)
{
    QStringList keys;
    for (const SettingField& field : fields)
        keys << field.key;
    return keys;
}

const SettingField* findSetting(const std::vector<SettingField>& fields, const QString& key)
{
    for (const SettingField& field : fields)
        if (field.key == key)
            return &field;
    return nullptr;
}

std::vector<SettingField> recordFields(const std::vector<SettingField>& fields, const QString& key)
{
    const SettingField* field = findSetting(fields, key);
    return field ? field->items : std::vector<SettingField> {};
}

} // namespace paynter::kinds
