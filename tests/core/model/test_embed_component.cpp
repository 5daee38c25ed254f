// Embedding a library component (core/model/embed_component.h): the instance uses a local copy
// and the model is the same one, equation for equation; two instances of one component share
// the copy; a name taken by another definition gives the copy a free one; what is not a
// library instance is refused with its name.
#include "core/equations/listing.h"
#include "core/experiment/compiled_model.h"
#include "core/io/library.h"
#include "core/io/project_file.h"
#include "core/model/embed_component.h"
#include "support/testsupport.h"

#include <QFileInfo>
#include <QTest>

using namespace paynter;

namespace {

const QString kFlagship = QStringLiteral("projects/piezo-platform.bgproj");

Project flagship()
{
    auto project = io::loadProjectFile(test::sourcePath(kFlagship));
    if (!project)
        qFatal("%s", qPrintable(project.errorText()));
    return project.value();
}

QString directory()
{
    return QFileInfo(test::sourcePath(kFlagship)).absolutePath();
}

// The instances of the main graph that refer to `library`.
std::vector<ElementId> instancesOf(const Project& project, const QString& library)
{
    std::vector<ElementId> ids;
    for (const auto& [id, e] : project.graph.elements)
        if (e.settings.value(kLibrarySetting) == library)
            ids.push_back(id);
    return ids;
}

Result<EmbeddedComponent> embed(const Project& project, ElementId instance)
{
    const Element* e = project.graph.element(instance);
    auto component = io::findLibraryComponent(e->settings.value(kLibrarySetting), directory());
    if (!component)
        qFatal("%s", qPrintable(component.errorText()));
    return embedLibraryComponent(project, instance, component.value());
}

// The equations of the whole model, in the user's names.
QString equationsOf(const Project& project)
{
    auto model = CompiledModel::build(project, {}, {}, directory());
    if (!model)
        qFatal("%s", qPrintable(model.errorText()));
    return equations::listing(model->system, equations::ListingFormat::Text);
}

} // namespace

class TestEmbedComponent : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void theModelStaysTheSame()
    {
        const Project original = flagship();
        const std::vector<ElementId> pzts = instancesOf(original, QStringLiteral("pzt-actuator"));
        QCOMPARE(pzts.size(), std::size_t(2));
        auto first = embed(original, pzts[0]);
        QVERIFY2(first, qPrintable(first.errorText()));
        QCOMPARE(first->definition, QStringLiteral("pzt_actuator"));
        const Element& instance = *first->project.graph.element(pzts[0]);
        QVERIFY(!instance.settings.contains(kLibrarySetting));
        QCOMPARE(instance.settings.value(kDefinitionSetting), QStringLiteral("pzt_actuator"));
        QCOMPARE(instance.parameters, original.graph.element(pzts[0])->parameters); // its overrides
        const SubmodelDefinition* copy = first->project.submodel(QStringLiteral("pzt_actuator"));
        QVERIFY(copy);
        auto component = io::findLibraryComponent(QStringLiteral("pzt-actuator"), directory());
        QCOMPARE(copy->graph, component->project->graph);
        QCOMPARE(copy->parameters, component->project->parameters);
        QCOMPARE(copy->ports, component->project->ports);
        QCOMPARE(equationsOf(first->project), equationsOf(original));

        // The second instance shares the copy.
        auto second = embed(first->project, pzts[1]);
        QVERIFY2(second, qPrintable(second.errorText()));
        QCOMPARE(second->definition, QStringLiteral("pzt_actuator"));
        QCOMPARE(second->project.submodels.size(), first->project.submodels.size());
        QVERIFY(instancesOf(second->project, QStringLiteral("pzt-actuator")).empty());
        QCOMPARE(equationsOf(second->project), equationsOf(original));
    }

    void aTakenNameGivesTheCopyAFreeOne()
    {
        Project project = flagship();
        SubmodelDefinition other;
        other.name = QStringLiteral("pzt_actuator");
        other.description = QStringLiteral("someone else's");
        project.submodels.push_back(other);
        const ElementId pzt = instancesOf(project, QStringLiteral("pzt-actuator")).front();
        auto embedded = embed(project, pzt);
        QVERIFY2(embedded, qPrintable(embedded.errorText()));
        QCOMPARE(embedded->definition, QStringLiteral("pzt_actuator_2"));
        QCOMPARE(embedded->project.submodel(QStringLiteral("pzt_actuator"))->description,
            QStringLiteral("someone else's"));
        QCOMPARE(embedded->project.graph.element(pzt)->settings.value(kDefinitionSetting),
            QStringLiteral("pzt_actuator_2"));
    }

    void onlyALibraryInstanceIsEmbedded()
    {
        const Project project = flagship();
        const Element* mass = nullptr;
        for (const auto& [id, e] : project.graph.elements)
            if (!isSubmodelInstance(e.kind))
                mass = &e;
        QVERIFY(mass);
        auto component = io::findLibraryComponent(QStringLiteral("pzt-actuator"), directory());
        const auto refused = embedLibraryComponent(project, mass->id, component.value());
        QVERIFY(!refused);
        QCOMPARE(refused.errors().begin()->subject, Subject::element(mass->name));
        QVERIFY(refused.errorText().contains(QStringLiteral("is not an instance of a library component")));
        // The wrong component for the instance.
        const ElementId bridge = instancesOf(project, QStringLiteral("bridge-amplifier")).front();
        const auto wrong = embedLibraryComponent(project, bridge, component.value());
        QVERIFY(!wrong);
        QVERIFY(wrong.errorText().contains(QStringLiteral("the component given is not 'bridge-amplifier'")));
    }
};

QTEST_MAIN(TestEmbedComponent)
#include "test_embed_component.moc"
