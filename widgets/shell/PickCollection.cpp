#include "widgets/shell/PickCollection.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <sstream>

namespace scantag::widgets {

namespace {

// The number after a leading letter run ("T12" -> 12), or -1.
long idNumber(const std::string& id) {
    std::size_t i = 0;
    while (i < id.size() && std::isalpha(static_cast<unsigned char>(id[i]))) ++i;
    if (i == id.size()) return -1;
    long n = -1;
    const auto [end, ec] = std::from_chars(id.data() + i, id.data() + id.size(), n);
    return ec == std::errc() && end == id.data() + id.size() ? n : -1;
}

} // namespace

std::string observationKey(const std::string& target, const std::string& scan) { return target + "@" + scan; }

bool targetIdLess(const std::string& a, const std::string& b) {
    const long na = idNumber(a), nb = idNumber(b);
    const std::string pa = a.substr(0, a.find_first_of("0123456789")), pb = b.substr(0, b.find_first_of("0123456789"));
    if (na >= 0 && nb >= 0 && pa == pb && na != nb) return na < nb;
    return a < b;
}

void PickCollection::setState(State state) {
    // Every picked target has a row (keeping its name and exclusion); rows without picks go.
    std::vector<project::Target> targets;
    std::set<std::string> ids;
    for (const auto& p : state.picks) ids.insert(p.target);
    for (const auto& id : ids) {
        const auto it = std::find_if(state.targets.begin(), state.targets.end(), [&](const auto& t) { return t.id == id; });
        targets.push_back(it != state.targets.end() ? *it : project::Target{id, {}, false});
    }
    std::sort(targets.begin(), targets.end(), [](const auto& a, const auto& b) { return targetIdLess(a.id, b.id); });
    state.targets = std::move(targets);
    std::erase_if(state.excludedObservations, [&](const std::string& key) {
        return std::none_of(state.picks.begin(), state.picks.end(),
                            [&](const TargetPick& p) { return observationKey(p.target, p.scan) == key; });
    });
    state_ = std::move(state);
    emit changed();
}

int PickCollection::pickIndex(const std::string& target, const std::string& scan) const {
    for (std::size_t i = 0; i < state_.picks.size(); ++i)
        if (state_.picks[i].target == target && state_.picks[i].scan == scan) return int(i);
    return -1;
}

const project::Target* PickCollection::target(const std::string& id) const {
    for (const auto& t : state_.targets)
        if (t.id == id) return &t;
    return nullptr;
}

std::string PickCollection::displayName(const std::string& id) const {
    const auto* t = target(id);
    return t && !t->displayName.empty() ? t->displayName : id;
}

std::vector<std::string> PickCollection::targetIds() const {
    std::vector<std::string> out;
    for (const auto& t : state_.targets) out.push_back(t.id);
    return out;
}

std::string PickCollection::nextTargetId() const {
    long n = 0;
    for (const auto& p : state_.picks) n = std::max(n, idNumber(p.target));
    return "T" + std::to_string(n + 1);
}

bool PickCollection::isExcluded(const std::string& target, const std::string& scan) const {
    const auto* t = this->target(target);
    return (t && t->excluded) || state_.excludedObservations.count(observationKey(target, scan)) > 0;
}

std::vector<registration::Pick> PickCollection::corePicks() const {
    std::vector<registration::Pick> out;
    for (const auto& p : state_.picks) out.push_back(registration::Pick{p.target, p.scan, p.centre});
    return out;
}

std::set<std::string> PickCollection::exclusions() const {
    std::set<std::string> out = state_.excludedObservations;
    for (const auto& t : state_.targets)
        if (t.excluded) out.insert(t.id);
    return out;
}

void PickCollection::saveTo(project::ProjectContent& content) const {
    content.picks = corePicks();
    content.targets = state_.targets;
    content.registrations = state_.records;
    auto setList = [&](const char* key, const std::vector<std::string>& items) {
        std::string joined;
        for (const auto& item : items) joined += (joined.empty() ? "" : ";") + item;
        if (joined.empty())
            content.metadata.erase(key);
        else
            content.metadata[key] = joined;
    };
    setList(kExcludedObservationsKey, {state_.excludedObservations.begin(), state_.excludedObservations.end()});
    std::vector<std::string> discs;
    for (const auto& p : state_.picks)
        if (p.kind == TargetKind::Disc) discs.push_back(observationKey(p.target, p.scan));
    setList(kDiscPicksKey, discs);
}

void PickCollection::loadFrom(const project::ProjectContent& content) {
    State s;
    for (const auto& p : content.picks) {
        TargetPick t;
        t.target = p.target;
        t.scan = p.scan;
        t.raw = t.centre = p.local;
        s.picks.push_back(t);
    }
    s.targets = content.targets;
    s.records = content.registrations;
    auto list = [&](const char* key) {
        std::set<std::string> out;
        if (const auto it = content.metadata.find(key); it != content.metadata.end()) {
            std::istringstream in(it->second);
            for (std::string item; std::getline(in, item, ';');)
                if (!item.empty()) out.insert(item);
        }
        return out;
    };
    s.excludedObservations = list(kExcludedObservationsKey);
    const auto discs = list(kDiscPicksKey);
    for (auto& p : s.picks)
        if (discs.count(observationKey(p.target, p.scan))) p.kind = TargetKind::Disc;
    setState(std::move(s));
}

} // namespace scantag::widgets
