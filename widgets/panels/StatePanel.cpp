#include "widgets/panels/StatePanel.h"

#include <QLabel>
#include <QVBoxLayout>

namespace scantag::widgets {

StatePanel::StatePanel(const QString& title, QWidget* parent)
    : QWidget(parent), title_(new QLabel(title, this)), state_(new QLabel(this)), purpose_(new QLabel(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(8, 8, 8, 8);
    QFont bold = title_->font();
    bold.setBold(true);
    title_->setFont(bold);
    for (QLabel* l : {state_, purpose_}) {
        l->setWordWrap(true);
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    }
    purpose_->setEnabled(false); // greyed: it describes the future, not the data
    layout->addWidget(title_);
    layout->addWidget(state_);
    layout->addWidget(purpose_);
    layout->addStretch(1);
}

QString StatePanel::stateText() const { return state_->text(); }
QString StatePanel::purposeText() const { return purpose_->text(); }
void StatePanel::setState(const QString& state) { state_->setText(state); }
void StatePanel::setPurpose(const QString& purpose) { purpose_->setText(purpose); }

} // namespace scantag::widgets
