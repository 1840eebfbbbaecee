// Every registration parameter set has a form in the Registration panel, made from the set's
// declaration; the radius beside the target type is target_fit's own parameter (issue 16: it was
// a hand-made spin box that bypassed the set). A grab of the Parameters tab goes to
// SCANTAG_TEST_TMP/registration_parameters.png.
#include "widgets/panels/RegistrationPanel.h"
#include "widgets/params/ParameterForm.h"
#include "widgets/params/SessionParameters.h"
#include "widgets/shell/ScanLoader.h"

#include "core/io/RigLogIO.h"
#include "core/project/ProjectTypes.h"
#include "core/registration/Registration.h"
#include "core/structure/StructureParams.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTest>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace scantag;
using namespace scantag::widgets;

namespace {
QDoubleSpinBox* realEditor(ParameterForm* form, const char* name) {
    return form ? qobject_cast<QDoubleSpinBox*>(form->editorFor(name)) : nullptr;
}
} // namespace

TEST(PanelParameters, EveryRegistrationSetHasAFormFromItsDeclaration) {
    RegistrationPanel panel;
    panel.resize(460, 900);
    panel.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
    QTabWidget* tabs = panel.tabs();
    int page = -1;
    for (int i = 0; i < tabs->count(); ++i)
        if (tabs->tabText(i) == "Parameters") page = i;
    ASSERT_GE(page, 0);
    tabs->setCurrentIndex(page);
    for (const ParameterSet& set : {registration::targetFitParameters(), registration::proposalParameters(),
                                    registration::adjustParameters(), registration::qaParameters(),
                                    registration::icpParameters()}) {
        auto* form = panel.findChild<ParameterForm*>(QStringLiteral("registrationParams_") + QString::fromStdString(set.name()));
        ASSERT_NE(form, nullptr) << set.name();
        for (const ParamSpec& spec : set.specs()) {
            QWidget* editor = form->editorFor(QString::fromStdString(spec.name));
            ASSERT_NE(editor, nullptr) << set.name() << "." << spec.name;
            EXPECT_EQ(editor->toolTip().toStdString(), spec.help) << spec.name;
        }
    }
    QTest::qWait(200);
    panel.grab().save(QString(SCANTAG_TEST_TMP) + "/registration_parameters.png");
}

TEST(PanelParameters, TheRadiusBesideTheTypeIsTheFitsParameter) {
    RegistrationPanel panel;
    auto* radius = panel.findChild<ParameterForm*>(QStringLiteral("registrationRadius"));
    ASSERT_NE(radius, nullptr);
    auto* fitForm = panel.findChild<ParameterForm*>(QStringLiteral("registrationParams_target_fit"));
    ASSERT_NE(fitForm, nullptr);
    // Sphere: the one editor is target_radius_m, with its declared default and range.
    auto* sphere = realEditor(radius, "target_radius_m");
    ASSERT_NE(sphere, nullptr);
    EXPECT_EQ(radius->editorFor("disc_radius_m"), nullptr);
    EXPECT_DOUBLE_EQ(sphere->value(), registration::SphereFitOptions{}.radiusM);
    EXPECT_DOUBLE_EQ(sphere->minimum(), 0.005);
    // An edit there is the set's value, and the Parameters tab shows it.
    sphere->setValue(0.08);
    EXPECT_DOUBLE_EQ(panel.sphereRadiusM(), 0.08);
    EXPECT_DOUBLE_EQ(panel.parameters()->get("target_fit").getDouble("target_radius_m"), 0.08);
    EXPECT_DOUBLE_EQ(realEditor(fitForm, "target_radius_m")->value(), 0.08);
    // And the other way round.
    realEditor(fitForm, "target_radius_m")->setValue(0.05);
    EXPECT_DOUBLE_EQ(realEditor(radius, "target_radius_m")->value(), 0.05);
    panel.setSphereRadiusM(0.06);
    EXPECT_DOUBLE_EQ(realEditor(fitForm, "target_radius_m")->value(), 0.06);
    // Disc: the editor becomes disc_radius_m (its own parameter, so the sphere radius stays).
    panel.setTargetKind(TargetKind::Disc);
    ASSERT_NE(realEditor(radius, "disc_radius_m"), nullptr);
    EXPECT_EQ(radius->editorFor("target_radius_m"), nullptr);
    EXPECT_DOUBLE_EQ(realEditor(radius, "disc_radius_m")->value(), registration::DiscFitOptions{}.discRadiusM);
    EXPECT_DOUBLE_EQ(panel.sphereRadiusM(), 0.06);
}

TEST(PanelParameters, TheSetsGoIntoAndComeBackFromProjectContent) {
    RegistrationPanel panel;
    auto* icp = panel.findChild<ParameterForm*>(QStringLiteral("registrationParams_icp"));
    ASSERT_NE(icp, nullptr);
    QSignalSpy changed(panel.parameters(), &SessionParameters::changed);
    qobject_cast<QSpinBox*>(icp->editorFor("max_iterations"))->setValue(45);
    EXPECT_EQ(changed.count(), 1);
    project::ProjectContent content;
    panel.parameters()->saveTo(content);
    EXPECT_EQ(content.parameterSets.size(), 5u);

    RegistrationPanel other;
    other.parameters()->loadFrom(content);
    EXPECT_EQ(other.parameters()->get("icp").getInt("max_iterations"), 45);
    auto* shown = other.findChild<ParameterForm*>(QStringLiteral("registrationParams_icp"));
    EXPECT_EQ(qobject_cast<QSpinBox*>(shown->editorFor("max_iterations"))->value(), 45);
    // A project without the sets (older files) gives the defaults; one that does not read is
    // reported and the set stays at its defaults.
    other.parameters()->loadFrom({});
    EXPECT_EQ(other.parameters()->get("icp").getInt("max_iterations"), registration::IcpOptions{}.maxIterations);
    QSignalSpy problem(other.parameters(), &SessionParameters::restoreProblem);
    content.parameterSets["icp"] = R"({"name":"icp","values":{"max_iterations":-3}})";
    other.parameters()->loadFrom(content);
    EXPECT_EQ(problem.count(), 1);
    EXPECT_EQ(other.parameters()->get("icp").getInt("max_iterations"), registration::IcpOptions{}.maxIterations);
}

// The import options: a file whose importer has a set is read with the session's values of it (the
// rig log's range limit here), every other file with its importer's defaults.
TEST(PanelParameters, OpenReadsAFileWithItsImportersSetFromTheSession) {
    const auto file = std::filesystem::path(SCANTAG_TEST_TMP) / "import_params_rig.csv";
    std::ofstream(file) << "# scantag-rig rotating-platform 1\n# rig_id=bench\n# units=m,rad,s\n# x_r_m=0.1\n# z_r_m=1.0\n"
                           "# station=A,0,0,0,0\n"
                           // beams at 0, pi/2, pi, 3pi/2 with ranges 2, 0 (no return), 3, 7
                           "scan,A,0.0,1.5707963267948966,1.5707963267948966,0,1.5707963267948966,2,0,3,7\n";
    io::ImporterRegistry importers;
    for (auto& imp : io::builtinImporters()) ASSERT_TRUE(importers.add(std::move(imp)).ok());
    auto plain = loadScanInputs({file}, importers, {});
    ASSERT_TRUE(plain.ok());
    ASSERT_EQ(plain->scans.size(), 1u);
    EXPECT_EQ(plain->scans[0]->cloud.size(), 2u) << "7 m is beyond the default 6 m";
    ParameterSet rig = io::rotatingPlatformParameters();
    ASSERT_TRUE(rig.assign("range_max_m=8").ok());
    auto wider = loadScanInputs({file}, importers, {}, {structure::structureParameters(), rig});
    ASSERT_TRUE(wider.ok());
    ASSERT_EQ(wider->scans.size(), 1u);
    EXPECT_EQ(wider->scans[0]->cloud.size(), 3u);
}
