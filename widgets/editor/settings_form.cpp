#include "widgets/editor/settings_form.h"

#include "core/kinds/setting_text.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QScopedValueRollback>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

namespace paynter::widgets {

namespace {

    using kinds::SettingField;
    using kinds::SettingType;

    const char* const kInvalid = "background: #f8d0d0";

    bool isChoiceBox(SettingType type)
    {
        return type == SettingType::Boolean || type == SettingType::Choice || type == SettingType::Experiment
            || type == SettingType::Output;
    }

    QString label(const SettingField& field)
    {
        QString text = field.key;
        if (!field.unit.isEmpty())
            text += QStringLiteral(" [%1]").arg(field.unit);
        return field.required ? text + QStringLiteral(" *") : text;
    }

    QString helpTip(const SettingField& field)
    {
        QString tip = field.help;
        if (field.required)
            tip += QStringLiteral("\nRequired.");
        else if (!field.defaultText.isEmpty())
            tip += QStringLiteral("\nDefault: %1.").arg(field.defaultText);
        if (field.type == SettingType::Number && field.expression)
            tip += QStringLiteral("\nA number or an expression over the parameter table.");
        if (field.type == SettingType::TextList || field.type == SettingType::NumberList
            || field.type == SettingType::Inputs)
            tip += QStringLiteral("\nSeparate the entries by commas.");
        if (field.type == SettingType::Assignments)
            tip += QStringLiteral("\nname = expression, separated by ';'.");
        if (field.type == SettingType::Input || field.type == SettingType::Inputs)
            tip += QStringLiteral("\nA unit in brackets labels |H|: force [N].");
        return tip;
    }

    QString placeholder(const SettingField& field)
    {
        if (field.required)
            return QStringLiteral("required");
        return field.defaultText.isEmpty() ? QString() : QStringLiteral("default: %1").arg(field.defaultText);
    }

    void mark(QWidget* editor, const QString& problem, const QString& help)
    {
        editor->setStyleSheet(problem.isEmpty() ? QString() : QString::fromLatin1(kInvalid));
        editor->setProperty("invalid", !problem.isEmpty());
        editor->setToolTip(problem.isEmpty() ? help : problem + QStringLiteral("\n\n") + help);
    }

    // The setting a path in an experiment is about: "analysis.parameters[0].from" gives
    // key "parameters", row 0 and item "from".
    struct SettingPlace {
        QString key;
        int row = -1;
        QString item;
    };

    // The setting a problem of the shown experiment is about, from its path in the experiment.
    std::optional<SettingPlace> placeOf(const Subject& about)
    {
        if (about.kind != Subject::Kind::Experiment)
            return std::nullopt;
        const QString& location = about.part;
        static const QRegularExpression pattern(
            QStringLiteral(R"(analysis\.([A-Za-z0-9_]+)(?:\[(\d+)\](?:\.([A-Za-z0-9_]+))?)?)"));
        const auto match = pattern.match(location);
        if (!match.hasMatch())
            return std::nullopt;
        SettingPlace subject;
        subject.key = match.captured(1);
        if (match.hasCaptured(2))
            subject.row = match.captured(2).toInt();
        if (match.hasCaptured(3))
            subject.item = match.captured(3);
        return subject;
    }

} // namespace

SettingsForm::SettingsForm(QWidget* parent)
    : QWidget(parent)
{
    m_layout = new QFormLayout(this);
    m_layout->setContentsMargins(0, 0, 0, 0);
}

QWidget* SettingsForm::editor(const QString& key) const
{
    const auto it = m_editors.find(key);
    return it == m_editors.end() ? nullptr : it->second;
}

void SettingsForm::setSettings(
    const std::vector<kinds::SettingField>& fields, const QJsonObject& analysis, const Names& names)
{
    const QScopedValueRollback filling(m_filling, true);
    m_analysis = analysis;
    const bool sameFields = kinds::settingKeys(fields) == kinds::settingKeys(m_fields);
    if (!sameFields) {
        while (m_layout->rowCount() > 0)
            m_layout->removeRow(0);
        m_editors.clear();
        m_helpTips.clear();
        m_fields = fields;
    }
    for (const SettingField& field : m_fields) {
        QWidget* editor = sameFields ? m_editors.at(field.key) : nullptr;
        if (!editor) {
            editor = makeEditor(field, names);
            editor->setObjectName(QStringLiteral("setting_") + field.key);
            m_editors[field.key] = editor;
            m_helpTips[field.key] = helpTip(field);
            auto* caption = new QLabel(label(field), this);
            caption->setToolTip(m_helpTips[field.key]);
            m_layout->addRow(caption, editor);
        } else if (auto* box = qobject_cast<QComboBox*>(editor);
                   box && (field.type == SettingType::Experiment || field.type == SettingType::Output)) {
            // The names offered follow the project.
            const QStringList& offered
                = field.type == SettingType::Experiment ? names.experiments : names.outputs;
            while (box->count() > 1)
                box->removeItem(1);
            for (const QString& name : offered)
                box->addItem(name, name);
        }
        mark(editor, {}, m_helpTips[field.key]);
        fill(field, editor);
    }
}

QWidget* SettingsForm::makeEditor(const SettingField& field, const Names& names)
{
    if (field.type == SettingType::Records)
        return makeRecordsEditor(field);
    if (isChoiceBox(field.type)) {
        auto* box = new QComboBox(this);
        const QString absent = field.defaultText.isEmpty()
            ? QStringLiteral("(none)")
            : QStringLiteral("(default: %1)").arg(field.defaultText);
        box->addItem(field.required ? QStringLiteral("(choose)") : absent, QString());
        QStringList values = field.choices;
        if (field.type == SettingType::Boolean)
            values = { QStringLiteral("true"), QStringLiteral("false") };
        else if (field.type == SettingType::Experiment)
            values = names.experiments;
        else if (field.type == SettingType::Output)
            values = names.outputs;
        for (const QString& value : values)
            box->addItem(value, value);
        connect(box, &QComboBox::activated, this, [this, field, box](int index) {
            const auto parsed = kinds::parseSetting(field, box->itemData(index).toString());
            mark(box, parsed.problem, m_helpTips[field.key]);
            if (parsed.ok())
                commit(field.key, parsed.value);
        });
        return box;
    }
    auto* line = new QLineEdit(this);
    line->setPlaceholderText(placeholder(field));
    connect(line, &QLineEdit::textEdited, this, [this, field, line](const QString& text) {
        mark(line, kinds::parseSetting(field, text).problem, m_helpTips[field.key]);
    });
    connect(line, &QLineEdit::editingFinished, this, [this, field, line] {
        if (m_filling)
            return;
        const auto parsed = kinds::parseSetting(field, line->text());
        mark(line, parsed.problem, m_helpTips[field.key]);
        if (parsed.ok() && parsed.value != m_analysis.value(field.key))
            commit(field.key, parsed.value);
    });
    return line;
}

QWidget* SettingsForm::makeRecordsEditor(const SettingField& field)
{
    auto* box = new QWidget(this);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* table = new QTableWidget(0, static_cast<int>(field.items.size()), box);
    table->setObjectName(QStringLiteral("records"));
    QStringList headers;
    for (const SettingField& item : field.items)
        headers << label(item);
    table->setHorizontalHeaderLabels(headers);
    for (int c = 0; c < static_cast<int>(field.items.size()); ++c)
        table->horizontalHeaderItem(c)->setToolTip(helpTip(field.items[static_cast<std::size_t>(c)]));
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table->verticalHeader()->setDefaultSectionSize(table->fontMetrics().height() + 6);
    table->setMinimumHeight(table->fontMetrics().height() * 5);
    layout->addWidget(table);
    auto* buttons = new QHBoxLayout;
    auto* add = new QToolButton(box);
    add->setText(tr("Add"));
    add->setObjectName(QStringLiteral("addRecord"));
    auto* remove = new QToolButton(box);
    remove->setText(tr("Remove"));
    remove->setObjectName(QStringLiteral("removeRecord"));
    buttons->addWidget(add);
    buttons->addWidget(remove);
    buttons->addStretch(1);
    layout->addLayout(buttons);
    connect(add, &QToolButton::clicked, this, [this, field, table] {
        const QScopedValueRollback filling(m_filling, true); // an empty row is no edit yet
        const int row = table->rowCount();
        table->insertRow(row);
        for (int c = 0; c < table->columnCount(); ++c) {
            auto* cell = new QTableWidgetItem; // the table owns it
            cell->setToolTip(helpTip(field.items[static_cast<std::size_t>(c)]));
            table->setItem(row, c, cell);
        }
        table->setCurrentCell(row, 0);
    });
    connect(remove, &QToolButton::clicked, this, [this, field, table] {
        const int row = table->currentRow();
        if (row < 0)
            return;
        table->removeRow(row);
        commitRecords(field);
    });
    connect(table, &QTableWidget::cellChanged, this, [this, field] {
        if (!m_filling)
            commitRecords(field);
    });
    return box;
}

void SettingsForm::fill(const SettingField& field, QWidget* editor)
{
    const QJsonValue value = m_analysis.value(field.key);
    if (auto* line = qobject_cast<QLineEdit*>(editor)) {
        line->setText(kinds::settingText(field, value));
        return;
    }
    if (auto* box = qobject_cast<QComboBox*>(editor)) {
        const QString text = kinds::settingText(field, value);
        int index = box->findData(text);
        if (index < 0) { // a value the box does not offer (a misspelt child): shown, and marked by the check
            box->addItem(text, text);
            index = box->count() - 1;
        }
        box->setCurrentIndex(index);
        return;
    }
    auto* table = editor->findChild<QTableWidget*>(QStringLiteral("records"));
    const QJsonArray records = value.toArray();
    table->setRowCount(static_cast<int>(records.size()));
    for (int r = 0; r < static_cast<int>(records.size()); ++r)
        for (int c = 0; c < static_cast<int>(field.items.size()); ++c) {
            const SettingField& item = field.items[static_cast<std::size_t>(c)];
            auto* cell = new QTableWidgetItem(
                kinds::settingText(item, records[r].toObject().value(item.key))); // the table owns it
            cell->setToolTip(helpTip(item));
            table->setItem(r, c, cell);
        }
}

void SettingsForm::commitRecords(const SettingField& field)
{
    auto* table = editor(field.key)->findChild<QTableWidget*>(QStringLiteral("records"));
    const QJsonArray before = m_analysis.value(field.key).toArray();
    QJsonArray records;
    bool valid = true;
    {
        const QScopedValueRollback filling(m_filling, true); // colouring a cell is no edit
        for (int r = 0; r < table->rowCount(); ++r) {
            // Keys a record has that the description does not list are kept.
            QJsonObject record = r < before.size() ? before[r].toObject() : QJsonObject();
            bool empty = true;
            for (int c = 0; c < table->columnCount(); ++c) {
                const SettingField& item = field.items[static_cast<std::size_t>(c)];
                QTableWidgetItem* cell = table->item(r, c);
                const QString text = cell ? cell->text() : QString();
                empty = empty && text.trimmed().isEmpty();
                kinds::SettingField optional
                    = item; // a record's required item is checked by the kind's reader
                optional.required = false;
                const auto parsed = kinds::parseSetting(optional, text);
                if (cell) {
                    cell->setBackground(parsed.ok() ? QBrush() : QBrush(QColor(0xf8, 0xd0, 0xd0)));
                    cell->setToolTip(parsed.ok() ? helpTip(item) : parsed.problem);
                }
                valid = valid && parsed.ok();
                if (parsed.value.isUndefined())
                    record.remove(item.key);
                else
                    record.insert(item.key, parsed.value);
            }
            if (!empty)
                records.append(record);
        }
    }
    if (valid)
        commit(field.key,
            records.isEmpty() && !m_analysis.contains(field.key) ? QJsonValue(QJsonValue::Undefined)
                                                                 : QJsonValue(records));
}

void SettingsForm::commit(const QString& key, const QJsonValue& value)
{
    if (m_filling)
        return;
    QJsonObject after = m_analysis;
    if (value.isUndefined())
        after.remove(key);
    else
        after.insert(key, value);
    if (after == m_analysis)
        return;
    m_analysis = after;
    Q_EMIT edited(after, key);
}

void SettingsForm::showProblems(const Diagnostics& problems)
{
    std::map<QString, QStringList> byKey;
    std::map<QString, std::vector<std::pair<SettingPlace, QString>>> cells;
    for (const Diagnostic& d : problems) {
        const auto subject = placeOf(d.subject);
        if (!subject || !m_editors.count(subject->key))
            continue;
        byKey[subject->key] << d.message;
        if (subject->row >= 0)
            cells[subject->key].emplace_back(*subject, d.message);
    }
    for (const SettingField& field : m_fields) {
        QWidget* editor = m_editors.at(field.key);
        const auto found = byKey.find(field.key);
        const QString problem = found == byKey.end() ? QString() : found->second.join(QLatin1Char('\n'));
        auto* table = field.type == SettingType::Records
            ? editor->findChild<QTableWidget*>(QStringLiteral("records"))
            : nullptr;
        if (!table) {
            mark(editor, problem, m_helpTips[field.key]);
            continue;
        }
        // A table is framed, and the cells the problems name are coloured below.
        table->setStyleSheet(
            problem.isEmpty() ? QString() : QStringLiteral("QTableWidget { border: 1px solid #c00000; }"));
        editor->setProperty("invalid", !problem.isEmpty());
        table->setToolTip(problem);
        const QScopedValueRollback filling(m_filling, true); // colouring a cell is no edit
        for (const auto& [subject, message] : cells[field.key]) {
            int column = 0;
            for (int c = 0; c < static_cast<int>(field.items.size()); ++c)
                if (field.items[static_cast<std::size_t>(c)].key == subject.item)
                    column = c;
            if (subject.row >= table->rowCount())
                continue;
            if (!table->item(subject.row, column))
                table->setItem(subject.row, column, new QTableWidgetItem); // the table owns it
            table->item(subject.row, column)->setBackground(QColor(0xf8, 0xd0, 0xd0));
            table->item(subject.row, column)->setToolTip(message);
        }
    }
}

} // namespace paynter::widgets
