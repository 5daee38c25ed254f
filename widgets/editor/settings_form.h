#pragma once
// A kind's own settings (an experiment's "analysis" object) edited in a form built from the
// kind's description (core/kinds/setting_field.h), with no code per kind: a field per
// setting (a line for numbers, names and lists; a box for choices, booleans, experiments and
// outputs; a table for a list of records), its unit in the label, its default as the
// placeholder, its help as the tooltip. A field that does not read turns red as you type and
// is not applied; an empty field removes its key, so the default applies and the file keeps
// no value the user did not set. Keys the description does not list are left as they are.
#include "core/kinds/setting_field.h"
#include "core/util/diagnostic.h"

#include <QJsonObject>
#include <QWidget>

#include <map>

class QFormLayout;

namespace paynter::widgets {

class SettingsForm : public QWidget {
    Q_OBJECT

public:
    explicit SettingsForm(QWidget* parent = nullptr);

    // What the name fields offer: the project's other experiments and its outputs.
    struct Names {
        QStringList experiments;
        QStringList outputs;
    };

    // Rebuilds the fields for `fields` (when they differ from the ones shown) and fills them
    // from `analysis`.
    void setSettings(
        const std::vector<kinds::SettingField>& fields, const QJsonObject& analysis, const Names& names);
    // Marks the fields that `problems` are about ("...: analysis.KEY..."), with the messages
    // as their tooltips; a field not named is unmarked.
    void showProblems(const Diagnostics& problems);

    // The editor of setting `key` (object name "setting_KEY"); nullptr when there is none.
    QWidget* editor(const QString& key) const;
    bool isEmpty() const { return m_fields.empty(); }

Q_SIGNALS:
    // A field was committed with a value that reads: the whole settings object after it.
    void edited(const QJsonObject& analysis, const QString& key);

private:
    QWidget* makeEditor(const kinds::SettingField& field, const Names& names);
    QWidget* makeRecordsEditor(const kinds::SettingField& field);
    void fill(const kinds::SettingField& field, QWidget* editor);
    void commit(const QString& key, const QJsonValue& value);
    void commitRecords(const kinds::SettingField& field);

    QFormLayout* m_layout = nullptr;
    std::vector<kinds::SettingField> m_fields;
    std::map<QString, QWidget*> m_editors;
    std::map<QString, QString> m_helpTips; // the tooltip a field has when it has no problem
    QJsonObject m_analysis;
    bool m_filling = false;
};

} // namespace paynter::widgets
