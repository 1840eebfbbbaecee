// The Registration panel as an operator meets it, on the sample room (the simulator's seed 2012, L
// layout, 3 scans at 0.2 deg, 3 mm range noise: what build/<preset>/sample holds). Clicks arrive as
// the view's pointPicked signal, on cloud points 2 cm off the true centres; the snapped centres are
// checked against the ground truth, the solve against the true poses, then undo and redo. A click on
// a bare wall is refused with its reason. Screenshots of picking and of the result go to
// SCANTAG_TEST_TMP/registration_*.png.
#include "widgets/panels/CorrespondenceModel.h"
#include "widgets/panels/RegistrationPanel.h"
#include "widgets/shell/PickCollection.h"
#include "widgets/shell/ScanCollection.h"
#include "widgets/tasks/TaskRunner.h"
#include "widgets/view/PointCloudView.h"
#include "widgets/view/TargetGlyph.h"

#include "ViewTestScene.h"

#include "core/sim/SceneGenerator.h"
#include "core/sim/ScanSimulator.h"
#include "core/sim/SimulationOutputs.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QScreen>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

using namespace scantag;
using namespace scantag::widgets;
namespace fs = std::filesystem;

namespace {

struct Room {
    sim::SceneSpec scene;
    std::vector<std::shared_ptr<const Scan>> scans;
};

const Room& sampleRoom() {
    static Room r = [] {
        Room out;
        sim::SceneOptions o;
        o.seed = 2012;
        o.layout = sim::RoomLayout::LShaped;
        o.scannerCount = 3;
        auto scene = sim::makeScene(o);
        if (!scene) throw std::runtime_error(scene.error().describe());
        out.scene = *scene;
        sim::ScanOptions so;
        so.stepDeg = 0.2;
        so.rangeNoiseM = 0.003;
        auto scans = sim::simulateScans(out.scene, so);
        if (!scans) throw std::runtime_error(scans.error().describe());
        for (auto& s : *scans) out.scans.push_back(std::make_shared<const Scan>(std::move(s)));
        return out;
    }();
    return r;
}

Eigen::Vector3d trueLocal(const Room& r, std::size_t target, std::size_t scan) {
    return r.scene.scanners[scan].worldFromScan.inverse() * r.scene.targets[target].centre;
}

// Scan 0's frame is the world (the UCS): the truth is scan0_from_scanK.
Eigen::Isometry3d truePose(const Room& r, std::size_t k) {
    return r.scene.scanners[0].worldFromScan.inverse() * r.scene.scanners[k].worldFromScan;
}

std::size_t nearestPoint(const Cloud& c, const Eigen::Vector3d& q) {
    std::size_t best = 0;
    double bestD2 = 1e300;
    for (std::size_t i = 0; i < c.size(); ++i) {
        const double d2 = (c.pointD(i) - q).squaredNorm();
        if (d2 < bestD2) { bestD2 = d2; best = i; }
    }
    return best;
}

// The session the main window would hold, with the panel beside the view in one window.
struct Session {
    ScanCollection scans;
    TaskRunner runner;
    QUndoStack stack;
    QWidget window;
    RegistrationPanel* panel;
    PointCloudView* view;

    explicit Session(const Room& r) {
        auto* layout = new QHBoxLayout(&window);
        panel = new RegistrationPanel(&window);
        view = new PointCloudView(&window);
        panel->setMinimumWidth(560);
        layout->addWidget(panel);
        layout->addWidget(view, 1);
        window.resize(1500, 900);
        QObject::connect(&scans, &ScanCollection::changed, view, [this] { view->setScans(scans.scans()); });
        panel->attach(&scans, view, &stack, &runner);
        scans.add(r.scans);
        panel->setPickMode(true); // clicks arrive as pointPicked, which the panel heeds in pick mode only
    }
    const Scan& scan(std::size_t k) const { return *scans.scans()[k]; }

    // A click 2 cm off the centre (the front surface point nearest to it), as the view reports it.
    void click(const Room& r, std::size_t target, std::size_t k, const QString& next) {
        panel->setNextTarget(next);
        const Eigen::Vector3d truth = trueLocal(r, target, k);
        const Eigen::Vector3d towardsScanner = (scan(k).scannerOrigin - truth).normalized();
        const Eigen::Vector3d side = towardsScanner.cross(Eigen::Vector3d::UnitZ()).normalized();
        const std::size_t idx = nearestPoint(scan(k).cloud, truth + 0.0725 * towardsScanner + 0.02 * side);
        PickResult pick;
        pick.scanIndex = int(k);
        pick.pointIndex = idx;
        pick.world = scan(k).worldFromScan * scan(k).cloud.pointD(idx);
        emit view->pointPicked(pick);
    }

    void screenshot(const std::string& name) {
        view->renderNow();
        QTest::qWait(50);
        const QImage img = window.screen()->grabWindow(window.winId()).toImage();
        fs::create_directories(SCANTAG_TEST_TMP);
        img.save(QString::fromStdString((fs::path(SCANTAG_TEST_TMP) / name).string()));
    }
};

double angleDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180.0 / std::numbers::pi;
}

} // namespace

TEST(RegistrationPanel, PickSnapSolveUndoRedoOnTheSampleRoom) {
    const Room& r = sampleRoom();
    Session s(r);
    s.window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&s.window));
    RegistrationPanel& panel = *s.panel;
    EXPECT_EQ(panel.referenceScan(), 0);
    EXPECT_DOUBLE_EQ(panel.sphereRadiusM(), 0.0725);
    panel.setPickMode(false);
    EXPECT_FALSE(s.view->pickMode());
    panel.setPickMode(true);
    EXPECT_TRUE(s.view->pickMode());

    // Every visible (target, scan), target ids as the simulator names them: the first pick of a
    // target makes a new one (named T<n> in order), later ones choose it.
    int expectedPicks = 0;
    for (std::size_t k = 0; k < r.scans.size(); ++k)
        for (std::size_t t = 0; t < r.scene.targets.size(); ++t) {
            if (!sim::targetVisible(r.scene, t, k)) continue;
            const std::string id = r.scene.targets[t].id;
            const bool known = panel.collection()->target(id) != nullptr;
            ASSERT_TRUE(known || panel.collection()->nextTargetId() == id) << id;
            s.click(r, t, k, known ? QString::fromStdString(id) : QString());
            ++expectedPicks;
            ASSERT_EQ(int(panel.collection()->picks().size()), expectedPicks) << panel.snapText().toStdString();
            const int pi = panel.collection()->pickIndex(id, s.scan(k).name);
            ASSERT_GE(pi, 0);
            const TargetPick& p = panel.collection()->picks()[std::size_t(pi)];
            EXPECT_LT((p.centre - trueLocal(r, t, k)).norm(), 0.003) << id << " in " << s.scan(k).name;
            ASSERT_TRUE(p.fit.has_value());
            EXPECT_GE(p.fit->pointsUsed, 25u);
            EXPECT_TRUE(panel.snapText().contains("fit RMS")) << panel.snapText().toStdString();
            EXPECT_EQ(s.stack.text(s.stack.count() - 1).toStdString(), "Pick " + id + " in " + s.scan(k).name);
        }
    ASSERT_GE(expectedPicks, 12); // T1..T4 are seen from every scanner
    EXPECT_EQ(s.view->targetGlyphs().size(), std::size_t(expectedPicks));
    // A picked target is drawn in its own colour where the view shows its centre.
    {
        s.view->fitAll();
        s.view->renderNow();
        const auto& g = s.view->targetGlyphs().front();
        const auto px = s.view->projectToWidget(g.world);
        ASSERT_TRUE(px.has_value());
        const QImage img = s.view->screen()->grabWindow(s.view->winId()).toImage().convertToFormat(QImage::Format_RGB32);
        const double dpr = s.view->devicePixelRatioF();
        const QPoint c(int(px->x() * dpr), int(px->y() * dpr));
        EXPECT_GT(test::fractionMatching(img, c, 3, [](QRgb v) { return test::isNear(v, 0, 217, 255, 40); }), 0.2);
    }
    s.screenshot("registration_picking.png");

    const int before = s.stack.count();
    QSignalSpy solved(&panel, &RegistrationPanel::solveFinished);
    panel.solve();
    ASSERT_TRUE(solved.wait(120000)) << "no solve within 2 min";
    ASSERT_TRUE(solved.front().front().toBool()) << panel.messageText().toStdString();
    ASSERT_EQ(s.stack.count(), before + 1);
    EXPECT_TRUE(s.stack.text(before).startsWith("Solve registration (RMS ")) << s.stack.text(before).toStdString();
    EXPECT_TRUE(panel.resultText().contains("RMS")) << panel.resultText().toStdString();
    // The issue's accuracy: every pose within 5 mm and 0.05 deg of the truth.
    for (std::size_t k = 1; k < r.scans.size(); ++k) {
        const Eigen::Isometry3d got = s.scan(k).worldFromScan, want = truePose(r, k);
        EXPECT_LT((got.translation() - want.translation()).norm(), 0.005) << s.scan(k).name;
        EXPECT_LT(angleDeg(got, want), 0.05) << s.scan(k).name;
    }
    ASSERT_TRUE(panel.collection()->lastSolve().has_value());
    EXPECT_LE(panel.collection()->lastSolve()->result.rmsM, 0.003);
    // Residual columns are filled, in millimetres.
    CorrespondenceModel& m = *panel.correspondenceModel();
    EXPECT_EQ(m.headerData(int(CorrespondenceColumn::DMm), Qt::Horizontal, Qt::DisplayRole).toString(), "|d| (mm)");
    for (int row = 0; row < m.rowCount(); ++row) {
        bool ok = false;
        const double d = m.index(row, int(CorrespondenceColumn::DMm)).data().toString().toDouble(&ok);
        EXPECT_TRUE(ok) << "row " << row;
        EXPECT_LT(d, 6.0) << "row " << row;
        EXPECT_EQ(m.index(row, int(CorrespondenceColumn::Status)).data().toString(), "ok");
    }
    // The glyphs moved with the poses: each target's observations now coincide.
    for (const auto& g : s.view->targetGlyphs())
        for (const auto& h : s.view->targetGlyphs())
            if (g.text == h.text) EXPECT_LT((g.world - h.world).norm(), 0.01) << g.text.toStdString();
    panel.setPickMode(false);
    s.view->fitAll();
    s.screenshot("registration_solved.png");

    // Undo restores the poses the scans had (identity, as simulated), redo the solution.
    s.stack.undo();
    for (std::size_t k = 1; k < r.scans.size(); ++k)
        EXPECT_TRUE(s.scan(k).worldFromScan.isApprox(Eigen::Isometry3d::Identity())) << s.scan(k).name;
    EXPECT_FALSE(panel.collection()->lastSolve().has_value());
    s.stack.redo();
    for (std::size_t k = 1; k < r.scans.size(); ++k)
        EXPECT_LT((s.scan(k).worldFromScan.translation() - truePose(r, k).translation()).norm(), 0.005);
    EXPECT_TRUE(panel.collection()->lastSolve().has_value());

    // Rename, undo; delete, undo.
    ASSERT_TRUE(panel.renameTarget("T1", "NE pillar"));
    EXPECT_EQ(s.stack.text(s.stack.count() - 1), "Rename target T1 to NE pillar");
    EXPECT_EQ(m.index(0, int(CorrespondenceColumn::Target)).data().toString(), "NE pillar");
    s.stack.undo();
    EXPECT_EQ(m.index(0, int(CorrespondenceColumn::Target)).data().toString(), "T1");
    const auto n = panel.collection()->picks().size();
    ASSERT_TRUE(panel.deletePick("T2", "scan_01"));
    EXPECT_EQ(panel.collection()->picks().size(), n - 1);
    s.stack.undo();
    EXPECT_EQ(panel.collection()->picks().size(), n);

    // The project tables round-trip.
    project::ProjectContent content;
    panel.collection()->saveTo(content);
    EXPECT_EQ(content.picks.size(), n);
    ASSERT_EQ(content.registrations.size(), 1u);
    EXPECT_NEAR(content.registrations[0].rmsM, panel.collection()->lastSolve()->result.rmsM, 1e-12);
    PickCollection loaded;
    loaded.loadFrom(content);
    EXPECT_EQ(loaded.picks().size(), n);
    EXPECT_EQ(loaded.targetIds(), panel.collection()->targetIds());
    for (const auto& p : loaded.picks()) EXPECT_EQ(p.kind, TargetKind::Sphere) << p.target << "@" << p.scan;
    // A disc pick stays a disc through the project (it once came back as a sphere).
    PickCollection::State withDisc = panel.collection()->state();
    withDisc.picks.front().kind = TargetKind::Disc;
    PickCollection edited;
    edited.setState(withDisc);
    project::ProjectContent content2;
    edited.saveTo(content2);
    EXPECT_EQ(content2.metadata.at(PickCollection::kDiscPicksKey),
              observationKey(withDisc.picks.front().target, withDisc.picks.front().scan));
    PickCollection reloaded;
    reloaded.loadFrom(content2);
    ASSERT_EQ(reloaded.picks().size(), n);
    for (const auto& p : reloaded.picks())
        EXPECT_EQ(p.kind, p.target == withDisc.picks.front().target && p.scan == withDisc.picks.front().scan ? TargetKind::Disc
                                                                                                               : TargetKind::Sphere);
}

TEST(RegistrationPanel, SwappedTargetsAreFlaggedAndExcludedOnRequest) {
    // Exclude Flagged once left scan_02 unregistered here (T5 of scan_01 flagged in place of the
    // swap, see TargetQa.ASwapDoesNotGetAGoodTargetSharedOnlyWithTheThrownScanFlagged), and the
    // scan kept the wrong pose of the first solve.
    const Room& r = sampleRoom();
    Session s(r);
    RegistrationPanel& panel = *s.panel;
    // Every visible target, but T1 and T2 swapped in scan_02.
    std::size_t expected = 0;
    for (std::size_t k = 0; k < r.scans.size(); ++k)
        for (std::size_t t = 0; t < r.scene.targets.size(); ++t) {
            if (!sim::targetVisible(r.scene, t, k)) continue;
            ++expected;
            const std::size_t picked = k == 2 && t < 2 ? 1 - t : t;
            const std::string id = r.scene.targets[t].id;
            s.click(r, picked, k, panel.collection()->target(id) ? QString::fromStdString(id) : QString());
        }
    ASSERT_EQ(panel.collection()->picks().size(), expected);
    QSignalSpy solved(&panel, &RegistrationPanel::solveFinished);
    panel.solve();
    ASSERT_TRUE(solved.wait(120000));
    ASSERT_TRUE(solved.front().front().toBool()) << panel.messageText().toStdString();
    QStringList flagged;
    const auto& solve = *panel.collection()->lastSolve();
    for (const auto& x : solve.result.residuals)
        if (x.flagged) flagged << QString::fromStdString(x.target + "@" + solve.scanOrder[x.scan]);
    std::ostringstream why;
    for (const auto& sc : solve.result.scans) why << sc.name << (sc.registered ? " registered; " : " NOT registered: " + sc.reason + "; ");
    for (const auto& x : solve.result.residuals)
        why << x.target << "@" << solve.scanOrder[x.scan] << " d=" << x.dM.norm() * 1000 << " loo=" << (x.looM ? *x.looM * 1000 : -1.0) << "; ";
    flagged.sort();
    EXPECT_EQ(flagged, QStringList({"T1@scan_02", "T2@scan_02"})) << why.str();
    EXPECT_FALSE(panel.warnings().isEmpty());
    const int beforeExclusions = s.stack.index();
    ASSERT_TRUE(panel.excludeFlagged());
    EXPECT_TRUE(s.stack.text(s.stack.count() - 1).startsWith("Exclude flagged"));
    // One exclusion at a time is enough here: T1 and T2 of scan_02 are both wrong.
    panel.setObservationExcluded("T1", "scan_02", true);
    panel.setObservationExcluded("T2", "scan_02", true);
    EXPECT_TRUE(panel.collection()->isExcluded("T1", "scan_02"));
    solved.clear();
    panel.solve();
    ASSERT_TRUE(solved.wait(120000));
    ASSERT_TRUE(solved.front().front().toBool()) << panel.messageText().toStdString();
    // Without the swapped pair every scan is back within the issue's 5 mm / 0.05 deg.
    const auto& again = *panel.collection()->lastSolve();
    EXPECT_LE(again.result.rmsM, 0.003);
    for (std::size_t k = 1; k < r.scans.size(); ++k) {
        EXPECT_LT((s.scan(k).worldFromScan.translation() - truePose(r, k).translation()).norm(), 0.005) << s.scan(k).name;
        EXPECT_LT(angleDeg(s.scan(k).worldFromScan, truePose(r, k)), 0.05) << s.scan(k).name;
    }
    // Undoing back to before the exclusions takes them back.
    s.stack.setIndex(beforeExclusions);
    EXPECT_FALSE(panel.collection()->isExcluded("T1", "scan_02"));
    EXPECT_FALSE(panel.collection()->isExcluded("T2", "scan_02"));
}

TEST(RegistrationPanel, AClickOnABareWallIsRefusedWithTheReason) {
    const Room& r = sampleRoom();
    Session s(r);
    RegistrationPanel& panel = *s.panel;
    // A point of scan 0 on a wall (within 1 cm of a wall plane, 1 to 2 m up) at least 0.6 m from
    // every target: a plane, or a poster or window on it, never a sphere.
    const Eigen::Isometry3d w0 = r.scene.scanners[0].worldFromScan;
    std::optional<std::size_t> found;
    const Cloud& cloud = s.scan(0).cloud;
    for (std::size_t i = 0; i < cloud.size() && !found; i += 97) {
        const Eigen::Vector3d w = w0 * cloud.pointD(i);
        if (w.z() < 1.0 || w.z() > 2.0) continue;
        bool onWall = false, nearTarget = false;
        for (const auto& wall : r.scene.walls) {
            // On the wall itself, not on its plane's extension across the L room's other arm.
            const Eigen::Vector2d d = wall.end - wall.start;
            const double t = (w.head<2>() - wall.start).dot(d) / d.squaredNorm();
            onWall = onWall || (std::abs(wall.plane.head<3>().dot(w) + wall.plane.w()) < 0.01 && t > 0.1 && t < 0.9);
        }
        for (const auto& t : r.scene.targets) nearTarget = nearTarget || (t.centre - w).norm() < 0.6;
        if (onWall && !nearTarget) found = i;
    }
    ASSERT_TRUE(found.has_value()) << "no wall point in scan 0";
    const std::size_t idx = *found;
    EXPECT_FALSE(panel.pickPoint(0, idx));
    EXPECT_TRUE(panel.collection()->picks().empty());
    EXPECT_EQ(s.stack.count(), 0);
    EXPECT_TRUE(panel.snapText().startsWith("Refused, nothing added: target fit: T1 in scan_00: "))
        << panel.snapText().toStdString();
    // Nor does a click in the air, where there are no points.
    EXPECT_FALSE(panel.pickLocal(0, s.scan(0).scannerOrigin + Eigen::Vector3d(0, 0, 0.3)));
    EXPECT_TRUE(panel.snapText().contains("too few points")) << panel.snapText().toStdString();
    EXPECT_TRUE(panel.collection()->picks().empty());
}

TEST(RegistrationPanel, ProposalsAreListedAndBecomePicksOnlyWhenConfirmed) {
    const Room& r = sampleRoom();
    Session s(r);
    RegistrationPanel& panel = *s.panel;
    panel.setScanSelected(1, false);
    panel.setScanSelected(2, false); // the reference alone
    QSignalSpy done(&panel, &RegistrationPanel::proposalsFinished);
    panel.proposeTargets();
    ASSERT_TRUE(done.wait(180000));
    ASSERT_TRUE(done.front().front().toBool()) << panel.messageText().toStdString();
    const auto& props = panel.proposals();
    ASSERT_FALSE(props.empty());
    EXPECT_EQ(panel.proposalList()->count(), int(props.size()));
    EXPECT_TRUE(panel.collection()->picks().empty()); // never added by themselves
    std::size_t glyphs = 0;
    for (const auto& g : s.view->targetGlyphs()) glyphs += g.kind == TargetGlyph::Kind::Proposal;
    EXPECT_EQ(glyphs, props.size());
    // The best candidate is one of the true targets visible from scan 0.
    int match = -1;
    for (std::size_t t = 0; t < r.scene.targets.size(); ++t)
        if ((props.front().proposal.centre - trueLocal(r, t, 0)).norm() < 0.01) match = int(t);
    ASSERT_GE(match, 0) << "best proposal at " << props.front().proposal.centre.transpose();
    const std::size_t before = props.size();
    panel.dismissProposal(int(before) - 1);
    EXPECT_EQ(panel.proposals().size(), before - 1);
    EXPECT_TRUE(panel.collection()->picks().empty());
    panel.setNextTarget({});
    ASSERT_TRUE(panel.confirmProposal(0)) << panel.snapText().toStdString();
    ASSERT_EQ(panel.collection()->picks().size(), 1u);
    EXPECT_LT((panel.collection()->picks()[0].centre - trueLocal(r, std::size_t(match), 0)).norm(), 0.003);
    EXPECT_EQ(s.stack.text(0), "Pick T1 in scan_00 (proposal)");
    EXPECT_EQ(panel.proposals().size(), before - 2);
}
