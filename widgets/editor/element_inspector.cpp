#include "widgets/editor/element_inspector.h"

#include "core/experiment/compiled_model.h"
#include "core/model/domain.h"
#include "widgets/editor/element_commands.h"

#include <QComboBox>
#include <QEvent>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QSignalBlocker>

namespace paynter::widgets {

namespace {

    bool takesLaw(ElementKind kind)
    {
        return kind == ElementKind::C || kind == ElementKind::I || kind == ElementKind::R;
    }

    QString linearLaw(ElementKind kind)
    {
        return kind == ElementKind::C ? QStringLiteral("e = q/C")
            : kind == ElementKind::I  ? QStringLiteral("f = p/I")
                                      : QStringLiteral("e = R*f");
    }

    // A stated domain on one side; the other power elements take theirs from the graph.
    bool takesDomain(ElementKind kind)
    {
        return !isSignalBlock(kind) && !isSubmodelInstance(kind) && !isTwoPort(kind);
    }

    // The sensor's "of" choices: the elements that have power ports, and the named bonds.
    QStringList measurables(const Graph& graph)
    {
        QStringList names;
        for (const auto& [id, e] : graph.elements)
            if (!isSignalBlock(e.kind))
                names << e.name;
        for (const auto& [id, b] : graph.bonds)
            if (!b.name.isEmpty())
                names << b.name;
        names.sort();
        return names;
    }

    void setChoice(QComboBox* box, const QString& value)
    {
        const QSignalBlocker blocker(box);
        const int index = box->findData(value);
        if (index >= 0)
            box->setCurrentIndex(index);
        else if (box->isEditable())
            box->setEditText(value);
        else { // a value the file has but no item names: shown as it is, kept until changed
            box->addItem(value, value);
            box->setCurrentIndex(box->count() - 1);
        }
    }

} // namespace

ElementInspector::ElementInspector(QWidget* parent)
    : QWidget(parent)
{
    m_form = new QFormLayout(this);
    m_form->setContentsMargins(0, 0, 0, 0);
    m_form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    m_kind = new QLabel(this);
    m_kind->setObjectName(QStringLiteral("elementKind"));
    m_form->addRow(tr("Kind"), m_kind);

    m_law = new QLineEdit(this);
    m_law->setObjectName(QStringLiteral("elementLaw"));
    m_law->setToolTip(tr("A nonlinear constitutive law in the port variables e, f, q, p and the "
                         "parameters, e.g. e = q/C + a*q^3. Empty: the linear law"));
    connect(m_law, &QLineEdit::editingFinished, this, &ElementInspector::commitLaw);
    m_form->addRow(tr("Law"), m_law);
    m_lawProblem = new QLabel(this);
    m_lawProblem->setObjectName(QStringLiteral("elementLawProblem"));
    // One line, cut at the panel's edge (the whole message in its tool tip): a word-wrapped
    // label in a QFormLayout whose rows are hidden and shown gets no height (Qt 6.4).
    m_lawProblem->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_lawProblem->setStyleSheet(QStringLiteral("color: #c0392b"));
    m_form->addRow(QString(), m_lawProblem);

    m_sensorOf = new QComboBox(this);
    m_sensorOf->setObjectName(QStringLiteral("sensorOf"));
    m_sensorOf->setEditable(true); // a port ("TF1.p2") may be typed too
    m_sensorOf->setToolTip(tr("What the sensor measures: an element, a named bond or a port (TF1.p2)"));
    connect(m_sensorOf->lineEdit(), &QLineEdit::editingFinished, this,
        [this] { commit(ElementText::Setting, m_sensorOf->currentText().trimmed(), QStringLiteral("of")); });
    connect(m_sensorOf, &QComboBox::activated, this,
        [this] { commit(ElementText::Setting, m_sensorOf->currentText().trimmed(), QStringLiteral("of")); });
    m_form->addRow(tr("Measures"), m_sensorOf);
    m_sensorQuantity = new QComboBox(this);
    m_sensorQuantity->setObjectName(QStringLiteral("sensorQuantity"));
    for (const QString& q : { QStringLiteral("effort"), QStringLiteral("flow"), QStringLiteral("state"),
             QStringLiteral("effort_integral"), QStringLiteral("flow_integral") })
        m_sensorQuantity->addItem(q, q);
    connect(m_sensorQuantity, &QComboBox::activated, this, [this] {
        commit(ElementText::Setting, m_sensorQuantity->currentData().toString(), QStringLiteral("quantity"));
    });
    m_form->addRow(tr("Quantity"), m_sensorQuantity);

    m_signs = new QLineEdit(this);
    m_signs->setObjectName(QStringLiteral("sumSigns"));
    m_signs->setToolTip(tr("One + or - per input, in the order of the inputs (empty: all +)"));
    connect(m_signs, &QLineEdit::editingFinished, this,
        [this] { commit(ElementText::Setting, m_signs->text().trimmed(), QStringLiteral("signs")); });
    m_form->addRow(tr("Signs"), m_signs);

    m_chirpMode = new QComboBox(this);
    m_chirpMode->setObjectName(QStringLiteral("chirpMode"));
    m_chirpMode->addItem(tr("linear"), QString()); // the default, not written to the file
    m_chirpMode->addItem(tr("log"), QStringLiteral("log"));
    connect(m_chirpMode, &QComboBox::activated, this, [this] {
        commit(ElementText::Setting, m_chirpMode->currentData().toString(), QStringLiteral("mode"));
    });
    m_form->addRow(tr("Sweep"), m_chirpMode);

    m_domain = domainBox(QStringLiteral("elementDomain"), QStringLiteral("domain"));
    m_form->addRow(tr("Domain"), m_domain);
    m_domain1 = domainBox(QStringLiteral("elementDomain1"), QStringLiteral("domain1"));
    m_form->addRow(tr("Domain p1"), m_domain1);
    m_domain2 = domainBox(QStringLiteral("elementDomain2"), QStringLiteral("domain2"));
    m_form->addRow(tr("Domain p2"), m_domain2);

    m_port = new QLineEdit(this);
    m_port->setObjectName(QStringLiteral("definitionPort"));
    m_port->setToolTip(tr("The definition's port that leads here; a new name is given to every "
                          "instance's bonds and signals at it"));
    connect(m_port, &QLineEdit::editingFinished, this, [this] {
        const QString typed = m_port->text().trimmed();
        if (!m_portName.isEmpty() && !typed.isEmpty() && typed != m_portName)
            Q_EMIT portRenameRequested(m_portName, typed);
    });
    m_form->addRow(tr("Port"), m_port);

    m_notes = new QPlainTextEdit(this);
    m_notes->setObjectName(QStringLiteral("elementNotes"));
    m_notes->setPlaceholderText(tr("Notes: a source, an assumption (no effect on the equations)"));
    m_notes->setTabChangesFocus(true);
    m_notes->setMaximumHeight(m_notes->fontMetrics().lineSpacing() * 5);
    m_notes->installEventFilter(this);
    m_form->addRow(tr("Notes"), m_notes);
    refresh();
}

QComboBox* ElementInspector::domainBox(const QString& objectName, const QString& key)
{
    auto* box = new QComboBox(this);
    box->setObjectName(objectName);
    box->setToolTip(tr("The physical domain of the bonds here. Not stated: it follows from the "
                       "junctions' other elements and the units of the parameters"));
    box->addItem(tr("(not stated)"), QString());
    for (const QString& name : domainNames())
        box->addItem(name, name);
    connect(box, &QComboBox::activated, this,
        [this, box, key] { commit(ElementText::Setting, box->currentData().toString(), key); });
    return box;
}

void ElementInspector::showPort(const QString& port)
{
    m_portName = port;
    m_port->setText(port);
    m_form->setRowVisible(m_port, element() && !port.isEmpty());
    m_port->setEnabled(!m_readOnly);
}

void ElementInspector::showElement(Document* document, QUndoStack* undoStack, ElementId id, bool readOnly)
{
    commitPendingEdits(); // typed into the element shown so far
    disconnect(m_changed);
    m_document = document;
    m_undoStack = undoStack;
    m_element = id;
    m_readOnly = readOnly;
    m_lawProblem->clear();
    m_portName.clear();
    if (document)
        m_changed = connect(
            document, &Document::elementChanged, this, [this](ElementId changed, ElementChange change) {
                if (changed != m_element)
                    return;
                if (change == ElementChange::Law) // an undo, or an edit elsewhere: the message follows
                    checkLaw();
                else
                    refresh();
            });
    refresh();
}

const Element* ElementInspector::element() const
{
    return m_document && m_element.valid() ? m_document->project().graph.element(m_element) : nullptr;
}

void ElementInspector::refresh()
{
    const Element* e = element();
    const ElementKind kind = e ? e->kind : ElementKind::OneJunction;
    const auto show = [this, e](QWidget* field, bool visible) {
        m_form->setRowVisible(field, e && visible);
        field->setEnabled(!m_readOnly);
    };
    m_form->setRowVisible(m_kind, e != nullptr);
    if (e)
        m_kind->setText(isSubmodelInstance(kind)
                ? tr("instance of %1")
                      .arg(e->settings.value(kLibrarySetting, e->settings.value(kDefinitionSetting)))
                : kindInfo(kind).displayName);

    show(m_law, takesLaw(kind));
    m_form->setRowVisible(m_lawProblem, e && takesLaw(kind) && !m_lawProblem->text().isEmpty());
    if (e && takesLaw(kind) && !m_law->hasFocus()) {
        m_law->setText(e->law);
        m_law->setPlaceholderText(tr("linear: %1").arg(linearLaw(kind)));
    }

    const bool sensor = kind == ElementKind::Sensor;
    show(m_sensorOf, sensor);
    show(m_sensorQuantity, sensor);
    if (e && sensor) {
        const QSignalBlocker blocker(m_sensorOf);
        m_sensorOf->clear();
        for (const QString& name : measurables(m_document->project().graph))
            m_sensorOf->addItem(name, name);
        setChoice(m_sensorOf, e->settings.value(QStringLiteral("of")));
        setChoice(m_sensorQuantity, e->settings.value(QStringLiteral("quantity")));
    }
    show(m_signs, kind == ElementKind::Sum);
    if (e && kind == ElementKind::Sum && !m_signs->hasFocus())
        m_signs->setText(e->settings.value(QStringLiteral("signs")));
    show(m_chirpMode, kind == ElementKind::Chirp);
    if (e && kind == ElementKind::Chirp)
        setChoice(m_chirpMode,
            e->settings.value(QStringLiteral("mode")) == QLatin1String("linear")
                ? QString()
                : e->settings.value(QStringLiteral("mode")));

    show(m_domain, takesDomain(kind));
    show(m_domain1, isTwoPort(kind));
    show(m_domain2, isTwoPort(kind));
    if (e) {
        setChoice(m_domain, e->settings.value(QStringLiteral("domain")));
        setChoice(m_domain1, e->settings.value(QStringLiteral("domain1")));
        setChoice(m_domain2, e->settings.value(QStringLiteral("domain2")));
    }

    m_form->setRowVisible(m_port, e && !m_portName.isEmpty());
    show(m_notes, true);
    m_notes->setReadOnly(m_readOnly);
    if (e && !m_notes->hasFocus() && m_notes->toPlainText() != e->notes)
        m_notes->setPlainText(e->notes);
    else if (!e)
        m_notes->clear();
}

void ElementInspector::commit(ElementText property, const QString& text, const QString& settingKey)
{
    const Element* e = element();
    if (!e || m_readOnly || !m_undoStack || SetElementTextCommand::textOf(*e, property, settingKey) == text)
        return;
    m_undoStack->push(new SetElementTextCommand(*m_document, m_element, property, text, settingKey)); // owned
}

void ElementInspector::commitLaw()
{
    const Element* e = element();
    if (!e || !takesLaw(e->kind))
        return;
    commit(ElementText::Law, m_law->text().trimmed()); // checked when the document says it changed
}

void ElementInspector::checkLaw()
{
    const Element* e = element();
    m_lawProblem->clear();
    if (e && !e->law.isEmpty()) {
        const QString directory
            = m_document->filePath().isEmpty() ? QString() : QFileInfo(m_document->filePath()).absolutePath();
        const auto model = CompiledModel::build(m_document->project(), {}, {}, directory);
        const Diagnostics& found = model ? model->dimensions.problems : model.errors();
        QStringList problems;
        for (const Diagnostic& d : found)
            if (d.subject.kind == Subject::Kind::Element && d.subject.name == e->name
                && d.message.contains(QLatin1String("law")))
                problems << d.message;
        m_lawProblem->setText(problems.join(QStringLiteral("; ")));
        m_lawProblem->setToolTip(m_lawProblem->text());
    }
    refresh();
}

void ElementInspector::commitPendingEdits()
{
    const Element* e = element();
    if (!e || m_readOnly)
        return;
    if (takesLaw(e->kind) && m_law->text().trimmed() != e->law)
        commitLaw();
    if (m_notes->toPlainText() != e->notes)
        commit(ElementText::Notes, m_notes->toPlainText());
}

bool ElementInspector::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_notes && event->type() == QEvent::FocusOut)
        commitPendingEdits();
    return QWidget::eventFilter(watched, event);
}

} // namespace paynter::widgets
