#pragma once
// One setting of an experiment kind's "analysis" object, described as data: the editor
// builds its form from these, the documentation lists them, and the kind's reader warns
// about keys that are not among them.
#include <QString>
#include <QStringList>

#include <limits>
#include <vector>

namespace paynter::kinds {

enum class SettingType {
    Number, // a number; with `expression` also an expression over the parameter table ("f0/10")
    Integer,
    Boolean,
    Choice, // one of `choices`
    Text,
    TextList, // names: an array of strings (a single string is a list of one)
    NumberList, // an array of numbers
    Experiment, // the name of another experiment of the project (a study's child)
    Output, // the name of an output of the project
    Assignments, // an object {parameter name: expression}, as an experiment's "parameters"
    Records, // an array of objects, each with the fields `items`
    Input, // a signal source: a name, or {"name", "unit"}
    Inputs, // a list of Input
};

struct SettingField {
    QString key {};
    SettingType type = SettingType::Text;
    QString help {};
    QString
        defaultText {}; // what applies when the key is absent, as the user reads it ("200", "the child's")
    bool required = false;
    bool expression = false; // Number: an expression over the parameter table is allowed
    QString unit {}; // Number: the unit its value is in ("Hz", "s"); "" = none or stated by the help
    double minimum = -std::numeric_limits<double>::infinity();
    double maximum = std::numeric_limits<double>::infinity();
    QStringList choices {}; // Choice
    std::vector<SettingField> items {}; // Records: the fields of each record
};

// The keys of `fields`, in order.
QStringList settingKeys(const std::vector<SettingField>& fields);
// The field `key` of `fields`; nullptr when there is none.
const SettingField* findSetting(const std::vector<SettingField>& fields, const QString& key);
// The fields of each record of the Records field `key` (empty when there is none).
std::vector<SettingField> recordFields(const std::vector<SettingField>& fields, const QString& key);

} // namespace paynter::kinds
