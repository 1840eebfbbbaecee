#pragma once
// WelcomePanel: what the central area shows while no scans are open — the two ways in (the sample
// project and Open scans...) and the recent files. It only emits requests. GUI thread only.
#include <QWidget>

class QLabel;
class QListWidget;
class QPushButton;

namespace scantag::widgets {

class WelcomePanel : public QWidget {
    Q_OBJECT
public:
    explicit WelcomePanel(QWidget* parent = nullptr);

    // Empty `sampleDir`: the sample button is disabled and `whyMissing` says why.
    void setSampleProject(const QString& sampleDir, const QString& whyMissing = {});
    void setRecentFiles(const QStringList& files);

    QPushButton* sampleButton() const { return sample_; }
    QPushButton* openButton() const { return open_; }

signals:
    void openSampleRequested();
    void openScansRequested();
    void openRecentRequested(const QString& path);

private:
    QPushButton* sample_;
    QPushButton* open_;
    QLabel* sampleNote_;
    QLabel* recentTitle_;
    QListWidget* recent_;
};

} // namespace scantag::widgets
