#pragma once
// StatePanel: a dock page that says, in plain words, what state its feature is in and what will
// live there — the honest face of a panel whose tools are not built yet, instead of fake rows.
// Subclasses decide the words from the session (e.g. how many scans are open). GUI thread only.
#include <QWidget>

class QLabel;

namespace scantag::widgets {

class StatePanel : public QWidget {
    Q_OBJECT
public:
    explicit StatePanel(const QString& title, QWidget* parent = nullptr);

    QString stateText() const;    // the current status sentence
    QString purposeText() const;  // what the panel will hold

protected:
    void setState(const QString& state);
    void setPurpose(const QString& purpose);

private:
    QLabel* title_;
    QLabel* state_;
    QLabel* purpose_;
};

} // namespace scantag::widgets
