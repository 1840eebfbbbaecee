#include "widgets/panels/StructurePanel.h"

namespace scantag::widgets {

StructurePanel::StructurePanel(QWidget* parent) : StatePanel(tr("Structure"), parent) {
    setPurpose(tr("Here the walls, floor, ceiling, doors and windows detected in the registered cloud "
                  "will be listed, with their dimensions and fit quality."));
    setScanCount(0);
}

void StructurePanel::setScanCount(int scans) {
    if (scans == 0)
        setState(tr("No scans loaded, so there is no structure to detect."));
    else
        setState(tr("No structure detected. Structure detection is not available in this build yet."));
}

} // namespace scantag::widgets
