#include "widgets/params/ParameterForm.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QSpinBox>

#include <gtest/gtest.h>

using namespace scantag;

namespace {
ParameterSet makeSet() {
    return ParameterSet("detect", {ParamSpec::real("voxel_size_m", "Voxel size", "m", 0.015, 0.001, 0.5),
                                   ParamSpec::integer("max_walls", "Max walls", "", 32, 1, 1000),
                                   ParamSpec::boolean("remove_outliers", "Remove outliers", true),
                                   ParamSpec::choice("colour_by", "Colour by", {"intensity", "height"}, "intensity")});
}
} // namespace

TEST(ParameterForm, EditorsFollowSpecsAndWriteThroughTheSet) {
    widgets::ParameterForm form;
    form.setParameters(makeSet());
    auto* voxel = qobject_cast<QDoubleSpinBox*>(form.editorFor("voxel_size_m"));
    ASSERT_NE(voxel, nullptr);
    EXPECT_DOUBLE_EQ(voxel->minimum(), 0.001);
    EXPECT_DOUBLE_EQ(voxel->maximum(), 0.5);
    EXPECT_EQ(voxel->suffix(), " m");
    EXPECT_DOUBLE_EQ(voxel->value(), 0.015);

    QSignalSpy spy(&form, &widgets::ParameterForm::parameterChanged);
    voxel->setValue(0.02);
    EXPECT_DOUBLE_EQ(form.parameters().getDouble("voxel_size_m"), 0.02);
    voxel->setValue(7.0); // the spin box clamps to the spec's range
    EXPECT_DOUBLE_EQ(form.parameters().getDouble("voxel_size_m"), 0.5);

    qobject_cast<QSpinBox*>(form.editorFor("max_walls"))->setValue(5);
    EXPECT_EQ(form.parameters().getInt("max_walls"), 5);
    qobject_cast<QCheckBox*>(form.editorFor("remove_outliers"))->setChecked(false);
    EXPECT_FALSE(form.parameters().getBool("remove_outliers"));
    qobject_cast<QComboBox*>(form.editorFor("colour_by"))->setCurrentText("height");
    EXPECT_EQ(form.parameters().getString("colour_by"), "height");
    EXPECT_EQ(spy.count(), 5);
    EXPECT_EQ(form.editorFor("nonexistent"), nullptr);
}
