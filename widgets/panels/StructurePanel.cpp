#include "widgets/panels/StructurePanel.h"

#include "core/structure/StructureDetector.h"
#include "widgets/panels/OccupancyImageView.h"
#include "widgets/panels/StructureCommands.h"
#include "widgets/panels/StructureEditBox.h"
#include "widgets/panels/StructureListModel.h"
#include "widgets/params/ParameterForm.h"
#include "widgets/params/SessionParameters.h"
#include "widgets/shell/ScanCollection.h"
#include "widgets/shell/StructureCollection.h"
#include "widgets/shell/TagCollection.h"

#include <QFrame>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTableView>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace scantag::widgets {

namespace {

// The structure stage's verdicts in the Tags panel's terms. Tags of elements a correction removed
// are unmatched now; "ignored" tags (furniture) are not the stage's to judge.
std::vector<model::TagMatch> matchesOf(const model::StructureSection& s) {
    std::vector<model::TagMatch> out;
    auto exists = [&](const std::string& id) {
        if (id == "FLOOR" || id == "CEILING") return true;
        return findWall(s, id) || findOpening(s, id) || findMolding(s, id) ||
               std::any_of(s.columns.begin(), s.columns.end(), [&](const auto& c) { return c.id == id; });
    };
    for (const auto& t : s.tags) {
        if (t.status == "ignored") continue;
        model::TagMatch m;
        m.epc = t.epc;
        m.note = t.change;
        if (!t.matched.empty() && exists(t.matched)) {
            m.status = model::TagMatchStatus::Matched;
            m.elementId = t.matched;
            if (t.status != "matched") m.note = t.status + (t.change.empty() ? "" : ": " + t.change);
        } else {
            m.status = model::TagMatchStatus::Unmatched;
            if (!t.matched.empty()) m.note = "element " + t.matched + " removed by a correction";
        }
        out.push_back(std::move(m));
    }
    return out;
}

struct Detected {
    model::StructureSection section; // walls keep their label images
    std::size_t inputPoints = 0;
    double seconds = 0;
};

} // namespace

StructurePanel::StructurePanel(QWidget* parent)
    : QWidget(parent), structure_(new StructureCollection(this)),
      params_(new SessionParameters({structure::structureParameters()}, this)) {
    // Everything scrolls as one: in a dock shorter than the panel's minimum (the Scans dock above it
    // takes its share), Qt would otherwise lay the rows over each other.
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* content = new QWidget(scroll);
    scroll->setWidget(content);
    outer->addWidget(scroll);
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(6, 6, 6, 6);

    auto* buttons = new QHBoxLayout;
    run_ = new QPushButton(tr("Detect structure"), this);
    run_->setToolTip(tr("Find floor, ceiling, walls, openings, moldings and columns in the registered scans, refined by the tags"));
    cancel_ = new QPushButton(tr("Cancel"), this);
    auto* paramsToggle = new QToolButton(this);
    paramsToggle->setText(tr("Parameters"));
    paramsToggle->setCheckable(true);
    paramsToggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    paramsToggle->setArrowType(Qt::RightArrow);
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    buttons->addStretch(1);
    buttons->addWidget(paramsToggle);
    layout->addLayout(buttons);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 100);
    progress_->setTextVisible(true);
    progress_->hide();
    layout->addWidget(progress_);

    form_ = new ParameterForm(this);
    form_->setParameters(params_->get("structure"));
    auto* formScroll = new QScrollArea(this);
    formScroll->setWidget(form_);
    formScroll->setWidgetResizable(true);
    formScroll->setMinimumHeight(160);
    formScroll->hide();
    connect(paramsToggle, &QToolButton::toggled, this, [formScroll, paramsToggle](bool on) {
        formScroll->setVisible(on);
        paramsToggle->setArrowType(on ? Qt::DownArrow : Qt::RightArrow);
    });
    layout->addWidget(formScroll);

    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    layout->addWidget(summary_);

    auto* split = new QSplitter(Qt::Vertical, this);
    model_ = new StructureListModel(structure_, this);
    list_ = new QTableView(split);
    list_->setObjectName(QStringLiteral("structureList"));
    list_->setModel(model_);
    list_->setSelectionBehavior(QAbstractItemView::SelectRows);
    list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    list_->verticalHeader()->hide();
    list_->setWordWrap(false);
    list_->horizontalHeader()->setStretchLastSection(true);
    list_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    list_->horizontalHeader()->setSectionResizeMode(int(StructureColumn::Tags), QHeaderView::Stretch);
    image_ = new OccupancyImageView(split);
    split->addWidget(list_);
    split->addWidget(image_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    layout->addWidget(split, 1);

    edit_ = new StructureEditBox(this);
    layout->addWidget(edit_);
    message_ = new QLabel(this);
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(message_);

    connect(run_, &QPushButton::clicked, this, [this] { run(); });
    connect(cancel_, &QPushButton::clicked, this, &StructurePanel::cancel);
    connect(form_, &ParameterForm::parameterChanged, this, [this] { params_->set(form_->parameters()); });
    connect(params_, &SessionParameters::restored, this, [this] { form_->setParameters(params_->get("structure")); });
    connect(list_->selectionModel(), &QItemSelectionModel::selectionChanged, this, &StructurePanel::onSelectionChanged);
    connect(list_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &StructurePanel::onSelectionChanged);
    // The list resets on every change; the selection survives it by id.
    connect(model_, &QAbstractItemModel::modelAboutToBeReset, this, [this] { keepSelection_ = selectedElements(); });
    connect(structure_, &StructureCollection::changed, this, &StructurePanel::onStructureChanged);
    connect(edit_, &StructureEditBox::deleteRequested, this, [this] { (void)deleteSelected(); });
    connect(edit_, &StructureEditBox::mergeRequested, this, [this] { (void)mergeSelectedWalls(); });
    connect(edit_, &StructureEditBox::splitRequested, this, [this](double u) { (void)splitSelectedWall(u); });
    connect(edit_, &StructureEditBox::rectRequested, this,
            [this](double u0, double u1, double z0, double z1) { (void)setSelectedOpeningRect(u0, u1, z0, z1); });
    onStructureChanged();
}

void StructurePanel::attach(TaskRunner* runner, QUndoStack* stack, ScanCollection* scans, TagCollection* tags) {
    runner_ = runner;
    stack_ = stack;
    scans_ = scans;
    tags_ = tags;
    if (runner) {
        connect(runner, &TaskRunner::taskStarted, this, [this](TaskRunner::TaskId id, const QString&) {
            if (id != task_) return;
            started_ = true;
            refreshRunState();
        });
        connect(runner, &TaskRunner::progressChanged, this, [this](TaskRunner::TaskId id, int percent) {
            if (id == task_) progress_->setValue(percent);
        });
    }
    if (scans) connect(scans, &ScanCollection::changed, this, [this] { setScanCount(scans_->count()); });
    refreshRunState();
}

void StructurePanel::setScanCount(int scans) {
    scanCount_ = scans;
    refreshRunState();
}

void StructurePanel::refreshRunState() {
    const bool ready = runner_ && stack_ && scans_ && scans_->count() > 0;
    run_->setEnabled(ready && !isRunning());
    cancel_->setEnabled(isRunning() && started_);
    progress_->setVisible(isRunning());
    if (!structure_->hasStructure()) {
        summary_->setText(scanCount_ == 0 ? tr("No scans loaded, so there is no structure to detect.")
                                          : tr("No structure detected yet: press Detect structure."));
    }
}

bool StructurePanel::run() {
    if (isRunning() || !runner_ || !stack_ || !scans_ || scans_->empty()) return false;
    std::vector<std::shared_ptr<const Scan>> scans = scans_->scans();
    std::vector<rfid::TagRecord> tags = tags_ ? tags_->tags() : std::vector<rfid::TagRecord>{};
    const ParameterSet params = params_->get("structure");
    progress_->setValue(0);
    started_ = false;
    message_->clear();
    task_ = runner_->run(
        tr("Detect structure"),
        [scans = std::move(scans), tags = std::move(tags), params](const TaskContext& ctx) -> Result<Detected> {
            // detectStructure reads a contiguous span; the copies live only for this run.
            std::vector<Scan> input;
            input.reserve(scans.size());
            for (const auto& s : scans)
                if (s) input.push_back(*s);
            auto r = structure::detectStructure(input, params, tags, ctx);
            if (!r) return r.error();
            Detected d;
            d.section = model::sectionOf(*r);
            for (std::size_t i = 0; i < d.section.walls.size(); ++i) d.section.walls[i].labels = std::move(r->walls[i].labels);
            d.inputPoints = r->inputPoints;
            d.seconds = r->times.totalS();
            return d;
        },
        [this](Result<Detected> result) {
            task_ = 0;
            started_ = false;
            refreshRunState();
            if (!result) {
                if (result.error().code == ErrorCode::Cancelled) showMessage(LogLevel::Info, tr("Detection cancelled; nothing changed."));
                else showMessage(LogLevel::Error, QString::fromStdString(result.error().describe()));
                emit detectionFinished(false);
                return;
            }
            StructureState st;
            st.present = true;
            st.source = tr("detection");
            st.detected = std::move(result->section);
            const QString name = detectionStepName(st.detected);
            const model::StructureSection& s = st.detected;
            showMessage(LogLevel::Info, tr("%1 walls, %2 openings, %3 moldings, %4 columns from %5 points in %6 s")
                                            .arg(s.walls.size())
                                            .arg(s.openings.size())
                                            .arg(s.moldings.size())
                                            .arg(s.columns.size())
                                            .arg(qulonglong(result->inputPoints))
                                            .arg(result->seconds, 0, 'f', 2));
            stack_->push(new ReplaceStructureCommand(structure_, std::move(st), name));
            emit detectionFinished(true);
        });
    refreshRunState();
    return true;
}

void StructurePanel::cancel() {
    if (runner_ && isRunning() && started_) runner_->cancel();
}

void StructurePanel::loadFromModel(const model::StructureSection& section, const std::filesystem::path& modelFile) {
    if (!stack_) return;
    std::vector<std::string> problems;
    StructureState st = StructureCollection::fromModel(section, modelFile, &problems);
    for (const auto& p : problems) showMessage(LogLevel::Warning, QString::fromStdString(p));
    stack_->push(new ReplaceStructureCommand(structure_, std::move(st),
                                             tr("Load structure from %1").arg(QString::fromStdString(modelFile.filename().string()))));
}

void StructurePanel::onStructureChanged() {
    const model::StructureSection& s = structure_->current();
    if (structure_->hasStructure()) {
        int unmatched = 0;
        for (int r = 0; r < model_->rowCount(); ++r) unmatched += model_->kindAt(r) == StructureRowKind::UnmatchedTag;
        summary_->setText(tr("Floor at %1 m, ceiling %2 m above it; %3 walls, %4 openings, %5 moldings, %6 columns; "
                             "%7 tag(s) matched nothing. %8 correction(s).")
                              .arg(s.floor.z, 0, 'f', 3)
                              .arg(s.ceiling.z - s.floor.z, 0, 'f', 3)
                              .arg(s.walls.size())
                              .arg(s.openings.size())
                              .arg(s.moldings.size())
                              .arg(s.columns.size())
                              .arg(unmatched)
                              .arg(structure_->corrections().size()));
        if (tags_) tags_->setMatches(matchesOf(s));
    }
    refreshRunState();
    selectElements(keepSelection_);
    onSelectionChanged();
}

void StructurePanel::selectElement(const QString& id) { selectElements(id.isEmpty() ? QStringList{} : QStringList{id}); }

void StructurePanel::selectElements(const QStringList& ids) {
    QItemSelectionModel* sel = list_->selectionModel();
    QItemSelection selection;
    int first = -1;
    for (const QString& id : ids) {
        const int row = model_->rowOf(id);
        if (row < 0) continue;
        if (first < 0) first = row;
        selection.select(model_->index(row, 0), model_->index(row, int(StructureColumn::Count) - 1));
    }
    sel->select(selection, QItemSelectionModel::ClearAndSelect);
    if (first >= 0) {
        sel->setCurrentIndex(model_->index(first, 0), QItemSelectionModel::NoUpdate);
        list_->scrollTo(model_->index(first, 0));
    } else {
        sel->setCurrentIndex({}, QItemSelectionModel::NoUpdate);
    }
}

QStringList StructurePanel::selectedElements() const {
    QStringList out;
    const QModelIndex current = list_->selectionModel()->currentIndex();
    if (current.isValid() && list_->selectionModel()->isRowSelected(current.row(), {}) &&
        model_->kindAt(current.row()) != StructureRowKind::UnmatchedTag)
        out << model_->idAt(current.row());
    for (const QModelIndex& i : list_->selectionModel()->selectedRows())
        if (model_->kindAt(i.row()) != StructureRowKind::UnmatchedTag && !out.contains(model_->idAt(i.row()))) out << model_->idAt(i.row());
    return out;
}

QString StructurePanel::selectedElement() const {
    const QStringList all = selectedElements();
    return all.isEmpty() ? QString() : all.front();
}

void StructurePanel::onSelectionChanged() {
    const model::StructureSection& s = structure_->current();
    std::vector<const structure::Wall*> walls;
    const structure::Opening* opening = nullptr;
    const structure::Molding* molding = nullptr;
    int others = 0;
    for (const QString& id : selectedElements()) {
        if (const auto* w = findWall(s, id.toStdString())) walls.push_back(w);
        else if (const auto* o = findOpening(s, id.toStdString()); o && !opening) opening = o;
        else if (const auto* g = findMolding(s, id.toStdString()); g && !molding) molding = g;
        else ++others;
    }
    const structure::Wall* openingWall = opening ? findWall(s, opening->wall) : nullptr;
    if (others || (opening && !walls.empty()) || (molding && (opening || !walls.empty()))) edit_->setSelection({}, nullptr, nullptr);
    else edit_->setSelection(walls, opening, openingWall, molding);
    // The image follows the wall selected, or the wall of the opening or molding selected.
    const structure::Wall* shown = !walls.empty() ? walls.front() : openingWall ? openingWall : molding ? findWall(s, molding->wall) : nullptr;
    if (shown) image_->setWall(*shown, s.openings);
    else if (!structure_->hasStructure() || !findWall(s, image_->wallId().toStdString())) image_->clear();
    image_->setSelectedOpening(opening ? QString::fromStdString(opening->id) : QString());
    emit elementSelected(selectedElement());
}

Status StructurePanel::push(const model::Correction& c) {
    if (!stack_) return makeError(ErrorCode::InvalidArgument, "structure correction: no undo stack");
    auto st = pushCorrection(stack_, structure_, c);
    if (!st) showMessage(LogLevel::Warning, QString::fromStdString(st.error().message));
    else message_->clear();
    return st;
}

Status StructurePanel::deleteSelected() {
    const QString id = selectedElement();
    const auto& s = structure_->current();
    const std::string element = id.toStdString();
    model::Correction c;
    if (findWall(s, element)) c = model::DeleteWall{element};
    else if (findOpening(s, element)) c = model::DeleteOpening{element};
    else if (findMolding(s, element)) c = model::DeleteMolding{element};
    else {
        showMessage(LogLevel::Warning, tr("Select a wall, an opening or a molding to delete."));
        return makeError(ErrorCode::InvalidArgument, "structure correction: delete needs a wall, an opening or a molding");
    }
    return push(c);
}

Status StructurePanel::mergeSelectedWalls() {
    const QStringList ids = selectedElements();
    if (ids.size() != 2) {
        showMessage(LogLevel::Warning, tr("Select exactly two walls to merge."));
        return makeError(ErrorCode::InvalidArgument, "structure correction: merge needs two walls");
    }
    auto st = push(model::MergeWalls{ids[0].toStdString(), ids[1].toStdString()});
    if (st) selectElement(ids[0] + QLatin1Char('+') + ids[1]);
    return st;
}

Status StructurePanel::splitSelectedWall(double atM) {
    const QString wall = selectedElement();
    auto st = push(model::SplitWall{wall.toStdString(), atM});
    if (st) selectElement(wall + QStringLiteral(".1"));
    return st;
}

Status StructurePanel::setSelectedOpeningRect(double u0, double u1, double z0, double z1) {
    return push(model::EditOpening{selectedElement().toStdString(), u0, u1, z0, z1});
}

void StructurePanel::showMessage(LogLevel level, const QString& text) {
    message_->setText(text);
    message_->setStyleSheet(level == LogLevel::Error     ? QStringLiteral("color: #d04040;")
                            : level == LogLevel::Warning ? QStringLiteral("color: #c07000;")
                                                         : QString());
    emit logMessage(level, tr("Structure"), text);
}

QString StructurePanel::messageText() const { return message_->text(); }

} // namespace scantag::widgets
