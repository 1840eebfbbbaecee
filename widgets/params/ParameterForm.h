#pragma once
// A form generated from a ParameterSet's specs: one editor per parameter (spin boxes carry the
// unit as suffix and the spec's range, choices become combo boxes). Edits are applied to the set
// through ParameterSet::set, so the form can never hold a value the set would reject.
// GUI thread only.
#include "core/params/ParameterSet.h"

#include <QWidget>

#include <map>

class QFormLayout;

namespace scantag::widgets {

class ParameterForm : public QWidget {
    Q_OBJECT
public:
    explicit ParameterForm(QWidget* parent = nullptr);

    // Rebuilds the editors for `set` and shows its current values.
    void setParameters(const scantag::ParameterSet& set);
    const scantag::ParameterSet& parameters() const { return set_; }
    // The editor widget for a parameter (for tests and for focus handling), or nullptr.
    QWidget* editorFor(const QString& name) const;

signals:
    void parameterChanged(const QString& name);

private:
    void rebuild();
    void apply(const std::string& name, const scantag::ParamValue& value);

    scantag::ParameterSet set_;
    QFormLayout* layout_ = nullptr;
    std::map<std::string, QWidget*> editors_;
};

} // namespace scantag::widgets
