#pragma once
// ReviewPanel: The dock for reviewing detected items before export. Until there is anything to review it says so. GUI thread only.
#include "widgets/panels/StatePanel.h"

namespace scantag::widgets {

class ReviewPanel : public StatePanel {
    Q_OBJECT
public:
    explicit ReviewPanel(QWidget* parent = nullptr);
    // Updates the status sentence for the number of scans open in the session.
    void setScanCount(int scans);
};

} // namespace scantag::widgets
