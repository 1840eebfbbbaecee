#pragma once
// MessageBar: a non-modal strip above the view that names what went wrong (e.g. files that could
// not be opened) without blocking the user; it stays until dismissed or replaced. The full text of
// every problem also goes to the Log panel. GUI thread only.
#include <QList>
#include <QWidget>

#include <functional>
#include <utility>

class QLabel;
class QPushButton;

namespace scantag::widgets {

class MessageBar : public QWidget {
    Q_OBJECT
public:
    explicit MessageBar(QWidget* parent = nullptr);

    // `headline` in bold, then up to a few `details` lines (the rest summarised as "and N more").
    void showProblems(const QString& headline, const QStringList& details);
    // A question rather than a problem (e.g. "recover the autosaved session?"): the headline and
    // details, then one button per action; a click runs the action and hides the bar.
    using Action = std::pair<QString, std::function<void()>>;
    void showOffer(const QString& headline, const QStringList& details, const QList<Action>& actions);
    QString text() const;
    // The offer's buttons, in order (empty for a problem).
    QList<QPushButton*> actionButtons() const { return actionButtons_; }

signals:
    void showLogRequested();

private:
    void setContent(const QString& headline, const QStringList& details);
    void setTone(bool problem);
    void clearActions();
    QList<QPushButton*> actionButtons_;
    QLabel* icon_;
    QLabel* label_;
    QPushButton* showLog_;
    QPushButton* close_;
};

} // namespace scantag::widgets
