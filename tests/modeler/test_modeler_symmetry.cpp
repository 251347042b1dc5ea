//! Modeler QTests: live symmetry (docs/modeler.md, "Symmetry"). The Symmetry toggle through its
//! shortcut; with it on, a drawn tuft gets its mirror twin, and a dragged control point, every
//! tuft panel edit and Delete reach the twin, each one undo step, a fill between twins rebuilt
//! once; with it off, edits touch only the tuft; Unlink Twin; the links through save and open.
//! Every step's project is checked exactly against the core's functions (tuft/symmetry.h).

#include "modeler_support.h"

#include "panels.h"
#include "tools.h"
#include "tufttree.h"

#include "tuft/symmetry.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTest>
#include <QToolBar>
#include <QTreeWidget>
#include <QUndoStack>

#include <glm/geometric.hpp>

#include <functional>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

class SymmetryTest : public ModelerTest {
  Q_OBJECT

private slots:
  void symmetryDrawsATwin();
  void symmetryMovesAndEditsTheTwin();
  void symmetryDeletesBothAndRebuildsTheirFillOnce();
  void symmetryOffTouchesOnlyTheTuft();
  void unlinkTwin();
  void twinsSurviveSaveAndOpen();

private:
  //! Symmetry turned on through its shortcut (Ctrl+M) as a user does.
  bool turnOn(MainWindow& window);
  //! A tuft drawn with symmetry on (a click on the scalp at `direction`, clicks at the
  //! offsets, Enter): returns the drawn tuft's id; 0 unless it made one tuft and its twin, in
  //! one undo step, exactly as addTwin makes it.
  std::int32_t drawWithTwin(MainWindow& window, const Vec3& direction,
                            const std::vector<QPoint>& offsets);
};

bool SymmetryTest::turnOn(MainWindow& window) {
  QAction* symmetry = window.action("symmetry");
  if (!symmetry) return false;
  // Its shortcut, Ctrl+M, when the window can be made active (under a loaded X server it
  // sometimes cannot, as the other key tests note); else the action as its menu item runs it.
  if (!pressKey(&window, Qt::Key_M, Qt::ControlModifier)) {
    qWarning("the window is not active: Symmetry turned on from its action, not its shortcut");
    symmetry->trigger();
  }
  return symmetry->isChecked() && window.tools()->symmetry();
}

std::int32_t SymmetryTest::drawWithTwin(MainWindow& window, const Vec3& direction,
                                        const std::vector<QPoint>& offsets) {
  Document* document = window.document();
  const Project before = document->project();
  const int steps = document->undoStack()->count();
  HairView* view = window.view();
  window.action("draw")->trigger();
  const QPoint root = screenPoint(view, scalp(*document, direction));
  click(view, root);
  for (const QPoint& offset : offsets) click(view, root + offset);
  QTest::keyClick(view, Qt::Key_Return);
  const Project& after = document->project();
  if (after.tufts.size() != before.tufts.size() + 2 || document->undoStack()->count() != steps + 1)
    return 0;
  // The drawn tuft, then its twin: what addTwin makes of the project with the drawn tuft.
  Project drawn = after;
  drawn.tufts.pop_back();
  drawn.tufts.back().mirrorOf.reset();
  const std::int32_t id = drawn.tufts.back().id;
  if (!(addTwin(drawn, id, *document->head().surface).project == after)) return 0;
  if (window.tools()->selection().id != id) return 0;
  return id;
}

void SymmetryTest::symmetryDrawsATwin() {
  auto window = makeWindow();
  Document* document = window->document();
  // Off by default, in the Edit menu beside Mirror and on the tool bar.
  QAction* symmetry = window->action("symmetry");
  QVERIFY(symmetry && symmetry->isCheckable() && !symmetry->isChecked());
  QCOMPARE(symmetry->shortcut(), QKeySequence("Ctrl+M"));
  QVERIFY(window->findChild<QToolBar*>("toolbar")->actions().contains(symmetry));
  QVERIFY(turnOn(*window));

  const std::int32_t id = drawWithTwin(*window, {0.5, -0.5, 0.7}, {{20, -40}, {50, 10}});
  QVERIFY(id == 1);
  const Project project = document->project();
  const Tuft& drawn = project.tufts[0];
  const Tuft& twin = project.tufts[1];
  QCOMPARE(twin.id, 2);
  QCOMPARE(twin.name, std::string("Tuft 1 mirrored"));
  QCOMPARE(drawn.mirrorOf, std::optional<std::int32_t>(2));
  QCOMPARE(twin.mirrorOf, std::optional<std::int32_t>(1));
  // Mirrored about x = H.x, the whole stroke moved by the root's snap onto the scalp, which
  // the mannequin's near symmetry keeps tiny.
  const double hx = document->head().surface->center().x;
  const Vec3 shift =
      twin.points[0] - Vec3(2 * hx - drawn.points[0].x, drawn.points[0].y, drawn.points[0].z);
  QVERIFY(glm::length(shift) < 0.01 * headSize(*document));
  for (std::size_t i = 0; i < drawn.points.size(); ++i) {
    const Vec3 mirrored(2 * hx - drawn.points[i].x, drawn.points[i].y, drawn.points[i].z);
    QVERIFY(glm::length(twin.points[i] - (mirrored + shift)) < 1e-9);
  }
  QCOMPARE(twin.d, drawn.d);
  QCOMPARE(twin.keepOutside, drawn.keepOutside);
  // The list shows the link on both rows.
  const std::vector<TreeRow> rows = treeRows(window->tuftTree());
  QVERIFY(sameRows(rows, expectedTreeRows(*document)));
  QTreeWidget* tree = window->tuftTree();
  QCOMPARE(tree->topLevelItemCount(), 2);
  QVERIFY2(tree->topLevelItem(0)->text(1).endsWith(", twin of 2"),
           qPrintable(tree->topLevelItem(0)->text(1)));
  QVERIFY2(tree->topLevelItem(1)->text(1).endsWith(", twin of 1"),
           qPrintable(tree->topLevelItem(1)->text(1)));
  // One undo step: undo takes both away, redo brings both back.
  document->undoStack()->undo();
  QVERIFY(document->project().tufts.empty());
  document->undoStack()->redo();
  QVERIFY(document->project() == project);
}

void SymmetryTest::symmetryMovesAndEditsTheTwin() {
  auto window = makeWindow();
  Document* document = window->document();
  QVERIFY(turnOn(*window));
  const std::int32_t id = drawWithTwin(*window, {0.3, -0.5, 0.8}, {{20, -40}, {50, 10}});
  QVERIFY(id != 0);
  const std::int32_t twin = twinOf(document->project(), id);
  QVERIFY(twin != 0);
  const HeadSurface& head = *document->head().surface;
  window->action("select")->trigger();
  HairView* view = window->view();

  // Drag the tip, then the root: the twin is the mirror image of the moved tuft each time.
  for (const std::size_t index : {std::size_t(2), std::size_t(0)}) {
    const Vec3 before = document->project().findTuft(id)->points[index];
    const QPoint at = screenPoint(view, before);
    oneStep(
        *window, index ? "drag the tip" : "drag the root",
        [&] { drag(view, at, at + (index ? QPoint(20, 25) : QPoint(-15, 10))); },
        [&](const Project&) { return propagateToTwin(document->project(), id, head); });
    if (QTest::currentTestFailed()) return;
    QVERIFY(glm::length(document->project().findTuft(id)->points[index] - before) >
            0.005 * headSize(*document));
  }

  // Every edit of the tuft panel, as the styles test makes them: the selected tuft edited as
  // the panel says, its twin made its mirror image again, one undo step.
  TuftPanel* panel = window->tuftPanel();
  struct Edit {
    const char* what;
    std::function<void()> change;
    std::function<void(Tuft&)> edit;
  };
  const std::vector<Edit> edits = {
      {"d", [&] { panel->dControl()->slider()->setValue(72); }, [](Tuft& t) { t.d = 72; }},
      {"p", [&] { panel->pControl()->spinBox()->setValue(31); }, [](Tuft& t) { t.p = 31; }},
      {"colour",
       [&] {
         emit panel->colorButton()->colorChosen(Color{0x12, 0x34, 0x56});
       },
       [](Tuft& t) {
         t.color = Color{0x12, 0x34, 0x56};
       }},
      {"shape", [&] { choose(panel->shapeBox(), static_cast<int>(CrossSectionShape::Triangle)); },
       [](Tuft& t) { t.style.shape = CrossSectionShape::Triangle; }},
      {"flatness", [&] { panel->flatnessBox()->setValue(0.35); },
       [](Tuft& t) { t.style.flatness = 0.35; }},
      {"twist", [&] { panel->twistBox()->setValue(-97.5); },
       [](Tuft& t) { t.style.twist = -97.5; }},
      {"curl kind", [&] { choose(panel->curlKindBox(), static_cast<int>(CurlKind::Wave)); },
       [](Tuft& t) { t.style.curl.kind = CurlKind::Wave; }},
      {"curl turns", [&] { panel->curlTurnsBox()->setValue(1.75); },
       [](Tuft& t) { t.style.curl.turns = 1.75; }},
      {"curl amplitude", [&] { panel->curlAmplitudeBox()->setValue(0.4); },
       [](Tuft& t) { t.style.curl.amplitude = 0.4; }},
      {"curl start", [&] { panel->curlStartBox()->setValue(0.25); },
       [](Tuft& t) { t.style.curl.start = 0.25; }},
      {"profile", [&] { choose(panel->profileBox(), static_cast<int>(ProfileShape::Curve)); },
       [](Tuft& t) { setProfileShape(t, ProfileShape::Curve); }},
      {"keep outside", [&] { panel->keepOutsideBox()->setChecked(false); },
       [](Tuft& t) { t.keepOutside.reset(); }},
  };
  for (const Edit& e : edits) {
    oneStep(
        *window, e.what,
        [&] {
          e.change();
          emit panel->editingFinished(); // the next edit is a step of its own
        },
        [&](const Project& before) {
          return propagateToTwin(editTuft(before, id, e.edit), id, head);
        });
    if (QTest::currentTestFailed()) return;
  }
  // The twin's own name stays; an edit of the twin reaches the tuft the same way.
  QCOMPARE(document->project().findTuft(twin)->name, std::string("Tuft 1 mirrored"));
  window->tools()->select({Selection::Kind::Tuft, twin});
  oneStep(
      *window, "d of the twin", [&] { panel->dControl()->spinBox()->setValue(15); },
      [&](const Project& before) {
        return propagateToTwin(editTuft(before, twin, [](Tuft& t) { t.d = 15; }), twin, head);
      });
  QCOMPARE(document->project().findTuft(id)->d, 15);
}

void SymmetryTest::symmetryDeletesBothAndRebuildsTheirFillOnce() {
  auto window = makeWindow();
  Document* document = window->document();
  QVERIFY(turnOn(*window));
  const std::int32_t id = drawWithTwin(*window, {0.55, -0.55, 0.6}, {{0, -40}, {10, -80}});
  QVERIFY(id != 0);
  const std::int32_t twin = twinOf(document->project(), id);
  Fill values;
  values.start = id;
  values.end = twin;
  values.mW = 30;
  QVERIFY2(window->createFill(values), qPrintable(window->lastError()));
  const std::int32_t fill = document->project().fills.front().id;
  const std::size_t generated = document->generatedTufts(fill).size();
  QVERIFY(generated > 0);

  // An edit of a twin rebuilds the document once: both tufts and the fill in one go.
  window->tools()->select({Selection::Kind::Tuft, id});
  QSignalSpy changed(document, &Document::projectChanged);
  const HeadSurface& head = *document->head().surface;
  oneStep(
      *window, "d of a fill's end",
      [&] { window->tuftPanel()->dControl()->slider()->setValue(64); },
      [&](const Project& before) {
        return propagateToTwin(editTuft(before, id, [](Tuft& t) { t.d = 64; }), id, head);
      });
  QCOMPARE(changed.count(), 3); // the edit, its undo, its redo
  QCOMPARE(document->project().fills.size(), std::size_t(1));
  QCOMPARE(document->generatedTufts(fill).size(), generated);

  // Delete takes both tufts and their fill, one step, and says so.
  window->tools()->select({Selection::Kind::Tuft, twin});
  QString said;
  oneStep(
      *window, "delete",
      [&] {
        window->action("delete")->trigger();
        said = window->statusText();
      },
      [&](const Project& before) { return deleteWithTwin(before, twin).project; });
  QVERIFY(document->project().tufts.empty());
  QVERIFY(document->project().fills.empty());
  QCOMPARE(said, QString("Tuft %1 and its twin %2 deleted, with the 1 fill(s) that used them")
                     .arg(twin)
                     .arg(id));
}

void SymmetryTest::symmetryOffTouchesOnlyTheTuft() {
  auto window = makeWindow();
  Document* document = window->document();
  QVERIFY(turnOn(*window));
  const std::int32_t id = drawWithTwin(*window, {0.5, -0.5, 0.7}, {{20, -40}, {50, 10}});
  QVERIFY(id != 0);
  const std::int32_t twin = twinOf(document->project(), id);
  if (!pressKey(window.get(), Qt::Key_M, Qt::ControlModifier)) {
    qWarning("the window is not active: Symmetry turned off from its action, not its shortcut");
    window->action("symmetry")->trigger();
  }
  QVERIFY(!window->action("symmetry")->isChecked() && !window->tools()->symmetry());

  // A property edit and a drag: the tuft alone changes, the links stay.
  window->tools()->select({Selection::Kind::Tuft, id});
  oneStep(
      *window, "d alone", [&] { window->tuftPanel()->dControl()->slider()->setValue(20); },
      [&](const Project& before) { return editTuft(before, id, [](Tuft& t) { t.d = 20; }); });
  window->action("select")->trigger();
  const Vec3 tip = document->project().findTuft(id)->points.back();
  const QPoint at = screenPoint(window->view(), tip);
  const Tuft twinBefore = *document->project().findTuft(twin);
  drag(window->view(), at, at + QPoint(20, 25));
  QVERIFY(!(document->project().findTuft(id)->points.back() == tip));
  QVERIFY(*document->project().findTuft(twin) == twinBefore);
  QCOMPARE(document->project().findTuft(id)->mirrorOf, std::optional<std::int32_t>(twin));

  // A tuft drawn now has no twin.
  const std::size_t tufts = document->project().tufts.size();
  const std::int32_t alone = drawTuft(*window, {-0.3, -0.5, 0.8}, {{20, -40}});
  QVERIFY(alone != 0);
  QCOMPARE(document->project().tufts.size(), tufts + 1);
  QVERIFY(!document->project().findTuft(alone)->mirrorOf);

  // Delete with symmetry off: the twin stays, no longer linked.
  window->tools()->select({Selection::Kind::Tuft, id});
  oneStep(
      *window, "delete alone", [&] { window->action("delete")->trigger(); },
      [&](const Project& before) { return deleteTuft(before, id).project; });
  QVERIFY(document->project().findTuft(twin));
  QVERIFY(!document->project().findTuft(twin)->mirrorOf);
}

void SymmetryTest::unlinkTwin() {
  auto window = makeWindow();
  Document* document = window->document();
  QVERIFY(turnOn(*window));
  const std::int32_t id = drawWithTwin(*window, {0.5, -0.5, 0.7}, {{20, -40}, {50, 10}});
  QVERIFY(id != 0);
  const std::int32_t twin = twinOf(document->project(), id);
  const Project linked = document->project();
  window->tools()->select({Selection::Kind::Tuft, twin});
  oneStep(
      *window, "unlink", [&] { window->action("unlink-twin")->trigger(); },
      [&](const Project& before) { return tuft::unlinkTwin(before, twin); });
  // Both geometries as they were; the list no longer shows the link.
  for (std::size_t i = 0; i < 2; ++i)
    QVERIFY(document->project().tufts[i].points == linked.tufts[i].points);
  QVERIFY(!window->tuftTree()->topLevelItem(0)->text(1).contains("twin"));
  // Symmetry on, an edit now touches the tuft alone.
  window->tools()->select({Selection::Kind::Tuft, id});
  oneStep(
      *window, "d after unlink", [&] { window->tuftPanel()->dControl()->slider()->setValue(33); },
      [&](const Project& before) { return editTuft(before, id, [](Tuft& t) { t.d = 33; }); });
  // Unlinking a tuft without a twin is refused, and makes no step.
  const int steps = document->undoStack()->count();
  QVERIFY(!window->unlinkSelectedTwin());
  QCOMPARE(window->lastError(), QString("Tuft %1 has no twin").arg(id));
  QCOMPARE(document->undoStack()->count(), steps);
}

void SymmetryTest::twinsSurviveSaveAndOpen() {
  auto window = makeWindow();
  Document* document = window->document();
  QVERIFY(turnOn(*window));
  const std::int32_t id = drawWithTwin(*window, {0.5, -0.5, 0.7}, {{20, -40}, {50, 10}});
  QVERIFY(id != 0);
  const std::int32_t twin = twinOf(document->project(), id);
  const QString path = temp_.filePath("twins.tuft.json");
  QVERIFY2(window->saveProjectAs(path), qPrintable(window->lastError()));
  const Project saved = document->project();

  auto opened = makeWindow();
  QVERIFY2(opened->openProject(path), qPrintable(opened->lastError()));
  Document* reopened = opened->document();
  QVERIFY(reopened->project() == saved);
  QCOMPARE(twinOf(reopened->project(), id), twin);
  QVERIFY(turnOn(*opened));
  opened->tools()->select({Selection::Kind::Tuft, id});
  const HeadSurface& head = *reopened->head().surface;
  oneStep(
      *opened, "d after open", [&] { opened->tuftPanel()->dControl()->slider()->setValue(44); },
      [&](const Project& before) {
        return propagateToTwin(editTuft(before, id, [](Tuft& t) { t.d = 44; }), id, head);
      });
  QCOMPARE(reopened->project().findTuft(twin)->d, 44);
}

std::unique_ptr<QObject> tuft::modeler::testing::makeSymmetryTest() {
  return std::make_unique<SymmetryTest>();
}

#include "test_modeler_symmetry.moc"
