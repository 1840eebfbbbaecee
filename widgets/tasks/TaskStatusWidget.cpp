#include "widgets/tasks/TaskStatusWidget.h"

#include "widgets/tasks/TaskRunner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>

namespace scantag::widgets {

TaskStatusWidget::TaskStatusWidget(TaskRunner* runner, QWidget* parent)
    : QWidget(parent), runner_(runner), label_(new QLabel(this)), bar_(new QProgressBar(this)),
      cancel_(new QPushButton(tr("Cancel"), this)) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(label_);
    layout->addWidget(bar_);
    layout->addWidget(cancel_);
    bar_->setRange(0, 100);
    bar_->setFixedWidth(160);
    bar_->setTextVisible(true);
    label_->setMinimumWidth(200);
    cancel_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
    setSizePolicy(QSizePolicy::Maximum, QSizePolicy::Preferred);
    cancel_->setToolTip(tr("Cancel the running task and any queued behind it"));

    connect(cancel_, &QPushButton::clicked, runner_, &TaskRunner::cancelAll);
    connect(runner_, &TaskRunner::taskStarted, this, [this](TaskRunner::TaskId, const QString& name) {
        label_->setText(name);
        bar_->setValue(0);
        bar_->setEnabled(true);
        bar_->setTextVisible(true);
        cancel_->setEnabled(true);
    });
    connect(runner_, &TaskRunner::progressChanged, this, [this](TaskRunner::TaskId, int percent) {
        bar_->setValue(percent);
    });
    connect(runner_, &TaskRunner::busyChanged, this, [this](bool busy) {
        if (!busy) showIdle();
    });
    showIdle();
}

QString TaskStatusWidget::taskText() const { return label_->text(); }
int TaskStatusWidget::progressValue() const { return bar_->value(); }

void TaskStatusWidget::showIdle() {
    label_->setText(tr("Ready"));
    bar_->setValue(0);
    bar_->setEnabled(false);
    bar_->setTextVisible(false); // "0%" next to "Ready" would read as a stalled task
    cancel_->setEnabled(false);
}

} // namespace scantag::widgets
