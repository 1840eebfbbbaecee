#include "widgets/params/ParameterForm.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSpinBox>

#include <algorithm>
#include <cmath>
#include <limits>

namespace scantag::widgets {

namespace {
// Enough decimals to show the smallest meaningful step of the range, e.g. 0.001 m -> 3, and the
// default to two significant digits (a variance of 4e-6 rad^2 in a 0..10 range showed as 0.000).
int decimalsFor(const ParamSpec& spec) {
    const double span = spec.max - spec.min;
    if (!(span > 0)) return 3;
    int d = int(std::ceil(-std::log10(span / 10000.0)));
    const auto* def = std::get_if<double>(&spec.defaultValue);
    if (def && *def != 0) d = std::max(d, int(std::ceil(-std::log10(std::abs(*def)))) + 1);
    return std::clamp(d, 0, 10);
}
} // namespace

ParameterForm::ParameterForm(QWidget* parent) : QWidget(parent), layout_(new QFormLayout(this)) {}

void ParameterForm::setParameters(const ParameterSet& set, const std::vector<std::string>& shown) {
    set_ = set;
    shown_ = shown;
    rebuild();
}

void ParameterForm::showValues(const ParameterSet& set) {
    set_ = set;
    for (const auto& [name, editor] : editors_) {
        const QSignalBlocker quiet(editor);
        if (auto* box = qobject_cast<QCheckBox*>(editor)) box->setChecked(set_.getBool(name));
        else if (auto* spin = qobject_cast<QSpinBox*>(editor)) spin->setValue(int(set_.getInt(name)));
        else if (auto* real = qobject_cast<QDoubleSpinBox*>(editor)) real->setValue(set_.getDouble(name));
        else if (auto* combo = qobject_cast<QComboBox*>(editor)) combo->setCurrentText(QString::fromStdString(set_.getString(name)));
        else if (auto* line = qobject_cast<QLineEdit*>(editor)) line->setText(QString::fromStdString(set_.getString(name)));
    }
}

QWidget* ParameterForm::editorFor(const QString& name) const {
    auto it = editors_.find(name.toStdString());
    return it == editors_.end() ? nullptr : it->second;
}

void ParameterForm::apply(const std::string& name, const ParamValue& value) {
    // The editors are range-limited from the spec, so a rejection here is a bug in the spec's range.
    if (set_.set(name, value).ok()) emit parameterChanged(QString::fromStdString(name));
}

void ParameterForm::rebuild() {
    while (layout_->rowCount() > 0) layout_->removeRow(0);
    editors_.clear();
    for (const ParamSpec& spec : set_.specs()) {
        if (!shown_.empty() && std::find(shown_.begin(), shown_.end(), spec.name) == shown_.end()) continue;
        const std::string name = spec.name;
        QWidget* editor = nullptr;
        switch (spec.type) {
        case ParamType::Bool: {
            auto* box = new QCheckBox(this);
            box->setChecked(set_.getBool(name));
            connect(box, &QCheckBox::toggled, this, [this, name](bool on) { apply(name, on); });
            editor = box;
            break;
        }
        case ParamType::Int: {
            auto* spin = new QSpinBox(this);
            spin->setRange(int(std::max(spec.min, double(std::numeric_limits<int>::min()))),
                           int(std::min(spec.max, double(std::numeric_limits<int>::max()))));
            spin->setValue(int(set_.getInt(name)));
            if (!spec.unit.empty()) spin->setSuffix(" " + QString::fromStdString(spec.unit));
            connect(spin, qOverload<int>(&QSpinBox::valueChanged), this,
                    [this, name](int v) { apply(name, std::int64_t(v)); });
            editor = spin;
            break;
        }
        case ParamType::Double: {
            auto* spin = new QDoubleSpinBox(this);
            spin->setDecimals(decimalsFor(spec));
            spin->setRange(spec.min, spec.max);
            spin->setSingleStep((spec.max - spec.min) / 100.0);
            spin->setValue(set_.getDouble(name));
            if (!spec.unit.empty()) spin->setSuffix(" " + QString::fromStdString(spec.unit));
            connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, name](double v) { apply(name, v); });
            editor = spin;
            break;
        }
        case ParamType::Choice: {
            auto* combo = new QComboBox(this);
            for (const auto& c : spec.choices) combo->addItem(QString::fromStdString(c));
            combo->setCurrentText(QString::fromStdString(set_.getString(name)));
            connect(combo, &QComboBox::currentTextChanged, this,
                    [this, name](const QString& t) { apply(name, t.toStdString()); });
            editor = combo;
            break;
        }
        case ParamType::String: {
            auto* line = new QLineEdit(QString::fromStdString(set_.getString(name)), this);
            connect(line, &QLineEdit::editingFinished, this, [this, name, line]() { apply(name, line->text().toStdString()); });
            editor = line;
            break;
        }
        }
        editor->setObjectName(QString::fromStdString(name));
        if (!spec.help.empty()) editor->setToolTip(QString::fromStdString(spec.help));
        editors_[name] = editor;
        layout_->addRow(QString::fromStdString(spec.label.empty() ? spec.name : spec.label), editor);
    }
}

} // namespace scantag::widgets
