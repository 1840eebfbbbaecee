#include "widgets/shell/ScanCollection.h"

#include <algorithm>

namespace scantag::widgets {

std::size_t ScanCollection::totalPoints() const {
    std::size_t n = 0;
    for (const auto& s : scans_) n += s->cloud.size();
    return n;
}

void ScanCollection::add(std::vector<ScanPtr> scans) {
    if (scans.empty()) return;
    for (auto& s : scans)
        if (s) scans_.push_back(std::move(s));
    emit changed();
}

void ScanCollection::remove(std::vector<int> indices) {
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    bool any = false;
    // Back to front so earlier indices stay valid while erasing.
    for (auto it = indices.rbegin(); it != indices.rend(); ++it) {
        if (*it < 0 || *it >= count()) continue;
        scans_.erase(scans_.begin() + *it);
        any = true;
    }
    if (any) emit changed();
}

void ScanCollection::clear() {
    if (scans_.empty()) return;
    scans_.clear();
    emit changed();
}

void ScanCollection::saveTo(project::ProjectContent& content) const {
    content.scans.insert(content.scans.end(), scans_.begin(), scans_.end());
}

void ScanCollection::loadFrom(const project::ProjectContent& content) {
    scans_.clear();
    for (const auto& s : content.scans) {
        if (!s) continue;
        const auto pose = content.poses.find(s->name);
        if (pose == content.poses.end()) {
            scans_.push_back(s);
            continue;
        }
        auto posed = std::make_shared<Scan>(*s);
        posed->worldFromScan = pose->second;
        scans_.push_back(std::move(posed));
    }
    emit changed();
}

void ScanCollection::setWorldFromScan(int index, const Eigen::Isometry3d& worldFromScan) {
    if (index < 0 || index >= count()) return;
    auto moved = std::make_shared<Scan>(*scans_[std::size_t(index)]);
    moved->worldFromScan = worldFromScan;
    scans_[std::size_t(index)] = std::move(moved);
    emit poseChanged(index);
}

int ScanCollection::indexOf(const std::string& name) const {
    for (std::size_t i = 0; i < scans_.size(); ++i)
        if (scans_[i]->name == name) return int(i);
    return -1;
}

} // namespace scantag::widgets
