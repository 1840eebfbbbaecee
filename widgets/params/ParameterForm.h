#pragma once
// A form generated from a ParameterSet's specs: one editor per parameter (spin boxes carry the
// unit as suffix and the spec's range, choices become combo boxes). Edits are applied to the set
// through ParameterSet::set, so the form can never hold a value the set would reject. A form may
// show only some of its set's parameters (a panel puts the one an operator changes most beside the
// control it belongs to) and still holds the whole set. GUI thread only.
#include "core/params/ParameterSet.h"

#include <QWidget>

#include <map>
#include <string>
#include <vector>

class QFormLayout;

namespace scantag::widgets {

class ParameterForm : public QWidget {
    Q_OBJECT
public:
    explicit ParameterForm(QWidget* parent = nullptr);

    // Rebuilds the editors for `set` and shows its current values; with `shown`, only for those
    // parameters (in the set's order).
    void setParameters(const scantag::ParameterSet& set, const std::vector<std::string>& shown = {});
    // Takes `set`'s values (the same set, edited elsewhere) into the form and its editors without
    // rebuilding them and without emitting parameterChanged.
    void showValues(const scantag::ParameterSet& set);
    const scantag::ParameterSet& parameters() const { return set_; }
    // The editor widget for a parameter (for tests and for focus handling), or nullptr.
    QWidget* editorFor(const QString& name) const;

signals:
    void parameterChanged(const QString& name);

private:
    void rebuild();
    void apply(const std::string& name, const scantag::ParamValue& value);

    scantag::ParameterSet set_;
    std::vector<std::string> shown_; // empty: all
    QFormLayout* layout_ = nullptr;
    std::map<std::string, QWidget*> editors_;
};

} // namespace scantag::widgets
