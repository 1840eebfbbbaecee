#pragma once
// RegistrationPanel: The dock for aligning scans into one world frame. Until the registration tools land it states what registration needs and what is missing. GUI thread only.
#include "widgets/panels/StatePanel.h"

namespace scantag::widgets {

class RegistrationPanel : public StatePanel {
    Q_OBJECT
public:
    explicit RegistrationPanel(QWidget* parent = nullptr);
    // Updates the status sentence for the number of scans open in the session.
    void setScanCount(int scans);
};

} // namespace scantag::widgets
