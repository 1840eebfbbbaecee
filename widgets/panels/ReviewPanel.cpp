#include "widgets/panels/ReviewPanel.h"

namespace scantag::widgets {

ReviewPanel::ReviewPanel(QWidget* parent) : StatePanel(tr("Review"), parent) {
    setPurpose(tr("Here detected structure and tag placements wait for your confirmation before they "
                  "go into the exported model."));
    setScanCount(0);
}

void ReviewPanel::setScanCount(int scans) {
    Q_UNUSED(scans);
    // Nothing produces reviewable items yet, whatever is open; say that rather than show a list.
    setState(tr("Nothing to review: no structure has been detected and no tags placed."));
}

} // namespace scantag::widgets
