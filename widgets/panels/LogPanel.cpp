#include "widgets/panels/LogPanel.h"

#include <QApplication>
#include <QClipboard>
#include <QDateTime>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QStyle>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace scantag::widgets {

namespace {
enum Column { TimeCol, LevelCol, SourceCol, MessageCol };
}

LogPanel::LogPanel(QWidget* parent)
    : QWidget(parent), tree_(new QTreeWidget(this)), emptyLabel_(new QLabel(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    tree_->setColumnCount(4);
    tree_->setHeaderLabels({tr("Time"), tr("Level"), tr("Source"), tr("Message")});
    tree_->setRootIsDecorated(false);
    tree_->setUniformRowHeights(true);
    tree_->setAlternatingRowColors(true);
    tree_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    tree_->header()->setStretchLastSection(true);
    tree_->header()->setSectionResizeMode(TimeCol, QHeaderView::ResizeToContents);
    tree_->header()->setSectionResizeMode(LevelCol, QHeaderView::ResizeToContents);
    tree_->header()->setSectionResizeMode(SourceCol, QHeaderView::Interactive);
    tree_->setColumnWidth(SourceCol, 140);
    emptyLabel_->setText(tr("No messages yet. Task progress, warnings and file errors appear here."));
    emptyLabel_->setWordWrap(true);
    emptyLabel_->setEnabled(false);

    auto* buttons = new QHBoxLayout;
    auto* copy = new QPushButton(tr("Copy"), this);
    copy->setToolTip(tr("Copy the selected messages (or all) to the clipboard"));
    auto* clearButton = new QPushButton(tr("Clear"), this);
    buttons->addWidget(emptyLabel_, 1);
    buttons->addWidget(copy);
    buttons->addWidget(clearButton);
    layout->addWidget(tree_, 1);
    layout->addLayout(buttons);

    connect(clearButton, &QPushButton::clicked, this, &LogPanel::clear);
    connect(copy, &QPushButton::clicked, this, [this] {
        QStringList lines;
        const bool onlySelected = !tree_->selectedItems().isEmpty();
        for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
            auto* item = tree_->topLevelItem(i);
            if (onlySelected && !item->isSelected()) continue;
            lines << item->text(TimeCol) + "  " + entryText(i);
        }
        QApplication::clipboard()->setText(lines.join('\n'));
    });
}

QString LogPanel::levelName(LogLevel level) {
    switch (level) {
    case LogLevel::Debug: return tr("Debug");
    case LogLevel::Info: return tr("Info");
    case LogLevel::Warning: return tr("Warning");
    case LogLevel::Error: return tr("Error");
    }
    return tr("Info");
}

void LogPanel::addMessage(LogLevel level, const QString& source, const QString& text) {
    auto* item = new QTreeWidgetItem;
    item->setText(TimeCol, QDateTime::currentDateTime().toString("HH:mm:ss"));
    item->setText(LevelCol, levelName(level));
    item->setText(SourceCol, source);
    item->setText(MessageCol, text);
    item->setToolTip(MessageCol, text);
    QStyle* s = style();
    switch (level) {
    case LogLevel::Error: item->setIcon(LevelCol, s->standardIcon(QStyle::SP_MessageBoxCritical)); break;
    case LogLevel::Warning: item->setIcon(LevelCol, s->standardIcon(QStyle::SP_MessageBoxWarning)); break;
    case LogLevel::Info: item->setIcon(LevelCol, s->standardIcon(QStyle::SP_MessageBoxInformation)); break;
    case LogLevel::Debug: break;
    }
    tree_->addTopLevelItem(item);
    while (tree_->topLevelItemCount() > maxEntries()) delete tree_->takeTopLevelItem(0);
    tree_->scrollToItem(item);
    emptyLabel_->setText(tr("%n message(s)", nullptr, tree_->topLevelItemCount()));
}

void LogPanel::clear() {
    tree_->clear();
    emptyLabel_->setText(tr("No messages yet. Task progress, warnings and file errors appear here."));
}

int LogPanel::entryCount() const { return tree_->topLevelItemCount(); }

QString LogPanel::entryText(int row) const {
    const auto* item = tree_->topLevelItem(row);
    if (!item) return {};
    return item->text(LevelCol) + "  " + item->text(SourceCol) + ": " + item->text(MessageCol);
}

} // namespace scantag::widgets
