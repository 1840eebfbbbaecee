#include "widgets/shell/TagCollection.h"

namespace scantag::widgets {

std::string lowerEpc(std::string epc) {
    for (char& c : epc)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return epc;
}

int TagCollection::rowOfEpc(const std::string& epc) const {
    const std::string key = lowerEpc(epc);
    for (std::size_t i = 0; i < tags_.size(); ++i)
        if (lowerEpc(tags_[i].epc) == key) return int(i);
    return -1;
}

void TagCollection::setTag(int row, rfid::TagRecord tag) {
    if (row < 0 || row >= count()) return;
    tags_[std::size_t(row)] = std::move(tag);
    emit tagChanged(row);
    emit changed();
}

void TagCollection::setTags(std::vector<rfid::TagRecord> tags) {
    tags_ = std::move(tags);
    emit reset();
    emit changed();
}

void TagCollection::setMatches(std::vector<model::TagMatch> matches) {
    matches_ = std::move(matches);
    matchByEpc_.clear();
    for (std::size_t i = 0; i < matches_.size(); ++i) matchByEpc_[lowerEpc(matches_[i].epc)] = i;
    matchesSet_ = true;
    emit matchesChanged();
    emit changed();
}

const model::TagMatch* TagCollection::matchFor(const std::string& epc) const {
    const auto it = matchByEpc_.find(lowerEpc(epc));
    return it == matchByEpc_.end() ? nullptr : &matches_[it->second];
}

void TagCollection::saveTo(project::ProjectContent& content) const { content.tags = tags_; }

void TagCollection::loadFrom(const project::ProjectContent& content) {
    matches_.clear();
    matchByEpc_.clear();
    matchesSet_ = false;
    setTags(content.tags);
    emit matchesChanged();
}

} // namespace scantag::widgets
