#pragma once
// ScansPanel: a table of the open scans (name with a visibility check box, file, points, fields,
// grid rows x cols or "unorganised", pose) with a Remove button for the selected rows. It only
// displays; removal and visibility are requests (removeRequested, visibilityToggled) that their
// owners carry out. Under the table, folded, the import options: a form for each importer's
// parameter set (e.g. the rotating-platform rig log's filter), which the next Open uses. GUI thread only.
#include "core/geometry/Scan.h"

#include <QWidget>

#include <memory>
#include <vector>

class QLabel;
class QPushButton;
class QTableWidget;
class QWidget;

namespace scantag::widgets {

class SessionParameters;

class ScansPanel : public QWidget {
    Q_OBJECT
public:
    explicit ScansPanel(QWidget* parent = nullptr);

    void setScans(const std::vector<std::shared_ptr<const scantag::Scan>>& scans);

    int rowCount() const;
    QString cellText(int row, int column) const; // columns: 0 name, 1 file, 2 points, 3 fields, 4 grid, 5 pose
    QTableWidget* table() const { return table_; }
    QPushButton* removeButton() const { return remove_; }
    // Builds the import options' forms for the sets `params` holds (call once); edits go to it.
    void setImportParameters(SessionParameters* params);
    QWidget* importOptions() const { return importOptions_; }

signals:
    void removeRequested(std::vector<int> rows);
    void visibilityToggled(int row, bool visible);

private:
    QTableWidget* table_;
    QLabel* summary_;
    QPushButton* remove_;
    QWidget* importOptions_ = nullptr;
    bool filling_ = false; // setScans() sets check boxes; those are not user toggles
};

} // namespace scantag::widgets
