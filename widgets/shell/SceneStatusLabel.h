#pragma once
// SceneStatusLabel: the permanent status-bar summary "3 scans · 1,234,567 points · Colour: Height".
// GUI thread only.
#include <QLabel>

namespace scantag::widgets {

class SceneStatusLabel : public QLabel {
    Q_OBJECT
public:
    explicit SceneStatusLabel(QWidget* parent = nullptr);

    void setCounts(int scans, std::size_t points);
    void setColourModeName(const QString& name);

private:
    void refresh();
    int scans_ = 0;
    std::size_t points_ = 0;
    QString colour_;
};

} // namespace scantag::widgets
