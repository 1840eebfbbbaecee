#include "widgets/panels/TagsPanel.h"

#include "core/rfid/EpcDecoder.h"
#include "core/rfid/TagTableCsv.h"
#include "widgets/panels/TagCommands.h"
#include "widgets/panels/TagTableModel.h"
#include "widgets/shell/TagCollection.h"

#include <QAction>
#include <QCheckBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSplitter>
#include <QStyle>
#include <QTableView>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace scantag::widgets {

namespace {

constexpr int kEpcRole = Qt::UserRole + 1;
const QString kSource = QStringLiteral("Tags");

QString lastDigits(const std::string& epc) {
    const QString e = QString::fromStdString(epc);
    return e.size() <= 10 ? e : QChar(0x2026) + e.right(8);
}

} // namespace

TagsPanel::TagsPanel(QWidget* parent)
    : QWidget(parent), tags_(new TagCollection(this)), model_(new TagTableModel(tags_, this)),
      proxy_(new TagFilterModel(this)), ownStack_(new QUndoStack(this)) {
    proxy_->setSourceModel(model_);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    layout->addWidget(summary_);

    auto* buttons = new QHBoxLayout;
    import_ = new QPushButton(tr("Import…"), this);
    import_->setToolTip(tr("Merge a canonical tag table (CSV) into the table; one undo step"));
    export_ = new QPushButton(tr("Export…"), this);
    export_->setToolTip(tr("Write the table as a canonical tag table (CSV)"));
    undo_ = new QToolButton(this);
    redo_ = new QToolButton(this);
    undo_->setObjectName(QStringLiteral("tagsUndo"));
    redo_->setObjectName(QStringLiteral("tagsRedo"));
    buttons->addWidget(import_);
    buttons->addWidget(export_);
    buttons->addStretch(1);
    buttons->addWidget(undo_);
    buttons->addWidget(redo_);
    layout->addLayout(buttons);

    auto* split = new QSplitter(Qt::Vertical, this);
    auto* tablePage = new QWidget(split);
    auto* tableLayout = new QVBoxLayout(tablePage);
    tableLayout->setContentsMargins(0, 0, 0, 0);
    filter_ = new QLineEdit(tablePage);
    filter_->setPlaceholderText(tr("Filter the table (any cell)"));
    filter_->setClearButtonEnabled(true);
    table_ = new QTableView(tablePage);
    table_->setModel(proxy_);
    table_->setSortingEnabled(true);
    table_->sortByColumn(-1, Qt::AscendingOrder); // file order until the user sorts
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                            QAbstractItemView::AnyKeyPressed);
    table_->setAlternatingRowColors(true);
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 8);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    tableLayout->addWidget(filter_);
    tableLayout->addWidget(table_, 1);

    auto* findPage = new QWidget(split);
    auto* findLayout = new QVBoxLayout(findPage);
    findLayout->setContentsMargins(0, 0, 0, 0);
    auto* findRow = new QHBoxLayout;
    search_ = new QLineEdit(findPage);
    search_->setPlaceholderText(tr("Find a marker: EPC hex, EPC URI or label"));
    search_->setClearButtonEnabled(true);
    markers_ = new QCheckBox(tr("Markers"), findPage);
    markers_->setChecked(true);
    markers_->setToolTip(tr("Draw tags that have a position as labelled markers in the 3D view"));
    findRow->addWidget(search_, 1);
    findRow->addWidget(markers_);
    hits_ = new QListWidget(findPage);
    hits_->setToolTip(tr("Choose a hit to fly the 3D view to its marker"));
    findLayout->addLayout(findRow);
    findLayout->addWidget(hits_, 1);
    split->addWidget(tablePage);
    split->addWidget(findPage);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    layout->addWidget(split, 1);

    message_ = new QLabel(this);
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(message_);

    connect(filter_, &QLineEdit::textChanged, proxy_, &QSortFilterProxyModel::setFilterFixedString);
    connect(import_, &QPushButton::clicked, this, &TagsPanel::chooseImportFile);
    connect(export_, &QPushButton::clicked, this, &TagsPanel::chooseExportFile);
    connect(markers_, &QCheckBox::toggled, this, &TagsPanel::markersVisibleChanged);
    connect(model_, &TagTableModel::editRefused, this, [this](const QString& why) { showMessage(LogLevel::Warning, why); });
    connect(tags_, &TagCollection::changed, this, [this] {
        refreshSummary();
        refreshHits();
    });
    connect(tags_, &TagCollection::reset, this, [this] {
        // Fitting columns reads every row; past a few thousand the user can drag the headers.
        if (tags_->count() <= 2000) table_->resizeColumnsToContents();
    });
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& current) {
        emit tagSelected(current.isValid() ? current.data(TagTableModel::kEpcRole).toString() : QString());
    });
    connect(search_, &QLineEdit::textChanged, this, &TagsPanel::refreshHits);
    connect(search_, &QLineEdit::returnPressed, this, [this] {
        if (hits_->count() > 0) chooseHit(hits_->item(0)->data(kEpcRole).toString());
    });
    connect(hits_, &QListWidget::itemActivated, this,
            [this](QListWidgetItem* item) { chooseHit(item->data(kEpcRole).toString()); });
    connect(hits_, &QListWidget::itemClicked, this,
            [this](QListWidgetItem* item) { chooseHit(item->data(kEpcRole).toString()); });

    setUndoStack(nullptr);
    refreshSummary();
}

void TagsPanel::setUndoStack(QUndoStack* stack) {
    stack_ = stack ? stack : ownStack_;
    model_->setUndoStack(stack_);
    bindUndoActions();
}

void TagsPanel::bindUndoActions() {
    for (QToolButton* b : {undo_, redo_}) {
        if (QAction* old = b->defaultAction()) {
            removeAction(old);
            old->deleteLater();
        }
    }
    QAction* undo = stack_->createUndoAction(this, tr("Undo"));
    QAction* redo = stack_->createRedoAction(this, tr("Redo"));
    if (stack_ == ownStack_) {
        // Only the panel's own stack gets keys here: a shared stack's owner provides them.
        undo->setShortcut(QKeySequence::Undo);
        redo->setShortcut(QKeySequence::Redo);
        for (QAction* a : {undo, redo}) {
            a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
            addAction(a);
        }
    }
    // Icons only: the actions' texts ("Undo Edit height of tag ...") are long; they show as tooltips.
    undo->setIcon(style()->standardIcon(QStyle::SP_ArrowBack));
    redo->setIcon(style()->standardIcon(QStyle::SP_ArrowForward));
    undo_->setDefaultAction(undo);
    redo_->setDefaultAction(redo);
    undo_->setToolButtonStyle(Qt::ToolButtonIconOnly);
    redo_->setToolButtonStyle(Qt::ToolButtonIconOnly);
}

void TagsPanel::setScanCount(int scans) {
    scanCount_ = scans;
    refreshSummary();
}

void TagsPanel::refreshSummary() {
    const int n = tags_->count();
    if (n == 0) {
        summary_->setText(scanCount_ == 0 ? tr("No tags. Import a tag table (canonical CSV), or open a project run with --tags.")
                                          : tr("No tags for these scans. Import a tag table (canonical CSV)."));
        return;
    }
    int placed = 0, incomplete = 0;
    for (const auto& t : tags_->tags()) {
        placed += t.position.has_value();
        incomplete += !!rfid::validateTag(t) || t.epc.empty();
    }
    QString s = tr("%n tag(s), %1 with a position (markers)", nullptr, n).arg(placed);
    if (incomplete > 0) s += tr("; %n incomplete (tinted; not exportable)", nullptr, incomplete);
    s += tags_->hasMatches() ? tr(". Status from the structure stage.")
                             : tr(". Status: no structure detection has run, so no tag is matched yet.");
    summary_->setText(s);
}

QStringList TagsPanel::searchHits(const QString& query) const {
    QStringList out;
    QString q = query.trimmed();
    if (q.isEmpty()) return out;
    QString hexQuery = q;
    hexQuery.remove(QLatin1Char(' '));
    for (const auto& t : tags_->tags()) {
        const QString epc = QString::fromStdString(t.epc);
        bool hit = epc.contains(hexQuery, Qt::CaseInsensitive) ||
                   QString::fromStdString(t.label).contains(q, Qt::CaseInsensitive);
        if (!hit) {
            if (auto d = rfid::decodeEpc(t.epc))
                hit = QString::fromStdString(d->pureUri).contains(q, Qt::CaseInsensitive) ||
                      QString::fromStdString(d->tagUri).contains(q, Qt::CaseInsensitive);
        }
        if (hit) out << epc;
    }
    return out;
}

void TagsPanel::refreshHits() {
    hits_->clear();
    const QStringList epcs = searchHits(search_->text());
    for (const QString& epc : epcs) {
        const rfid::TagRecord& t = tags_->at(tags_->rowOfEpc(epc.toStdString()));
        const auto d = rfid::decodeEpc(t.epc);
        QString text = t.label.empty() ? QString::fromUtf8(rfid::toString(t.element).data()) : QString::fromStdString(t.label);
        text += QStringLiteral("  ·  ") + lastDigits(t.epc);
        if (d) text += QStringLiteral("  ·  ") + QString::fromStdString(d->pureUri);
        if (!t.position) text += tr("  (no position)");
        auto* item = new QListWidgetItem(text, hits_);
        item->setData(kEpcRole, epc);
        item->setToolTip(epc);
    }
    if (!search_->text().trimmed().isEmpty() && epcs.isEmpty()) {
        auto* none = new QListWidgetItem(tr("No tag matches \"%1\"").arg(search_->text().trimmed()), hits_);
        none->setFlags(Qt::NoItemFlags);
    }
}

void TagsPanel::chooseHit(const QString& epc) {
    const int row = tags_->rowOfEpc(epc.toStdString());
    if (row < 0) return;
    selectTag(epc);
    if (tags_->at(row).position) emit flyToRequested(QString::fromStdString(tags_->at(row).epc));
    else showMessage(LogLevel::Info, tr("Tag %1 has no position, so it has no marker.").arg(epc));
}

void TagsPanel::selectTag(const QString& epc) {
    const int row = tags_->rowOfEpc(epc.toStdString());
    if (row < 0) {
        table_->selectionModel()->clearSelection();
        return;
    }
    QModelIndex view = proxy_->mapFromSource(model_->index(row, 0));
    if (!view.isValid()) { // hidden by the filter: the user asked for this tag, so show it
        filter_->clear();
        view = proxy_->mapFromSource(model_->index(row, 0));
    }
    table_->selectionModel()->setCurrentIndex(view, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    table_->scrollTo(view);
}

QString TagsPanel::selectedEpc() const {
    const QModelIndex current = table_->selectionModel()->currentIndex();
    return current.isValid() && table_->selectionModel()->isRowSelected(current.row(), current.parent())
               ? current.data(TagTableModel::kEpcRole).toString()
               : QString();
}

bool TagsPanel::importFile(const QString& path) {
    auto read = rfid::readTagTable(path.toStdString());
    if (!read) {
        showMessage(LogLevel::Error, tr("Import failed: %1").arg(QString::fromStdString(read.error().describe())));
        return false;
    }
    const int n = int(read->size());
    int replaced = 0;
    auto merged = mergeTags(tags_->tags(), *read, &replaced);
    const QString name = QFileInfo(path).fileName();
    stack_->push(new ReplaceTagsCommand(tags_, std::move(merged), tr("Import %n tag(s) from %1", nullptr, n).arg(name)));
    showMessage(LogLevel::Info, tr("Imported %n tag(s) from %1 (%2 replaced rows with the same EPC).", nullptr, n)
                                    .arg(path)
                                    .arg(replaced));
    return true;
}

void TagsPanel::addTags(std::vector<rfid::TagRecord> tags, const QString& what) {
    const int n = int(tags.size());
    int replaced = 0;
    auto merged = mergeTags(tags_->tags(), tags, &replaced);
    stack_->push(new ReplaceTagsCommand(tags_, std::move(merged), what));
    showMessage(LogLevel::Info, tr("%1: %n tag(s)", nullptr, n).arg(what));
}

bool TagsPanel::exportFile(const QString& path) {
    const auto st = rfid::writeTagTable(path.toStdString(), tags_->tags());
    if (!st) {
        showMessage(LogLevel::Error, tr("Export to %1 failed: %2").arg(path, QString::fromStdString(st.error().describe())));
        return false;
    }
    showMessage(LogLevel::Info, tr("Exported %n tag(s) to %1.", nullptr, tags_->count()).arg(path));
    return true;
}

void TagsPanel::chooseImportFile() {
    const QString f = QFileDialog::getOpenFileName(this, tr("Import tag table"), QString(), tr("Tag table (*.csv);;All files (*)"));
    if (!f.isEmpty()) importFile(f);
}

void TagsPanel::chooseExportFile() {
    const QString f = QFileDialog::getSaveFileName(this, tr("Export tag table"), QStringLiteral("tags.csv"), tr("Tag table (*.csv)"));
    if (!f.isEmpty()) exportFile(f);
}

QString TagsPanel::messageText() const { return message_->text(); }

void TagsPanel::showMessage(LogLevel level, const QString& text) {
    message_->setText(text);
    message_->setStyleSheet(level >= LogLevel::Error     ? QStringLiteral("color: #d04040;")
                            : level >= LogLevel::Warning ? QStringLiteral("color: #c08000;")
                                                         : QString());
    emit logMessage(level, kSource, text);
}

} // namespace scantag::widgets
