#include "widgets/editor/experiments_panel.h"

#include "core/kinds/experiment_kinds.h"
#include "core/kinds/run_experiment.h"
#include "core/model/document.h"
#include "widgets/editor/experiment_commands.h"
#include "widgets/editor/settings_form.h"

#include <QAction>
#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMetaObject>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScopedValueRollback>
#include <QScrollArea>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <optional>

namespace paynter::widgets {

namespace {

    // Kinds whose analysis names one child experiment under "experiment".
    bool hasChild(const QString& kind)
    {
        const kinds::ExperimentKind* k = kinds::findExperimentKind(kind);
        return k && k->hasChildren && kinds::findSetting(k->settings, QStringLiteral("experiment"));
    }

    QString settingNumber(double v)
    {
        return QString::number(v, 'g', 12);
    }

    std::optional<double> readNumber(const QString& text)
    {
        bool ok = false;
        const double v = text.trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(v))
            return std::nullopt;
        return v;
    }

    void markValid(QWidget* field, bool valid)
    {
        field->setStyleSheet(valid ? QString() : QStringLiteral("background: #f8d0d0"));
        field->setProperty("invalid", !valid);
    }

    QString listText(const Experiment& e)
    {
        return QStringLiteral("%1  (%2)").arg(e.name, e.kind);
    }

} // namespace

QStringList ExperimentsPanel::kinds()
{
    return kinds::experimentKindNames();
}

ExperimentsPanel::ExperimentsPanel(QWidget* parent)
    : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(buildToolButtons());
    m_list = new QListWidget(this);
    m_list->setObjectName(QStringLiteral("experimentList"));
    m_list->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    layout->addWidget(m_list, 2);
    layout->addWidget(buildForm(), 3);
    connectListAndButtons();
    connectFormEdits();
    setDocument(nullptr, nullptr);
}

QHBoxLayout* ExperimentsPanel::buildToolButtons()
{
    auto* tools = new QHBoxLayout;
    auto button = [this, tools](const QString& text, const QString& name, const QString& tip) {
        auto* b = new QToolButton(this);
        b->setText(text);
        b->setObjectName(name);
        b->setToolTip(tip);
        tools->addWidget(b);
        return b;
    };
    m_new = button(tr("New"), QStringLiteral("newExperiment"), tr("Create an experiment of a chosen kind"));
    m_new->setPopupMode(QToolButton::InstantPopup);
    auto* kindsMenu = new QMenu(m_new); // the button owns it
    kindsMenu->setObjectName(QStringLiteral("experimentKinds"));
    for (const kinds::ExperimentKind& kind : kinds::experimentKinds()) {
        const QString name = kind.name;
        QAction* action = kindsMenu->addAction(
            QStringLiteral("%1  (%2)").arg(kind.title, name), this, [this, name] { create(name); });
        action->setToolTip(kind.description);
        action->setStatusTip(kind.description);
    }
    kindsMenu->setToolTipsVisible(true);
    m_new->setMenu(kindsMenu);
    m_duplicate
        = button(tr("Duplicate"), QStringLiteral("duplicateExperiment"), tr("Copy the selected experiment"));
    m_delete = button(tr("Delete"), QStringLiteral("deleteExperiment"), tr("Delete the selected experiment"));
    m_up = button(tr("Up"), QStringLiteral("experimentUp"), tr("Move the selected experiment up"));
    m_down = button(tr("Down"), QStringLiteral("experimentDown"), tr("Move the selected experiment down"));
    tools->addStretch(1);
    return tools;
}

QWidget* ExperimentsPanel::buildForm()
{
    // The form scrolls: a study's settings are longer than a dock is high.
    auto* scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("experimentFormScroll"));
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    m_form = new QWidget(scroll);
    auto* form = new QFormLayout(m_form);
    form->setContentsMargins(0, 0, 0, 0);
    auto line = [this](const QString& name) {
        auto* field = new QLineEdit(m_form);
        field->setObjectName(name);
        return field;
    };
    m_kind = new QLabel(m_form);
    m_kind->setObjectName(QStringLiteral("experimentKind"));
    form->addRow(tr("Kind"), m_kind);
    m_description = line(QStringLiteral("experimentDescription"));
    form->addRow(tr("Description"), m_description);
    m_start = line(QStringLiteral("experimentStart"));
    form->addRow(tr("Start [s]"), m_start);
    m_stop = line(QStringLiteral("experimentStop"));
    form->addRow(tr("Stop [s]"), m_stop);
    m_interval = line(QStringLiteral("experimentInterval"));
    form->addRow(tr("Output interval [s]"), m_interval);
    m_method = new QComboBox(m_form);
    m_method->setObjectName(QStringLiteral("experimentMethod"));
    for (SolverMethod m :
        { SolverMethod::Auto, SolverMethod::Exact, SolverMethod::Bdf, SolverMethod::Adams, SolverMethod::Rk4,
            SolverMethod::ArkodeEsdirk, SolverMethod::ArkodeSdirk, SolverMethod::ArkodeKvaerno })
        m_method->addItem(methodName(m));
    m_method->setToolTip(tr("auto: the exact solver for a linear model, CVODE BDF otherwise"));
    form->addRow(tr("Solver"), m_method);
    m_relTol = line(QStringLiteral("experimentRelTol"));
    form->addRow(tr("Relative tolerance"), m_relTol);
    m_absTol = line(QStringLiteral("experimentAbsTol"));
    form->addRow(tr("Absolute tolerance"), m_absTol);
    m_outputs = line(QStringLiteral("experimentOutputs"));
    m_outputs->setToolTip(tr("Output names separated by commas; empty = every output"));
    form->addRow(tr("Outputs"), m_outputs);
    m_model = line(QStringLiteral("experimentModel"));
    m_model->setToolTip(tr("The model to simulate; empty = the main graph"));
    form->addRow(tr("Model"), m_model);
    m_settings = new SettingsForm(m_form);
    m_settings->setObjectName(QStringLiteral("experimentSettings"));
    m_settingsTitle = new QLabel(tr("<b>Settings of the kind</b>"), m_form);
    form->addRow(m_settingsTitle);
    form->addRow(m_settings);
    m_problems = new QLabel(m_form);
    m_problems->setObjectName(QStringLiteral("experimentProblems"));
    m_problems->setWordWrap(true);
    m_problems->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(m_problems);
    m_analysis = new QPlainTextEdit(m_form);
    m_analysis->setObjectName(QStringLiteral("experimentAnalysis"));
    m_analysis->setToolTip(tr("The kind's own settings as a JSON object"));
    m_analysis->setMinimumHeight(90);
    form->addRow(tr("Settings (JSON)"), m_analysis);
    auto* applyRow = new QHBoxLayout;
    m_analysisStatus = new QLabel(m_form);
    m_analysisStatus->setObjectName(QStringLiteral("analysisStatus"));
    m_analysisStatus->setWordWrap(true);
    m_apply = new QPushButton(tr("Apply"), m_form);
    m_apply->setObjectName(QStringLiteral("applyAnalysis"));
    applyRow->addWidget(m_analysisStatus, 1);
    applyRow->addWidget(m_apply);
    form->addRow(QString(), applyRow);
    scroll->setWidget(m_form);
    return scroll;
}

void ExperimentsPanel::connectListAndButtons()
{
    connect(m_duplicate, &QToolButton::clicked, this, &ExperimentsPanel::duplicate);
    connect(m_delete, &QToolButton::clicked, this, &ExperimentsPanel::remove);
    connect(m_up, &QToolButton::clicked, this, [this] { moveCurrent(-1); });
    connect(m_down, &QToolButton::clicked, this, [this] { moveCurrent(1); });
    connect(m_list, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
        if (m_filling)
            return;
        m_current = item ? item->data(Qt::UserRole).toString() : QString();
        showForm();
        Q_EMIT currentExperimentChanged(m_current);
    });
    connect(m_list, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        if (m_filling)
            return;
        const QString oldName = item->data(Qt::UserRole).toString();
        QString newName = item->text().trimmed();
        // The item shows "name  (kind)" until it is edited; an edit may keep the suffix.
        if (const Experiment* e = m_document ? m_document->project().experiment(oldName) : nullptr)
            if (newName.endsWith(QStringLiteral("(%1)").arg(e->kind)))
                newName = newName.left(newName.size() - e->kind.size() - 2).trimmed();
        // Not while the list's editor commits: the rename rebuilds the list under it.
        QMetaObject::invokeMethod(
            this, [this, oldName, newName] { renamed(oldName, newName); }, Qt::QueuedConnection);
    });
}

void ExperimentsPanel::connectFormEdits()
{
    connect(m_description, &QLineEdit::editingFinished, this, [this] {
        const QString text = m_description->text();
        edit(
            tr("edit the description of %1").arg(m_current), [text](Experiment& e) { e.description = text; });
    });
    const auto numberField = [this](QLineEdit* field, double Experiment::*member, const QString& what) {
        connect(field, &QLineEdit::textEdited, this,
            [field](const QString& text) { markValid(field, readNumber(text).has_value()); });
        connect(field, &QLineEdit::editingFinished, this,
            [this, field, member, what] { commitNumber(field, member, what); });
    };
    numberField(m_start, &Experiment::start, tr("start"));
    numberField(m_stop, &Experiment::stop, tr("stop"));
    numberField(m_interval, &Experiment::outputInterval, tr("output interval"));
    const auto toleranceField
        = [this](QLineEdit* field, double SolverSettings::*tolerance, const QString& what) {
              connect(field, &QLineEdit::textEdited, this, [field](const QString& text) {
                  const auto v = readNumber(text);
                  markValid(field, v && *v > 0.0);
              });
              connect(field, &QLineEdit::editingFinished, this, [this, field, tolerance, what] {
                  const auto v = readNumber(field->text());
                  if (m_filling || !v || !(*v > 0.0))
                      return;
                  const double value = *v;
                  edit(tr("set the %1 of %2").arg(what, m_current),
                      [tolerance, value](Experiment& e) { e.solver.*tolerance = value; });
              });
          };
    toleranceField(m_relTol, &SolverSettings::relTol, tr("relative tolerance"));
    toleranceField(m_absTol, &SolverSettings::absTol, tr("absolute tolerance"));
    connect(m_method, &QComboBox::currentTextChanged, this, [this](const QString& name) {
        SolverMethod method {};
        if (m_filling || !methodFromName(name, method))
            return;
        edit(
            tr("set the solver of %1").arg(m_current), [method](Experiment& e) { e.solver.method = method; });
    });
    connect(m_outputs, &QLineEdit::editingFinished, this, [this] {
        QStringList outputs;
        for (const QString& part : m_outputs->text().split(QLatin1Char(','), Qt::SkipEmptyParts))
            if (!part.trimmed().isEmpty())
                outputs << part.trimmed();
        edit(tr("set the outputs of %1").arg(m_current), [outputs](Experiment& e) { e.outputs = outputs; });
    });
    connect(m_model, &QLineEdit::editingFinished, this, [this] {
        const QString model = m_model->text().trimmed();
        edit(tr("set the model of %1").arg(m_current), [model](Experiment& e) { e.model = model; });
    });
    connect(m_settings, &SettingsForm::edited, this, [this](const QJsonObject& analysis, const QString& key) {
        // Not while a table cell's editor commits: the edit refills the form under it.
        const QString experiment = m_current;
        QMetaObject::invokeMethod(
            this,
            [this, analysis, key, experiment] {
                if (experiment == m_current)
                    edit(tr("set %1 of %2").arg(key, experiment),
                        [analysis](Experiment& e) { e.analysis = analysis; });
            },
            Qt::QueuedConnection);
    });
    connect(m_analysis, &QPlainTextEdit::textChanged, this, &ExperimentsPanel::checkAnalysis);
    connect(m_apply, &QPushButton::clicked, this, &ExperimentsPanel::applyAnalysis);
}

void ExperimentsPanel::setDocument(Document* document, QUndoStack* undoStack)
{
    if (m_document)
        m_document->disconnect(this);
    m_document = document;
    m_undoStack = undoStack;
    m_current.clear();
    if (m_document) {
        connect(m_document, &Document::experimentsChanged, this, &ExperimentsPanel::rebuildList);
        if (!m_document->project().experiments.empty())
            m_current = m_document->project().experiments.front().name;
    }
    rebuildList();
}

QString ExperimentsPanel::currentExperiment() const
{
    return m_current;
}

void ExperimentsPanel::selectExperiment(const QString& name)
{
    for (int row = 0; row < m_list->count(); ++row)
        if (m_list->item(row)->data(Qt::UserRole).toString() == name) {
            m_list->setCurrentRow(row);
            return;
        }
}

const Experiment* ExperimentsPanel::current() const
{
    return m_document ? m_document->project().experiment(m_current) : nullptr;
}

void ExperimentsPanel::rebuildList()
{
    const int oldRow = m_list->currentRow();
    {
        const QScopedValueRollback filling(m_filling, true);
        m_list->clear();
        if (m_document)
            for (const Experiment& e : m_document->project().experiments) {
                auto* item = new QListWidgetItem(listText(e), m_list); // the list owns it
                item->setData(Qt::UserRole, e.name);
                item->setToolTip(e.description);
                item->setFlags(item->flags() | Qt::ItemIsEditable);
            }
        // The experiment shown stays selected; gone (deleted, or renamed by an undo), the
        // one at its place is.
        int row = -1;
        for (int r = 0; r < m_list->count(); ++r)
            if (m_list->item(r)->data(Qt::UserRole).toString() == m_current)
                row = r;
        if (row < 0 && m_list->count() > 0)
            row = std::clamp(oldRow, 0, m_list->count() - 1);
        m_list->setCurrentRow(row);
    }
    const QString before = m_current;
    m_current = m_list->currentItem() ? m_list->currentItem()->data(Qt::UserRole).toString() : QString();
    const bool any = m_document != nullptr;
    m_new->setEnabled(any);
    for (QToolButton* b : { m_duplicate, m_delete, m_up, m_down })
        b->setEnabled(any && !m_current.isEmpty());
    showForm();
    if (m_current != before)
        Q_EMIT currentExperimentChanged(m_current);
}

void ExperimentsPanel::showForm()
{
    const QScopedValueRollback filling(m_filling, true);
    const Experiment* e = current();
    m_form->setEnabled(e != nullptr);
    for (QLineEdit* field :
        { m_description, m_start, m_stop, m_interval, m_relTol, m_absTol, m_outputs, m_model })
        markValid(field, true);
    if (!e) {
        m_kind->clear();
        for (QLineEdit* field :
            { m_description, m_start, m_stop, m_interval, m_relTol, m_absTol, m_outputs, m_model })
            field->clear();
        m_settings->setSettings({}, {}, {});
        m_problems->clear();
        m_analysis->clear();
        m_analysisStatus->clear();
        return;
    }
    m_kind->setText(e->kind);
    m_description->setText(e->description);
    m_start->setText(settingNumber(e->start));
    m_stop->setText(settingNumber(e->stop));
    m_interval->setText(settingNumber(e->outputInterval));
    m_method->setCurrentText(methodName(e->solver.method));
    m_relTol->setText(settingNumber(e->solver.relTol));
    m_absTol->setText(settingNumber(e->solver.absTol));
    m_outputs->setText(e->outputs.join(QStringLiteral(", ")));
    m_model->setText(e->model);
    SettingsForm::Names names;
    for (const Experiment& other : m_document->project().experiments)
        if (other.name != e->name)
            names.experiments << other.name;
    for (const OutputSpec& output : m_document->project().outputs)
        names.outputs << output.name;
    const kinds::ExperimentKind* kind = kinds::findExperimentKind(e->kind);
    m_settings->setSettings(kind ? kind->settings : std::vector<kinds::SettingField> {}, e->analysis, names);
    m_settingsTitle->setVisible(!m_settings->isEmpty());
    showProblems(*e);
    m_analysis->setPlainText(QString::fromUtf8(QJsonDocument(e->analysis).toJson(QJsonDocument::Indented)));
    m_analysisStatus->clear();
    m_apply->setEnabled(false);
}

void ExperimentsPanel::showProblems(const Experiment& experiment)
{
    // What a run would refuse, found without running: the fields it is about turn red.
    const QString folder
        = m_document->filePath().isEmpty() ? QString() : QFileInfo(m_document->filePath()).absolutePath();
    const Diagnostics problems = checkExperiment(
        kinds::RunContext { m_document->project(), {}, nullptr, folder, nullptr }, experiment);
    m_settings->showProblems(problems);
    QStringList lines;
    for (const Diagnostic& d : problems) {
        const bool here = d.subject.kind == Subject::Kind::Experiment && d.subject.name == experiment.name;
        const QString where = here ? d.subject.part : d.location;
        const QString text = (where.isEmpty() ? QString() : where + QStringLiteral(": ")) + d.message;
        lines << (d.severity == Severity::Error ? QStringLiteral("<span style='color:#b00000'>%1</span>")
                                                : QStringLiteral("<span style='color:#806000'>%1</span>"))
                     .arg(text.toHtmlEscaped());
    }
    m_problems->setText(lines.join(QStringLiteral("<br>")));
    m_problems->setVisible(!lines.isEmpty());
}

void ExperimentsPanel::push(std::vector<Experiment> after, const QString& text)
{
    if (!m_document || !m_undoStack)
        return;
    m_undoStack->push(new SetExperimentsCommand(*m_document, std::move(after), text)); // the stack owns it
}

void ExperimentsPanel::edit(const QString& text, const std::function<void(Experiment&)>& change)
{
    if (m_filling || !current())
        return;
    push(withExperiment(m_document->project().experiments, m_current, change), text);
}

void ExperimentsPanel::commitNumber(QLineEdit* field, double Experiment::*member, const QString& what)
{
    const auto v = readNumber(field->text());
    if (m_filling || !v)
        return;
    const double value = *v;
    edit(tr("set the %1 of %2").arg(what, m_current), [member, value](Experiment& e) { e.*member = value; });
}

void ExperimentsPanel::create(const QString& kind)
{
    if (!m_document)
        return;
    std::vector<Experiment> experiments = m_document->project().experiments;
    Experiment e;
    e.kind = kind;
    e.name
        = freeExperimentName(experiments, kind == QLatin1String("transient") ? QStringLiteral("run") : kind);
    // A study starts on the selected experiment (or the first one) as its child.
    if (hasChild(kind)) {
        QString child = m_current;
        if (child.isEmpty() && !experiments.empty())
            child = experiments.front().name;
        if (!child.isEmpty())
            e.analysis.insert(QStringLiteral("experiment"), child);
    }
    const QString name = e.name;
    experiments.push_back(std::move(e));
    m_current = name;
    push(std::move(experiments), tr("create experiment %1").arg(name));
}

void ExperimentsPanel::duplicate()
{
    const Experiment* e = current();
    if (!e)
        return;
    std::vector<Experiment> experiments = m_document->project().experiments;
    Experiment copy = *e;
    copy.name = freeExperimentName(experiments, e->name + QStringLiteral("-copy"));
    const auto at = std::find_if(
        experiments.begin(), experiments.end(), [&](const Experiment& x) { return x.name == e->name; });
    const QString name = copy.name;
    experiments.insert(at + 1, std::move(copy));
    m_current = name;
    push(std::move(experiments), tr("duplicate experiment %1").arg(m_current));
}

void ExperimentsPanel::remove()
{
    if (!current())
        return;
    std::vector<Experiment> experiments = m_document->project().experiments;
    const QString name = m_current;
    std::erase_if(experiments, [&](const Experiment& x) { return x.name == name; });
    push(std::move(experiments), tr("delete experiment %1").arg(name));
}

void ExperimentsPanel::moveCurrent(int by)
{
    if (!current())
        return;
    std::vector<Experiment> experiments = m_document->project().experiments;
    const auto at = std::find_if(
        experiments.begin(), experiments.end(), [&](const Experiment& x) { return x.name == m_current; });
    const auto index = at - experiments.begin();
    const auto target = index + by;
    if (target < 0 || target >= static_cast<std::ptrdiff_t>(experiments.size()))
        return;
    std::swap(experiments[static_cast<std::size_t>(index)], experiments[static_cast<std::size_t>(target)]);
    push(std::move(experiments), tr("move experiment %1").arg(m_current));
}

void ExperimentsPanel::renamed(const QString& oldName, const QString& newName)
{
    if (!m_document || newName == oldName)
        return;
    const bool taken = m_document->project().experiment(newName) != nullptr;
    if (newName.isEmpty() || taken) {
        rebuildList(); // refused: the list shows the old name again
        return;
    }
    // Studies that ran the old name run the new one.
    std::vector<Experiment> experiments = m_document->project().experiments;
    for (Experiment& e : experiments) {
        if (e.name == oldName)
            e.name = newName;
        if (e.analysis.value(QStringLiteral("experiment")).toString() == oldName)
            e.analysis.insert(QStringLiteral("experiment"), newName);
        // A workspace names one child per axis.
        if (e.analysis.value(QStringLiteral("axes")).isArray()) {
            QJsonArray axes = e.analysis.value(QStringLiteral("axes")).toArray();
            for (qsizetype i = 0; i < axes.size(); ++i) {
                QJsonObject axis = axes[i].toObject();
                if (axis.value(QStringLiteral("experiment")).toString() == oldName) {
                    axis.insert(QStringLiteral("experiment"), newName);
                    axes[i] = axis;
                }
            }
            e.analysis.insert(QStringLiteral("axes"), axes);
        }
    }
    m_current = newName;
    push(std::move(experiments), tr("rename experiment %1 to %2").arg(oldName, newName));
}

void ExperimentsPanel::checkAnalysis()
{
    if (m_filling)
        return;
    QJsonParseError error {};
    const QJsonDocument parsed = QJsonDocument::fromJson(m_analysis->toPlainText().toUtf8(), &error);
    const bool valid = error.error == QJsonParseError::NoError && parsed.isObject();
    if (error.error != QJsonParseError::NoError) {
        // The line of the offset, for the message.
        const QString text = m_analysis->toPlainText().left(error.offset);
        m_analysisStatus->setText(
            tr("line %1: %2").arg(text.count(QLatin1Char('\n')) + 1).arg(error.errorString()));
    } else if (!parsed.isObject()) {
        m_analysisStatus->setText(tr("the settings must be a JSON object { ... }"));
    } else {
        m_analysisStatus->setText(tr("valid; Apply to use it"));
    }
    markValid(m_analysis, valid);
    m_apply->setEnabled(valid);
}

void ExperimentsPanel::applyAnalysis()
{
    const QJsonDocument parsed = QJsonDocument::fromJson(m_analysis->toPlainText().toUtf8());
    if (!parsed.isObject())
        return;
    const QJsonObject analysis = parsed.object();
    edit(tr("edit the settings of %1").arg(m_current), [analysis](Experiment& e) { e.analysis = analysis; });
    m_apply->setEnabled(false);
}

} // namespace paynter::widgets
