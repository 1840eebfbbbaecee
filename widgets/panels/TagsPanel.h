#pragma once
// TagsPanel: The dock for RFID tags (reader logs and tag positions). Until the RFID tools land it states what is missing. GUI thread only.
#include "widgets/panels/StatePanel.h"

namespace scantag::widgets {

class TagsPanel : public StatePanel {
    Q_OBJECT
public:
    explicit TagsPanel(QWidget* parent = nullptr);
    // Updates the status sentence for the number of scans open in the session.
    void setScanCount(int scans);
};

} // namespace scantag::widgets
