#pragma once
// Where the sample project lives: the build tree's `sample/` folder (compile definition
// SCANTAG_SAMPLE_DIR, written at build time by the simulator) for a developer build, and
// `<prefix>/share/scantag/sample` for an installed one (prefix found from the executable's folder,
// then the configured install prefix). The environment variable SCANTAG_SAMPLE_DIR, when set, is
// tried first so packagers and tests can point elsewhere.
#include <QString>
#include <QStringList>

namespace scantag::app {

// The folders to try, in order.
QStringList sampleProjectCandidates();

// The first candidate holding a model.json, or an empty string when none does.
QString findSampleProject(const QStringList& candidates = sampleProjectCandidates());

} // namespace scantag::app
