#pragma once
// StructurePanel: The dock for the room model (walls, floor, ceiling, openings). Until detection lands it states what is missing. GUI thread only.
#include "widgets/panels/StatePanel.h"

namespace scantag::widgets {

class StructurePanel : public StatePanel {
    Q_OBJECT
public:
    explicit StructurePanel(QWidget* parent = nullptr);
    // Updates the status sentence for the number of scans open in the session.
    void setScanCount(int scans);
};

} // namespace scantag::widgets
