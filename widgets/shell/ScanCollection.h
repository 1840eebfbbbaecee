#pragma once
// ScanCollection: the scans open in the session, shared immutably with the view, the panels and
// worker tasks (workers take shared_ptr<const Scan> and return new objects, never edit these).
// Emits changed() after every change of the list, poseChanged() after a pose edit. It is the
// project's SessionPart for scans and their poses (each scan carries its own). GUI thread only.
#include "core/geometry/Scan.h"
#include "widgets/shell/SessionPart.h"

#include <QObject>

#include <memory>
#include <vector>

namespace scantag::widgets {

class ScanCollection : public QObject, public SessionPart {
    Q_OBJECT
public:
    using ScanPtr = std::shared_ptr<const scantag::Scan>;

    explicit ScanCollection(QObject* parent = nullptr) : QObject(parent) {}

    const std::vector<ScanPtr>& scans() const { return scans_; }
    int count() const { return int(scans_.size()); }
    bool empty() const { return scans_.empty(); }
    std::size_t totalPoints() const;

    void add(std::vector<ScanPtr> scans);
    // Indices out of range are ignored; duplicates count once.
    void remove(std::vector<int> indices);
    void clear();
    // Replaces one scan's world_from_scan (a copy of the scan carries the new pose, so anything still
    // holding the old shared_ptr keeps a consistent object). Out of range: ignored. Emits
    // poseChanged(index), not changed(): the points are the same, only where they sit moved.
    void setWorldFromScan(int index, const Eigen::Isometry3d& worldFromScan);
    // Index of the scan with this name, or -1.
    int indexOf(const std::string& name) const;

    // SessionPart: the scans, shared, not copied, each with its pose. A scan moved by
    // setWorldFromScan is a new object, so the next save writes its points again.
    void saveTo(project::ProjectContent& content) const override;
    void loadFrom(const project::ProjectContent& content) override;

signals:
    void changed();
    void poseChanged(int index);

private:
    std::vector<ScanPtr> scans_;
};

} // namespace scantag::widgets
