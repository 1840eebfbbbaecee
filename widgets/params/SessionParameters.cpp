#include "widgets/params/SessionParameters.h"

#include <stdexcept>

namespace scantag::widgets {

SessionParameters::SessionParameters(std::vector<ParameterSet> defaults, QObject* parent)
    : QObject(parent), defaults_(std::move(defaults)), sets_(defaults_) {}

const ParameterSet& SessionParameters::get(const std::string& name) const {
    for (const auto& s : sets_)
        if (s.name() == name) return s;
    throw std::out_of_range("session parameters: no set '" + name + "'");
}

void SessionParameters::set(const ParameterSet& values) {
    for (auto& s : sets_)
        if (s.name() == values.name()) {
            s = values;
            emit changed(QString::fromStdString(values.name()));
            return;
        }
    throw std::out_of_range("session parameters: no set '" + values.name() + "'");
}

void SessionParameters::saveTo(project::ProjectContent& content) const {
    for (const auto& s : sets_) content.parameterSets[s.name()] = s.toJson();
}

void SessionParameters::loadFrom(const project::ProjectContent& content) {
    sets_ = defaults_;
    for (auto& s : sets_) {
        const auto it = content.parameterSets.find(s.name());
        if (it == content.parameterSets.end()) continue;
        // fromJson is all-or-nothing: a set that does not read is left at its defaults.
        if (auto st = s.fromJson(it->second); !st) emit restoreProblem(QString::fromStdString(st.error().message));
    }
    emit restored();
}

} // namespace scantag::widgets
