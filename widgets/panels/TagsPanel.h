#pragma once
// TagsPanel: the dock for RFID tags. A sortable, filterable table of the session's tags
// (TagTableModel over a TagCollection) whose cells are edited in place with validation, each edit
// one undo step; Import / Export of the canonical CSV (docs/formats/tags-csv.md); and a search box
// (EPC hex, EPC URI as EpcDecoder writes it, or label; case-insensitive substrings) listing hits
// whose choice asks the 3D view to fly to the tag's marker. Problems (with the file named) go to
// the panel's message line and to logMessage, never to a dialog. GUI thread only.
//
// Undo: setUndoStack() shares the application's stack; until then the panel uses its own (with
// Ctrl+Z / Ctrl+Shift+Z inside the panel), so it works standalone.
#include "core/rfid/TagRecord.h"
#include "core/tasks/TaskContext.h"
#include "widgets/tasks/TaskRunner.h" // Q_DECLARE_METATYPE(scantag::LogLevel), for logMessage

#include <QPointer>
#include <QUndoStack>
#include <QWidget>

#include <vector>

class QLabel;
class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QCheckBox;
class QPushButton;
class QTableView;
class QToolButton;

namespace scantag::widgets {

class TagCollection;
class TagFilterModel;
class TagTableModel;

class TagsPanel : public QWidget {
    Q_OBJECT
public:
    explicit TagsPanel(QWidget* parent = nullptr);

    TagCollection* collection() const { return tags_; }
    void setUndoStack(QUndoStack* stack); // null: back to the panel's own stack
    QUndoStack* undoStack() const { return stack_; }

    // The number of scans open (the empty-table hint mentions it).
    void setScanCount(int scans);

    // Reads a canonical tag table and merges it in (same EPC: replaced; new: appended) as one undo
    // step. On failure nothing changes and the message names the file. Returns success.
    bool importFile(const QString& path);
    // Writes the table as canonical CSV. Fails (naming the tag or the file) e.g. on incomplete rows.
    bool exportFile(const QString& path);
    // Merges records loaded elsewhere (a project's tag table) as one undo step named `what`.
    void addTags(std::vector<rfid::TagRecord> tags, const QString& what);

    // Selects the tag's row (clearing a filter that hides it) and scrolls to it; emits tagSelected.
    void selectTag(const QString& epc);
    QString selectedEpc() const;

    // EPCs of the tags matching the search text, in table order.
    QStringList searchHits(const QString& query) const;
    // Chooses a hit as the user would: selects its row and, if it has a position, asks to fly there.
    void chooseHit(const QString& epc);

    QString messageText() const;

    QTableView* table() const { return table_; }
    TagTableModel* tableModel() const { return model_; }
    TagFilterModel* filterModel() const { return proxy_; }
    QLineEdit* filterEdit() const { return filter_; }
    QLineEdit* searchEdit() const { return search_; }
    QListWidget* hitList() const { return hits_; }
    QPushButton* importButton() const { return import_; }
    QPushButton* exportButton() const { return export_; }
    QCheckBox* markersCheck() const { return markers_; }

signals:
    void tagSelected(QString epc); // empty when the selection is cleared
    void flyToRequested(QString epc);
    void markersVisibleChanged(bool visible);
    void logMessage(scantag::LogLevel level, const QString& source, const QString& text);

private:
    void showMessage(scantag::LogLevel level, const QString& text);
    void refreshSummary();
    void refreshHits();
    void bindUndoActions();
    void chooseImportFile();
    void chooseExportFile();

    TagCollection* tags_;
    TagTableModel* model_;
    TagFilterModel* proxy_;
    QUndoStack* ownStack_;
    QPointer<QUndoStack> stack_;
    QLabel* summary_;
    QLineEdit* filter_;
    QTableView* table_;
    QPushButton* import_;
    QPushButton* export_;
    QToolButton* undo_;
    QToolButton* redo_;
    QCheckBox* markers_;
    QLineEdit* search_;
    QListWidget* hits_;
    QLabel* message_;
    int scanCount_ = 0;
};

} // namespace scantag::widgets
