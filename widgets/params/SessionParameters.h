#pragma once
// SessionParameters: the parameter sets a panel's work is made with, as one SessionPart, so a
// project keeps the parameters its results came from and opening it brings them back (issue 16).
// Each set is stored by its name in ProjectContent::parameterSets (ParameterSet::toJson). A panel
// shows its sets in ParameterForms and reads them when it starts work; every form writes through
// set(), so the panel, its forms and the file hold one copy. GUI thread only.
#include "widgets/shell/SessionPart.h"

#include "core/params/ParameterSet.h"

#include <QObject>
#include <QString>

#include <vector>

namespace scantag::widgets {

class SessionParameters : public QObject, public SessionPart {
    Q_OBJECT
public:
    // `defaults`: the sets at their declared defaults (e.g. structure::structureParameters()).
    explicit SessionParameters(std::vector<ParameterSet> defaults, QObject* parent = nullptr);

    const std::vector<ParameterSet>& sets() const { return sets_; }
    // The set of that name; throws std::out_of_range for a name not given at construction (a bug).
    const ParameterSet& get(const std::string& name) const;
    // Replaces the set of values.name() (an operator's edit): emits changed.
    void set(const ParameterSet& values);

    void saveTo(project::ProjectContent& content) const override;
    // Each set back to its defaults, then the file's values where it has the set. A stored set
    // that does not read (a parameter renamed since, a value out of range) stays at its defaults
    // and is reported by restoreProblem. Emits restored.
    void loadFrom(const project::ProjectContent& content) override;

signals:
    void changed(const QString& name);
    void restored();
    void restoreProblem(const QString& message);

private:
    std::vector<ParameterSet> defaults_;
    std::vector<ParameterSet> sets_;
};

} // namespace scantag::widgets
