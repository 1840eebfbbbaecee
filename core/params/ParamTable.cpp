#include "core/params/ParamTable.h"

namespace scantag {

ParameterSet ParamTable::parameters() const {
    std::vector<ParamSpec> specs;
    specs.reserve(rows_.size());
    for (const Row& r : rows_) specs.push_back(r.spec);
    return ParameterSet(name_, std::move(specs));
}

void ParamTable::check(const ParamSpec& spec) const {
    const std::string subject = "parameter table '" + name_ + "': " + spec.name;
    for (const Row& r : rows_)
        if (r.spec.name == spec.name) throw std::logic_error(subject + " is declared twice");
    // The set accepts only what this check accepts, so a default it would refuse is a typo.
    ParameterSet probe(name_, {spec});
    if (!probe.set(spec.name, spec.defaultValue)) throw std::logic_error(subject + ": the default is outside its range or type");
}

void ParamTable::mismatch(const ParamSpec& spec, const char* member) const {
    throw std::logic_error("parameter table '" + name_ + "': " + spec.name + " is bound to a " + member +
                           " member that cannot hold its type");
}

} // namespace scantag
