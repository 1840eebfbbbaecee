#include "widgets/panels/WelcomePanel.h"

#include <QApplication>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QStyle>
#include <QVBoxLayout>

namespace scantag::widgets {

WelcomePanel::WelcomePanel(QWidget* parent)
    : QWidget(parent), sample_(new QPushButton(tr("Open sample project"), this)),
      open_(new QPushButton(tr("Open scans..."), this)), sampleNote_(new QLabel(this)),
      recentTitle_(new QLabel(tr("Recent files"), this)), recent_(new QListWidget(this)) {
    setAutoFillBackground(true);
    // A fixed-width column in the middle: word-wrapped labels need a definite width to wrap to.
    auto* outer = new QVBoxLayout(this);
    auto* columnWidget = new QWidget(this);
    columnWidget->setFixedWidth(560);
    auto* column = new QVBoxLayout(columnWidget);
    outer->addStretch(1);
    outer->addWidget(columnWidget, 0, Qt::AlignHCenter);
    outer->addStretch(2);

    auto* title = new QLabel(QApplication::applicationDisplayName().isEmpty() ? QStringLiteral("ScanTag Studio")
                                                                              : QApplication::applicationDisplayName(),
                             columnWidget);
    QFont big = title->font();
    big.setPointSizeF(big.pointSizeF() * 2.2);
    big.setBold(true);
    title->setFont(big);
    auto* blurb = new QLabel(tr("Open laser scans of a room (PLY or PTX), or a project folder with a "
                                "model.json, to view them in 3D."),
                             columnWidget);
    blurb->setWordWrap(true);

    const QSize buttonSize(280, 44);
    sample_->setParent(columnWidget);
    open_->setParent(columnWidget);
    sampleNote_->setParent(columnWidget);
    recentTitle_->setParent(columnWidget);
    recent_->setParent(columnWidget);
    sample_->setMinimumSize(buttonSize);
    open_->setMinimumSize(buttonSize);
    sample_->setIcon(style()->standardIcon(QStyle::SP_DirOpenIcon));
    open_->setIcon(style()->standardIcon(QStyle::SP_DialogOpenButton));
    open_->setToolTip(tr("Open PLY/PTX scans or a model.json (Ctrl+O)"));
    sampleNote_->setWordWrap(true);
    sampleNote_->setEnabled(false);
    recent_->setMaximumHeight(140);

    for (QLabel* l : {title, blurb, sampleNote_, recentTitle_}) l->setAlignment(Qt::AlignHCenter);
    column->addWidget(title);
    column->addWidget(blurb);
    column->addSpacing(16);
    column->addWidget(sample_, 0, Qt::AlignHCenter);
    column->addWidget(sampleNote_);
    column->addWidget(open_, 0, Qt::AlignHCenter);
    column->addSpacing(16);
    column->addWidget(recentTitle_);
    column->addWidget(recent_);

    connect(sample_, &QPushButton::clicked, this, &WelcomePanel::openSampleRequested);
    connect(open_, &QPushButton::clicked, this, &WelcomePanel::openScansRequested);
    connect(recent_, &QListWidget::itemActivated, this,
            [this](QListWidgetItem* item) { emit openRecentRequested(item->data(Qt::UserRole).toString()); });
    setSampleProject({}, tr("The sample project was not found."));
    setRecentFiles({});
}

void WelcomePanel::setSampleProject(const QString& sampleDir, const QString& whyMissing) {
    sample_->setEnabled(!sampleDir.isEmpty());
    sample_->setToolTip(sampleDir);
    sampleNote_->setText(sampleDir.isEmpty() ? whyMissing : QString());
    sampleNote_->setVisible(sampleDir.isEmpty() && !whyMissing.isEmpty());
}

void WelcomePanel::setRecentFiles(const QStringList& files) {
    recent_->clear();
    for (const QString& f : files) {
        auto* item = new QListWidgetItem(QFileInfo(f).fileName() + QStringLiteral("  —  ") + f, recent_);
        item->setData(Qt::UserRole, f);
        item->setToolTip(f);
    }
    recent_->setVisible(!files.isEmpty());
    recentTitle_->setVisible(!files.isEmpty());
}

} // namespace scantag::widgets
