#include "widgets/panels/RegistrationPanel.h"

namespace scantag::widgets {

RegistrationPanel::RegistrationPanel(QWidget* parent) : StatePanel(tr("Registration"), parent) {
    setPurpose(tr("Here you will pick matching targets in pairs of scans, solve each scan's pose and "
                  "review the residuals. Target picking arrives with the registration tools."));
    setScanCount(0);
}

void RegistrationPanel::setScanCount(int scans) {
    if (scans < 2)
        setState(tr("Registration: needs at least two scans; %n open.", nullptr, scans));
    else
        setState(tr("%n scans open, shown with the poses from their files. Registration tools are not "
                    "available in this build yet.", nullptr, scans));
}

} // namespace scantag::widgets
