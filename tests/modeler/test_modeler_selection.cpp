//! Modeler QTests: many tufts at once (docs/modeler.md, "Many tufts at once"). Ctrl-click in
//! the view and in the list, Ctrl+drag box selection, the tuft panel's edits on every selected
//! tuft, the Transform panel (move, turn about H, scale, roots kept on the scalp), Delete and
//! Duplicate of several, Link as Twins, and Symmetry reaching Duplicate and New Fill. Every
//! step's project is checked exactly against the core's functions (tuft/selection_edits.h,
//! tuft/symmetry.h), with its undo and redo.

#include "modeler_support.h"

#include "panels.h"
#include "tools.h"
#include "transform_panel.h"
#include "tufttree.h"

#include "tuft/keep_outside.h"
#include "tuft/presets.h"
#include "tuft/selection_edits.h"
#include "tuft/symmetry.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPushButton>
#include <QSpinBox>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>

#include <glm/geometric.hpp>

#include <functional>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

namespace {

// The list row of the user tuft `id`.
QTreeWidgetItem* tuftRow(QTreeWidget* tree, std::int32_t id) {
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
    if ((*it)->data(0, Qt::UserRole).toInt() == TuftTree::kTuftRow &&
        (*it)->data(0, Qt::UserRole + 1).toInt() == id)
      return *it;
  return nullptr;
}

} // namespace

class SelectionTest : public ModelerTest {
  Q_OBJECT

private slots:
  void ctrlClickSelectsSeveral();
  void boxSelectsTheTuftsInside();
  void listSelectsSeveral();
  void panelEditsEverySelectedTuft();
  void transformPanelMovesTurnsAndScales();
  void deleteAndDuplicateSeveral();
  void linkTwinsAndSymmetricDuplicateAndFill();
  void severalTuftsSaveAsOnePreset();
};

void SelectionTest::ctrlClickSelectsSeveral() {
  auto window = makeWindow();
  const std::vector<std::int32_t> ids = drawThree(*window);
  QVERIFY(ids[0] && ids[1] && ids[2]);
  window->action("select")->trigger();
  ToolController* tools = window->tools();
  HairView* view = window->view();
  click(view, tuftPoint(*window, ids[0]));
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({ids[0]}));
  // Ctrl-click adds (the added one is the primary selection), Shift-click too.
  click(view, tuftPoint(*window, ids[1]), Qt::ControlModifier);
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({ids[0], ids[1]}));
  QCOMPARE(tools->selection().id, ids[1]);
  click(view, tuftPoint(*window, ids[2]), Qt::ShiftModifier);
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({ids[0], ids[1], ids[2]}));
  QVERIFY2(window->statusText().contains("3 selected"), qPrintable(window->statusText()));
  // The list shows all three selected; the window says what applies to them.
  for (const std::int32_t id : ids) QVERIFY(tuftRow(window->tuftTree(), id)->isSelected());
  QVERIFY(window->stateText().startsWith("3 tufts selected"));
  QVERIFY(window->transformPanel()->isEnabled());
  QCOMPARE(window->transformPanel()->title(), QString("Transform 3 tufts"));
  // Ctrl-click on a selected tuft takes it out; the one before becomes the primary one.
  click(view, tuftPoint(*window, ids[2]), Qt::ControlModifier);
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({ids[0], ids[1]}));
  QCOMPARE(tools->selection().id, ids[1]);
  QVERIFY(!tuftRow(window->tuftTree(), ids[2])->isSelected());
  // Ctrl-click on nothing keeps the selection; a plain click on a tuft selects it alone.
  click(view, QPoint(5, 5), Qt::ControlModifier);
  QCOMPARE(tools->selectedTufts().size(), std::size_t(2));
  click(view, tuftPoint(*window, ids[2]));
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({ids[2]}));
  // Select All Tufts (Ctrl+A) takes every drawn tuft.
  QCOMPARE(window->action("select-all")->shortcut(), QKeySequence(QKeySequence::SelectAll));
  window->action("select-all")->trigger();
  QCOMPARE(tools->selectedTufts(), ids);
  // Esc clears it all.
  QTest::keyClick(view, Qt::Key_Escape);
  QVERIFY(tools->selectedTufts().empty());
  QCOMPARE(tools->selection().kind, Selection::Kind::None);
}

void SelectionTest::boxSelectsTheTuftsInside() {
  auto window = makeWindow();
  const std::vector<std::int32_t> ids = drawThree(*window);
  QVERIFY(ids[0] && ids[1] && ids[2]);
  window->action("select")->trigger();
  ToolController* tools = window->tools();
  HairView* view = window->view();
  const Project& project = window->document()->project();
  // A box round the right tuft's points and the middle one's, not the left one's: the box
  // spans the two strokes' screen points, and the left stroke lies wholly outside it.
  QRect box;
  for (const std::int32_t id : {ids[0], ids[2]})
    for (const Vec3& p : project.findTuft(id)->points)
      box |= QRect(screenPoint(view, p), QSize(1, 1));
  box.adjust(-4, -4, 4, 4);
  for (const Vec3& p : project.findTuft(ids[1])->points)
    QVERIFY2(!box.contains(screenPoint(view, p)), "the left tuft must be outside the box");
  const Project before = project;
  drag(view, box.topLeft(), box.bottomRight(), 8, Qt::ControlModifier);
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({ids[0], ids[2]}));
  QVERIFY2(window->statusText().contains("2 tuft(s) in the box"), qPrintable(window->statusText()));
  // A box selects; it changes nothing and orbits nothing.
  QVERIFY(window->document()->project() == before);
  QVERIFY(!window->document()->undoStack()->canUndo() ||
          window->document()->undoStack()->count() == 3);
  // Ctrl+drag again elsewhere replaces; Ctrl+Shift+drag adds.
  const QPoint left = tuftPoint(*window, ids[1]);
  drag(view, left - QPoint(30, 60), left + QPoint(30, 60), 8, Qt::ControlModifier);
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({ids[1]}));
  drag(view, box.topLeft(), box.bottomRight(), 8, Qt::ControlModifier | Qt::ShiftModifier);
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({ids[1], ids[0], ids[2]}));
  // A tuft on the back of the head, drawn in the back view: seen from the front it is behind
  // the head, and a box over the whole head leaves it out.
  window->action("view-back")->trigger();
  const std::int32_t back = drawTuft(*window, {0.0, 0.6, 0.8}, {{0, 40}, {10, 80}});
  QVERIFY(back);
  window->action("select")->trigger();
  window->action("view-front")->trigger();
  QRect all;
  for (const Tuft& t : window->document()->project().tufts)
    for (const Vec3& p : t.points) all |= QRect(screenPoint(view, p), QSize(1, 1));
  all.adjust(-4, -4, 4, 4);
  QVERIFY(all.contains(screenPoint(view, window->document()->project().findTuft(back)->points[0])));
  drag(view, all.topLeft(), all.bottomRight(), 8, Qt::ControlModifier);
  QCOMPARE(tools->selectedTufts(), ids);
  // A box over empty space selects nothing.
  drag(view, QPoint(2, 2), QPoint(30, 30), 8, Qt::ControlModifier);
  QVERIFY(tools->selectedTufts().empty());
  QVERIFY2(window->statusText().contains("No tuft in the box"), qPrintable(window->statusText()));
}

void SelectionTest::listSelectsSeveral() {
  auto window = makeWindow();
  const std::vector<std::int32_t> ids = drawThree(*window);
  QVERIFY(ids[0] && ids[1] && ids[2]);
  QTreeWidget* tree = window->tuftTree();
  ToolController* tools = window->tools();
  auto clickRow = [&](std::int32_t id, Qt::KeyboardModifiers modifiers) {
    QTreeWidgetItem* row = tuftRow(tree, id);
    QVERIFY(row);
    QTest::mouseClick(tree->viewport(), Qt::LeftButton, modifiers,
                      tree->visualItemRect(row).center());
  };
  clickRow(ids[0], Qt::NoModifier);
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({ids[0]}));
  clickRow(ids[2], Qt::ControlModifier);
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({ids[0], ids[2]}));
  QCOMPARE(tools->selection().id, ids[2]);
  // Shift-click takes the range.
  clickRow(ids[0], Qt::NoModifier);
  clickRow(ids[2], Qt::ShiftModifier);
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({ids[0], ids[1], ids[2]}));
  // Two selected tufts are the fill panel's start and end.
  clickRow(ids[0], Qt::NoModifier);
  clickRow(ids[1], Qt::ControlModifier);
  const Fill values = window->fillPanel()->values();
  QCOMPARE(values.start, ids[0]);
  QCOMPARE(values.end, ids[1]);
}

void SelectionTest::panelEditsEverySelectedTuft() {
  auto window = makeWindow();
  const std::vector<std::int32_t> ids = drawThree(*window);
  QVERIFY(ids[0] && ids[1] && ids[2]);
  window->tools()->selectTufts({ids[0], ids[2]}, ids[0]);
  TuftPanel* panel = window->tuftPanel();
  QVERIFY(panel->dControl()->spinBox()->isEnabled());
  const std::vector<std::int32_t> chosen = {ids[0], ids[2]};
  oneStep(
      *window, "d of two tufts", [&] { panel->dControl()->spinBox()->setValue(71); },
      [&](const Project& before) { return editTufts(before, chosen, [](Tuft& t) { t.d = 71; }); });
  QCOMPARE(window->document()->project().findTuft(ids[1])->d, 50);
  // A colour and a cross-section the same way; a rename names the shown tuft only.
  oneStep(
      *window, "colour of two tufts",
      [&] {
        emit panel->colorChosen(Color{10, 200, 30});
      },
      [&](const Project& before) {
        return editTufts(before, chosen, [](Tuft& t) { t.color = Color{10, 200, 30}; });
      });
  oneStep(
      *window, "name of the shown tuft",
      [&] {
        QLineEdit* name = panel->nameEdit();
        name->setText("Fringe lock");
        name->setModified(true); // as typing leaves it
        emit name->editingFinished();
      },
      [&](const Project& before) {
        return editTuft(before, ids[0], [](Tuft& t) { t.name = "Fringe lock"; });
      });
}

void SelectionTest::transformPanelMovesTurnsAndScales() {
  auto window = makeWindow();
  const std::vector<std::int32_t> ids = drawThree(*window);
  QVERIFY(ids[0] && ids[1] && ids[2]);
  const std::vector<std::int32_t> chosen = {ids[0], ids[1]};
  window->tools()->selectTufts(chosen, ids[0]);
  TransformPanel* panel = window->transformPanel();
  QVERIFY(panel->isEnabled());
  const HeadSurface& head = *window->document()->head().surface;
  // A turn of 20 degrees round the head and 150 %: each tuft longer about its own root.
  panel->turnBox()->setValue(20.0);
  panel->scaleBox()->setValue(150.0);
  SelectionTransform expected;
  expected.turnDegrees = 20.0;
  expected.scale = 1.5;
  oneStep(
      *window, "turn and scale", [&] { QTest::mouseClick(panel->applyButton(), Qt::LeftButton); },
      [&](const Project& before) { return transformTufts(before, chosen, expected, head); });
  // The roots stay on the scalp: each is where the ray from H through it leaves the head.
  const Vec3 h = window->document()->head().mesh.center;
  for (const std::int32_t id : chosen) {
    const Vec3 root = window->document()->project().findTuft(id)->points.front();
    const auto hit = head.scalpPoint(glm::normalize(root - h));
    QVERIFY(hit);
    QVERIFY2(glm::length(hit->point - root) < 1e-9, "the root left the scalp");
  }
  // Reset, then a move along x about the turn axis front to back.
  QTest::mouseClick(panel->resetButton(), Qt::LeftButton);
  QCOMPARE(panel->turnBox()->value(), 0.0);
  QCOMPARE(panel->scaleBox()->value(), 100.0);
  panel->moveBox(0)->setValue(1.5);
  panel->axisBox()->setCurrentIndex(1);
  panel->turnBox()->setValue(-10.0);
  SelectionTransform moved;
  moved.offset = {1.5, 0.0, 0.0};
  moved.axis = {1.0, 0.0, 0.0};
  moved.turnDegrees = -10.0;
  oneStep(
      *window, "move and tilt", [&] { QTest::mouseClick(panel->applyButton(), Qt::LeftButton); },
      [&](const Project& before) { return transformTufts(before, chosen, moved, head); });
  // Apply with nothing to do is no step.
  QTest::mouseClick(panel->resetButton(), Qt::LeftButton);
  const int steps = window->document()->undoStack()->count();
  QTest::mouseClick(panel->applyButton(), Qt::LeftButton);
  QCOMPARE(window->document()->undoStack()->count(), steps);
  // Without a selection the panel is off.
  window->tools()->select({});
  QVERIFY(!panel->isEnabled());
}

void SelectionTest::deleteAndDuplicateSeveral() {
  auto window = makeWindow();
  const std::vector<std::int32_t> ids = drawThree(*window);
  QVERIFY(ids[0] && ids[1] && ids[2]);
  const std::vector<std::int32_t> chosen = {ids[0], ids[2]};
  const HeadSurface& head = *window->document()->head().surface;
  window->tools()->selectTufts(chosen, ids[2]);
  // The copies are selected.
  const std::int32_t next = ids[2] + 1;
  oneStep(
      *window, "duplicate two",
      [&] {
        window->action("duplicate")->trigger();
        QCOMPARE(window->tools()->selectedTufts(), std::vector<std::int32_t>({next, next + 1}));
      },
      [&](const Project& before) {
        Project p = duplicateTuft(before, ids[0], head).project;
        return duplicateTuft(p, ids[2], head).project;
      });
  window->tools()->selectTufts(chosen, ids[2]);
  oneStep(
      *window, "delete two", [&] { window->action("delete")->trigger(); },
      [&](const Project& before) { return deleteTufts(before, chosen).project; });
  QVERIFY(window->tools()->selectedTufts().empty());
}

void SelectionTest::linkTwinsAndSymmetricDuplicateAndFill() {
  auto window = makeWindow();
  const std::vector<QPoint> shape = {{0, -40}, {10, -80}};
  const std::vector<QPoint> mirrored = {{0, -40}, {-10, -80}};
  // Two pairs drawn by hand on the two sides, not linked.
  const std::int32_t a = drawTuft(*window, {0.55, -0.55, 0.6}, shape);
  const std::int32_t b = drawTuft(*window, {-0.55, -0.55, 0.6}, mirrored);
  const std::int32_t c = drawTuft(*window, {0.25, -0.6, 0.75}, shape);
  const std::int32_t d = drawTuft(*window, {-0.25, -0.6, 0.75}, mirrored);
  QVERIFY(a && b && c && d);
  // Link as Twins wants two tufts.
  window->tools()->select({Selection::Kind::Tuft, a});
  QVERIFY(!window->linkSelectedTwins());
  QVERIFY(window->lastError().contains("exactly two"));
  window->tools()->selectTufts({a, b}, a);
  oneStep(
      *window, "link a and b", [&] { window->action("link-twins")->trigger(); },
      [&](const Project& before) { return linkTwins(before, a, b); });
  window->tools()->selectTufts({c, d}, c);
  window->action("link-twins")->trigger();
  QCOMPARE(twinOf(window->document()->project(), c), d);
  // With Symmetry on, Duplicate of a gives a copy and the copy's twin, in one step.
  window->action("symmetry")->trigger();
  QVERIFY(window->tools()->symmetry());
  const HeadSurface& head = *window->document()->head().surface;
  window->tools()->select({Selection::Kind::Tuft, a});
  oneStep(
      *window, "symmetric duplicate", [&] { window->action("duplicate")->trigger(); },
      [&](const Project& before) {
        EditResult copy = duplicateTuft(before, a, head);
        return addTwin(copy.project, copy.id, head).project;
      });
  const Project& project = window->document()->project();
  const std::int32_t copy = project.tufts[project.tufts.size() - 2].id;
  QCOMPARE(twinOf(project, copy), project.tufts.back().id);
  // New Fill from a to c makes its mirror image from b to d, the other way round the head.
  chooseFillEnds(*window->fillPanel(), a, c);
  oneStep(
      *window, "symmetric fill", [&] { window->action("new-fill")->trigger(); },
      [&](const Project& before) {
        Fill fill = window->fillPanel()->values();
        fill.keepOutside = kDefaultOutsideMargin;
        EditResult first = addFill(before, fill);
        Fill twin = fill;
        twin.start = b;
        twin.end = d;
        twin.direction = FillDirection::Clockwise;
        return addFill(first.project, twin).project;
      });
  QCOMPARE(window->document()->project().fills.size(), std::size_t(2));
  QVERIFY2(window->statusText().contains("mirror image fill"), qPrintable(window->statusText()));
  // Its density edited in the fill panel: the mirror fill takes it too, in the same step.
  const std::int32_t first = window->document()->project().fills[0].id;
  const std::int32_t second = window->document()->project().fills[1].id;
  window->tools()->select({Selection::Kind::Fill, first});
  oneStep(
      *window, "symmetric fill edit",
      [&] { window->fillPanel()->mWControl()->spinBox()->setValue(23); },
      [&](const Project& before) {
        Fill edited = *before.findFill(first);
        edited.mW = 23;
        Project p = updateFill(before, edited);
        Fill twin = mirroredFill(p, edited);
        twin.id = second;
        twin.name = before.findFill(second)->name;
        return updateFill(p, twin);
      });
  QCOMPARE(window->document()->project().findFill(second)->mW, 23);
  // Delete takes both.
  window->tools()->select({Selection::Kind::Fill, first});
  oneStep(
      *window, "symmetric fill delete", [&] { window->action("delete")->trigger(); },
      [&](const Project& before) { return deleteFill(deleteFill(before, first), second); });
  // With Symmetry off, an edit touches the fill alone.
  window->document()->undoStack()->undo(); // both fills back
  window->action("symmetry")->trigger();
  QVERIFY(!window->tools()->symmetry());
  window->tools()->select({Selection::Kind::Fill, first});
  window->fillPanel()->mWControl()->spinBox()->setValue(31);
  QCOMPARE(window->document()->project().findFill(first)->mW, 31);
  QCOMPARE(window->document()->project().findFill(second)->mW, 23);
}

void SelectionTest::severalTuftsSaveAsOnePreset() {
  auto window = makeWindow();
  const std::vector<std::int32_t> ids = drawThree(*window);
  QVERIFY(ids[0] && ids[1] && ids[2]);
  chooseFillEnds(*window->fillPanel(), ids[0], ids[1]);
  window->action("new-fill")->trigger();
  QCOMPARE(window->document()->project().fills.size(), std::size_t(1));
  // The first two tufts and the fill between them; the third one stays out.
  window->tools()->selectTufts({ids[1], ids[0]}, ids[1]);
  const QString path = temp_.filePath("two.tuft-preset.json");
  window->setNextPresetFile(path);
  window->action("save-preset")->trigger();
  QVERIFY2(window->statusText().contains("Saved 2 tuft(s) and 1 fill(s)"),
           qPrintable(window->statusText() + " / " + window->lastError()));
  const Preset saved = loadPreset(path.toStdString());
  const Preset expected = makePreset(window->document()->project(), {ids[0], ids[1]},
                                     *window->document()->head().surface, "two");
  QCOMPARE(saved.tufts.size(), std::size_t(2));
  QCOMPARE(saved.fills.size(), std::size_t(1));
  QVERIFY(saved.tufts == expected.tufts);
  QVERIFY(saved.fills == expected.fills);
}

std::unique_ptr<QObject> tuft::modeler::testing::makeSelectionTest() {
  return std::make_unique<SelectionTest>();
}

#include "test_modeler_selection.moc"
