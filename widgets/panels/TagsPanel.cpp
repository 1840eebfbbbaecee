#include "widgets/panels/TagsPanel.h"

namespace scantag::widgets {

TagsPanel::TagsPanel(QWidget* parent) : StatePanel(tr("Tags"), parent) {
    setPurpose(tr("Here the RFID tags read during the survey will be listed: EPC, the scan positions "
                  "that saw each tag, its estimated location and the object it is attached to."));
    setScanCount(0);
}

void TagsPanel::setScanCount(int scans) {
    if (scans == 0)
        setState(tr("No RFID reader log imported and no scans loaded."));
    else
        setState(tr("No RFID reader log imported. Reader-log import is not available in this build yet."));
}

} // namespace scantag::widgets
