#include "widgets/panels/ScansPanel.h"

#include "widgets/params/ParameterForm.h"
#include "widgets/params/SessionParameters.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace scantag::widgets {

ScansPanel::ScansPanel(QWidget* parent)
    : QWidget(parent), table_(new QTableWidget(this)), summary_(new QLabel(this)),
      remove_(new QPushButton(tr("Remove"), this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    table_->setColumnCount(6);
    table_->setHorizontalHeaderLabels({tr("Name"), tr("File"), tr("Points"), tr("Fields"), tr("Grid"), tr("Pose")});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->setVisible(false);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setAlternatingRowColors(true);
    summary_->setWordWrap(true);
    remove_->setToolTip(tr("Close the selected scans (files on disk are not touched)"));
    remove_->setEnabled(false);

    auto* row = new QHBoxLayout;
    row->addWidget(summary_, 1);
    row->addWidget(remove_);
    layout->addWidget(table_, 1);
    layout->addLayout(row);

    connect(table_, &QTableWidget::itemSelectionChanged, this,
            [this] { remove_->setEnabled(!table_->selectionModel()->selectedRows().isEmpty()); });
    connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (item->column() == 0 && !filling_) emit visibilityToggled(item->row(), item->checkState() == Qt::Checked);
    });
    connect(remove_, &QPushButton::clicked, this, [this] {
        std::vector<int> rows;
        for (const auto& idx : table_->selectionModel()->selectedRows()) rows.push_back(idx.row());
        std::sort(rows.begin(), rows.end());
        if (!rows.empty()) emit removeRequested(rows);
    });
    setScans({});
}

void ScansPanel::setImportParameters(SessionParameters* params) {
    if (importOptions_ || !params || params->sets().empty()) return;
    auto* toggle = new QToolButton(this);
    toggle->setText(tr("Import options"));
    toggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    toggle->setArrowType(Qt::RightArrow);
    toggle->setCheckable(true);
    toggle->setAutoRaise(true);
    toggle->setToolTip(tr("Parameters of the importers that have some; the next Open uses them"));
    importOptions_ = new QWidget(this);
    importOptions_->setObjectName(QStringLiteral("scansImportOptions"));
    auto* box = new QVBoxLayout(importOptions_);
    box->setContentsMargins(0, 0, 0, 0);
    for (const ParameterSet& set : params->sets()) {
        auto* group = new QGroupBox(QString::fromStdString(set.name()), importOptions_);
        auto* form = new ParameterForm(group);
        form->setObjectName(QStringLiteral("importParams_") + QString::fromStdString(set.name()));
        form->setParameters(set);
        (new QVBoxLayout(group))->addWidget(form);
        box->addWidget(group);
        connect(form, &ParameterForm::parameterChanged, params, [params, form] { params->set(form->parameters()); });
        connect(params, &SessionParameters::restored, form, [params, form] { form->showValues(params->get(form->parameters().name())); });
    }
    importOptions_->hide();
    connect(toggle, &QToolButton::toggled, this, [this, toggle](bool on) {
        importOptions_->setVisible(on);
        toggle->setArrowType(on ? Qt::DownArrow : Qt::RightArrow);
    });
    auto* layout = static_cast<QVBoxLayout*>(this->layout());
    layout->addWidget(toggle);
    layout->addWidget(importOptions_);
}

namespace {
// "identity", or the translation and the heading: levelled scanners differ by a yaw, so that is
// what an operator checks; a tilt shows as a non-zero roll/pitch remark.
QString poseText(const Eigen::Isometry3d& pose) {
    if (pose.isApprox(Eigen::Isometry3d::Identity(), 1e-12)) return QObject::tr("identity");
    const Eigen::Vector3d t = pose.translation();
    const Eigen::Vector3d x = pose.linear().col(0);
    const double yawDeg = std::atan2(x.y(), x.x()) * 180.0 / M_PI;
    const double tiltDeg = std::acos(std::clamp(pose.linear()(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
    QString text = QStringLiteral("(%1, %2, %3) m, yaw %4°").arg(t.x(), 0, 'f', 3).arg(t.y(), 0, 'f', 3).arg(t.z(), 0, 'f', 3)
                       .arg(yawDeg, 0, 'f', 2);
    if (tiltDeg > 0.01) text += QObject::tr(", tilt %1°").arg(tiltDeg, 0, 'f', 2);
    return text;
}
} // namespace

void ScansPanel::setScans(const std::vector<std::shared_ptr<const Scan>>& scans) {
    filling_ = true;
    table_->clearContents();
    table_->setRowCount(int(scans.size()));
    const QLocale locale;
    std::size_t total = 0;
    for (int r = 0; r < int(scans.size()); ++r) {
        const Scan& s = *scans[std::size_t(r)];
        total += s.cloud.size();
        QStringList fields;
        for (const auto& f : s.cloud.fieldNames()) fields << QString::fromStdString(f);
        const QString grid = s.cloud.isOrganised()
                                 ? QStringLiteral("%1 x %2").arg(s.cloud.grid.rows).arg(s.cloud.grid.cols)
                                 : tr("unorganised");
        const QString file = QString::fromStdString(s.sourceFile.filename().string());
        const QStringList cells{QString::fromStdString(s.name), file, locale.toString(qulonglong(s.cloud.size())),
                                fields.join(' '), grid, poseText(s.worldFromScan)};
        for (int c = 0; c < cells.size(); ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (c == 1) item->setToolTip(QString::fromStdString(s.sourceFile.string()));
            if (c == 2) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            if (c == 0) {
                item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
                item->setCheckState(Qt::Checked);
                item->setToolTip(tr("Show or hide this scan in the 3D view"));
            }
            table_->setItem(r, c, item);
        }
    }
    table_->resizeColumnsToContents();
    if (scans.empty())
        summary_->setText(tr("No scans loaded. Use File > Open scans... (Ctrl+O) or open the sample project."));
    else
        summary_->setText(tr("%n scan(s), %1 points", nullptr, int(scans.size())).arg(locale.toString(qulonglong(total))));
    remove_->setEnabled(false);
    filling_ = false;
}

int ScansPanel::rowCount() const { return table_->rowCount(); }

QString ScansPanel::cellText(int row, int column) const {
    const auto* item = table_->item(row, column);
    return item ? item->text() : QString();
}

} // namespace scantag::widgets
