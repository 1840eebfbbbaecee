#include "widgets/shell/SceneStatusLabel.h"

#include <QLocale>

namespace scantag::widgets {

SceneStatusLabel::SceneStatusLabel(QWidget* parent) : QLabel(parent) { refresh(); }

void SceneStatusLabel::setCounts(int scans, std::size_t points) {
    scans_ = scans;
    points_ = points;
    refresh();
}

void SceneStatusLabel::setColourModeName(const QString& name) {
    colour_ = name;
    refresh();
}

void SceneStatusLabel::refresh() {
    QString t = scans_ == 0 ? tr("No scans loaded")
                            : tr("%n scan(s)", nullptr, scans_) + QStringLiteral(" \u00b7 ") +
                                  tr("%1 points").arg(QLocale().toString(qulonglong(points_)));
    if (!colour_.isEmpty()) t += QStringLiteral(" \u00b7 ") + tr("Colour: %1").arg(colour_);
    setText(t);
}

} // namespace scantag::widgets
