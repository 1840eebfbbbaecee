#pragma once
// MessageBar: a non-modal strip above the view that names what went wrong (e.g. files that could
// not be opened) without blocking the user; it stays until dismissed or replaced. The full text of
// every problem also goes to the Log panel. GUI thread only.
#include <QWidget>

class QLabel;
class QPushButton;

namespace scantag::widgets {

class MessageBar : public QWidget {
    Q_OBJECT
public:
    explicit MessageBar(QWidget* parent = nullptr);

    // `headline` in bold, then up to a few `details` lines (the rest summarised as "and N more").
    void showProblems(const QString& headline, const QStringList& details);
    QString text() const;

signals:
    void showLogRequested();

private:
    QLabel* icon_;
    QLabel* label_;
    QPushButton* showLog_;
    QPushButton* close_;
};

} // namespace scantag::widgets
