#include "widgets/shell/MessageBar.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QStyle>

namespace scantag::widgets {

MessageBar::MessageBar(QWidget* parent)
    : QWidget(parent), icon_(new QLabel(this)), label_(new QLabel(this)), showLog_(new QPushButton(tr("Show log"), this)),
      close_(new QPushButton(this)) {
    setAutoFillBackground(true);
    setTone(true);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 4, 8, 4);
    icon_->setPixmap(style()->standardIcon(QStyle::SP_MessageBoxWarning).pixmap(24, 24));
    label_->setWordWrap(true);
    label_->setTextFormat(Qt::RichText);
    label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    close_->setIcon(style()->standardIcon(QStyle::SP_DialogCloseButton));
    close_->setFlat(true);
    close_->setToolTip(tr("Dismiss"));
    layout->addWidget(icon_, 0, Qt::AlignTop);
    layout->addWidget(label_, 1);
    layout->addWidget(showLog_, 0, Qt::AlignTop);
    layout->addWidget(close_, 0, Qt::AlignTop);
    connect(close_, &QPushButton::clicked, this, &QWidget::hide);
    connect(showLog_, &QPushButton::clicked, this, &MessageBar::showLogRequested);
    hide();
}

// A problem is red; a question (showOffer) is blue, so an offer does not read as an error.
void MessageBar::setTone(bool problem) {
    QPalette pal = palette();
    pal.setColor(QPalette::Window, problem ? QColor(0xfc, 0xe4, 0xe0) : QColor(0xe3, 0xee, 0xfa));
    pal.setColor(QPalette::WindowText, problem ? QColor(0x5a, 0x10, 0x08) : QColor(0x0c, 0x2a, 0x4a));
    setPalette(pal);
}

void MessageBar::showProblems(const QString& headline, const QStringList& details) {
    clearActions();
    setTone(true);
    icon_->setPixmap(style()->standardIcon(QStyle::SP_MessageBoxWarning).pixmap(24, 24));
    showLog_->show();
    setContent(headline, details);
    show();
}

void MessageBar::showOffer(const QString& headline, const QStringList& details, const QList<Action>& actions) {
    clearActions();
    setTone(false);
    icon_->setPixmap(style()->standardIcon(QStyle::SP_MessageBoxQuestion).pixmap(24, 24));
    showLog_->hide();
    setContent(headline, details);
    auto* row = static_cast<QHBoxLayout*>(layout());
    int at = row->indexOf(showLog_);
    for (const auto& [text, run] : actions) {
        auto* b = new QPushButton(text, this);
        row->insertWidget(at++, b, 0, Qt::AlignTop);
        connect(b, &QPushButton::clicked, this, [this, run] {
            hide();
            clearActions(); // deleted later: this slot runs inside the button's click
            if (run) run();
        });
        actionButtons_ << b;
    }
    show();
}

void MessageBar::clearActions() {
    for (QPushButton* b : actionButtons_) {
        b->hide();
        b->deleteLater();
    }
    actionButtons_.clear();
}

void MessageBar::setContent(const QString& headline, const QStringList& details) {
    constexpr int kShown = 4;
    QString html = QStringLiteral("<b>%1</b>").arg(headline.toHtmlEscaped());
    for (int i = 0; i < details.size() && i < kShown; ++i) html += QStringLiteral("<br>") + details[i].toHtmlEscaped();
    if (details.size() > kShown) html += QStringLiteral("<br>") + tr("...and %n more (see the Log panel)", nullptr, int(details.size() - kShown));
    label_->setText(html);
}

QString MessageBar::text() const { return label_->text(); }

} // namespace scantag::widgets
