//! Modeler QTests: edits through the panels and the list of tufts and fills.
//! The tuft panel's d and p, fills made, refused, edited and baked through the fill panel,
//! mirror, duplicate and delete, and the "Tufts and fills" list repainted after each change;
//! every edit one undo step.

#include "modeler_support.h"

#include "tools.h"
#include "tufttree.h"

#include "tuft/fill.h"
#include "tuft/vtk/polydata.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QSpinBox>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>
#include <QWheelEvent>
#include <QWindow>

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

class EditingTest : public ModelerTest {
  Q_OBJECT

private slots:
  void dSliderChangesDiameter();
  void fillMadeThroughPanelsAppears();
  void fillBetweenDifferentCountsIsRefused();
  void mirrorDuplicateDelete();
  void bakeFill();
  void deleteRepaintsTheList();
  void fillPanelEditsAreSeparateUndoSteps();
  void bakeFillKeepsTheGeneratorsIdsAndNames();
  void wheelOverThePanelsScrollsThem();
};

void EditingTest::dSliderChangesDiameter() {
  auto window = makeWindow();
  const std::int32_t id = drawTuft(*window, {0.3, -0.5, 0.8}, {{20, -40}, {50, 10}});
  QVERIFY(id != 0);
  Document* document = window->document();
  const double scale = document->project().settings.diameterScale;
  // Radius peaks at D/2 = d * scale / 2 (the sweep samples the profile's peak).
  QVERIFY(std::abs(maxRadius(*document, id) - 50 * scale / 2) < 1e-3 * scale);

  QSlider* slider = window->tuftPanel()->dControl()->slider();
  QVERIFY(slider->isEnabled());
  QCOMPARE(slider->value(), 50);
  slider->setValue(80);
  QCOMPARE(document->project().findTuft(id)->d, 80);
  QCOMPARE(window->tuftPanel()->dControl()->spinBox()->value(), 80);
  QVERIFY(std::abs(maxRadius(*document, id) - 80 * scale / 2) < 1e-3 * scale);
  // One tuft changed with the same sizes: its ranges were rewritten in place, and the hair
  // is exactly what a build from scratch makes.
  QVERIFY(document->lastTiming().patched);
  {
    const auto fresh = Document::build(document->project(), "", nullptr);
    const HairMesh& patched = document->mesh();
    QVERIFY(fresh->mesh.positions == patched.positions);
    QVERIFY(fresh->mesh.normals == patched.normals);
    QVERIFY(fresh->mesh.radius == patched.radius);
    QVERIFY(fresh->mesh.triangles == patched.triangles);
    QVERIFY(fresh->mesh.vertexTuft == patched.vertexTuft);
    QVERIFY(fresh->mesh.triangleTuft == patched.triangleTuft);
    vtkPolyData* shown = document->hairPolyData();
    QCOMPARE(shown->GetNumberOfPoints(), static_cast<vtkIdType>(patched.vertexCount()));
    for (vtkIdType i = 0; i < shown->GetNumberOfPoints(); i += 7) {
      const double* p = shown->GetPoint(i);
      QCOMPARE(static_cast<float>(p[2]), patched.positions[static_cast<std::size_t>(i)].z);
    }
  }
  // The merged hair follows.
  double range[2];
  document->hairPolyData()->GetPointData()->GetArray(tuft::vtk::arrays::kRadius)->GetRange(range);
  QVERIFY(std::abs(range[1] - 80 * scale / 2) < 1e-3 * scale);

  // The steps of one drag are one undo step; the spin box sets p.
  slider->setValue(81);
  slider->setValue(82);
  QCOMPARE(document->undoStack()->count(), 2); // draw + the d drag
  window->tuftPanel()->pControl()->spinBox()->setValue(20);
  QCOMPARE(document->project().findTuft(id)->p, 20);
  QCOMPARE(document->undoStack()->count(), 3);
  document->undoStack()->undo();
  QCOMPARE(document->project().findTuft(id)->p, 50);
  document->undoStack()->undo();
  QCOMPARE(document->project().findTuft(id)->d, 50);
  QCOMPARE(slider->value(), 50);
}

void EditingTest::fillMadeThroughPanelsAppears() {
  auto window = makeWindow();
  Document* document = window->document();
  const auto [a, b] = drawTwoBackTufts(*window);
  QVERIFY(a != 0 && b != 0);

  FillPanel* panel = window->fillPanel();
  chooseFillEnds(*panel, a, b);
  panel->mWControl()->slider()->setValue(80);
  panel->mUControl()->spinBox()->setValue(30);
  // The paper's rigid crown tufts first (new fills follow the scalp by default).
  QVERIFY(panel->followScalpBox()->isChecked());
  panel->followScalpBox()->setChecked(false);
  QTest::mouseClick(panel->createButton(), Qt::LeftButton);

  QCOMPARE(document->project().fills.size(), std::size_t(1));
  const Fill fill = document->project().fills.front();
  QCOMPARE(fill.start, a);
  QCOMPARE(fill.end, b);
  QCOMPARE(fill.mW, 80);
  QCOMPARE(fill.mU, 30);
  QCOMPARE(fill.mD, 1);
  const std::vector<std::int32_t> generated = document->generatedTufts(fill.id);
  QVERIFY(generated.size() >= 2);
  // Exactly what the generator makes for these inputs.
  const FillResult expected =
      generateFill(fill, *document->project().findTuft(a), *document->project().findTuft(b),
                   *document->head().surface, document->project().settings);
  QCOMPARE(generated.size(), expected.around.size() + expected.crown.size() + expected.neck.size());
  // They are in the one hair polydata and in the list under their fill.
  const std::set<int> ids = cellTuftIds(document->hairPolyData());
  for (std::int32_t id : generated) QVERIFY(ids.count(id) == 1);
  QCOMPARE(ids.size(), generated.size() + 2);
  QCOMPARE(treeChildren(window->tuftTree(), 1, fill.id), static_cast<int>(generated.size()));
  QCOMPARE(window->tools()->selection().kind, Selection::Kind::Fill);

  // Editing a density in the panel regenerates the fill live.
  const std::size_t count = generated.size();
  panel->mWControl()->slider()->setValue(20);
  QCOMPARE(document->project().fills.front().mW, 20);
  QVERIFY(document->generatedTufts(fill.id).size() < count);
  // So does editing its start tuft: only the changed tuft and the fill are swept again.
  window->tools()->select({Selection::Kind::Tuft, a});
  const std::size_t now = document->generatedTufts(fill.id).size();
  window->tuftPanel()->dControl()->slider()->setValue(70);
  QCOMPARE(document->lastTiming().swept, static_cast<int>(1 + now));
  QCOMPARE(document->lastTiming().reused, 1);

  // Crown tufts that follow the scalp: the fill's flag, its tufts as the generator makes them,
  // one undo step.
  window->tools()->select({Selection::Kind::Fill, fill.id});
  panel->mUControl()->spinBox()->setValue(90);
  emit panel->mUControl()->spinBox()->editingFinished(); // as when the box is left
  const Project rigid = document->project();
  panel->followScalpBox()->setChecked(true);
  QVERIFY(document->project().fills.front().followScalp);
  const Fill following = document->project().fills.front();
  const FillResult expectedFollowing =
      generateFill(following, *document->project().findTuft(a), *document->project().findTuft(b),
                   *document->head().surface, document->project().settings);
  QVERIFY(!expectedFollowing.crown.empty());
  std::size_t crownShown = 0;
  for (const Tuft& t : document->hairstyle().tufts)
    for (const Tuft& c : expectedFollowing.crown)
      if (t.name == c.name && t.points == c.points) ++crownShown;
  QCOMPARE(crownShown, expectedFollowing.crown.size());
  document->undoStack()->undo();
  QVERIFY(document->project() == rigid);
  QVERIFY(!panel->followScalpBox()->isChecked());
}

void EditingTest::fillBetweenDifferentCountsIsRefused() {
  auto window = makeWindow();
  Document* document = window->document();
  const std::int32_t a = drawTuft(*window, {0.5, -0.5, 0.7}, {{0, -40}, {10, -80}});
  const std::int32_t b = drawTuft(*window, {-0.5, -0.5, 0.7}, {{0, -40}});
  QVERIFY(a != 0 && b != 0);
  const Project before = document->project();
  const int steps = document->undoStack()->count();
  FillPanel* panel = window->fillPanel();
  chooseFillEnds(*panel, a, b);
  QTest::mouseClick(panel->createButton(), Qt::LeftButton);
  QVERIFY(document->project() == before);
  QCOMPARE(document->undoStack()->count(), steps);
  // The message names both counts.
  QVERIFY2(window->lastError().contains("3") && window->lastError().contains("2"),
           qPrintable(window->lastError()));
  // With resampling the same fill is accepted.
  panel->resampleBox()->setChecked(true);
  QTest::mouseClick(panel->createButton(), Qt::LeftButton);
  QCOMPARE(document->project().fills.size(), std::size_t(1));
  QVERIFY(document->project().fills.front().resample);
}

void EditingTest::mirrorDuplicateDelete() {
  auto window = makeWindow();
  Document* document = window->document();
  const std::int32_t id = drawTuft(*window, {0.5, -0.5, 0.7}, {{20, -40}, {50, 10}});
  QVERIFY(id != 0);
  const Tuft source = *document->project().findTuft(id);
  const double hx = document->head().surface->center().x;

  window->action("mirror")->trigger();
  QCOMPARE(document->project().tufts.size(), std::size_t(2));
  const Tuft mirror = document->project().tufts.back();
  QVERIFY(mirror.id != id);
  QCOMPARE(window->tools()->selection().id, mirror.id);
  // Mirrored about x = H.x (the root then moved onto the scalp along its ray from H, with
  // the stroke carried along), so the shape mirrors exactly.
  const Vec3 shift =
      mirror.points[0] - Vec3(2 * hx - source.points[0].x, source.points[0].y, source.points[0].z);
  QVERIFY(glm::length(shift) < 0.02 * headSize(*document));
  for (std::size_t i = 0; i < source.points.size(); ++i) {
    const Vec3 m(2 * hx - source.points[i].x, source.points[i].y, source.points[i].z);
    QVERIFY(glm::length(mirror.points[i] - (m + shift)) < 1e-9);
  }
  const auto onScalp =
      document->head().surface->scalpPoint(mirror.points[0] - document->head().surface->center());
  QVERIFY(onScalp && glm::length(onScalp->point - mirror.points[0]) < 1e-6 * headSize(*document));

  window->action("duplicate")->trigger();
  QCOMPARE(document->project().tufts.size(), std::size_t(3));
  const Tuft copy = document->project().tufts.back();
  QCOMPARE(copy.points.size(), mirror.points.size());
  QCOMPARE(copy.d, mirror.d);

  // Delete removes the selected tuft, and with it the fills that use it.
  Fill fill;
  fill.start = id;
  fill.end = mirror.id;
  QVERIFY2(window->createFill(fill), qPrintable(window->lastError()));
  window->tools()->select({Selection::Kind::Tuft, mirror.id});
  window->action("delete")->trigger();
  QCOMPARE(document->project().tufts.size(), std::size_t(2));
  QVERIFY(document->project().fills.empty());
  QVERIFY(!document->project().findTuft(mirror.id));
  window->action("undo")->trigger();
  QCOMPARE(document->project().fills.size(), std::size_t(1));
}

void EditingTest::bakeFill() {
  auto window = makeWindow();
  Document* document = window->document();
  const std::int32_t a = drawTuft(*window, {0.5, -0.5, 0.7}, {{0, -40}});
  const std::int32_t b = drawTuft(*window, {-0.5, -0.5, 0.7}, {{0, -40}});
  Fill values;
  values.start = a;
  values.end = b;
  values.mW = 70;
  QVERIFY2(window->createFill(values), qPrintable(window->lastError()));
  const std::int32_t fillId = document->project().fills.front().id;
  const std::vector<std::int32_t> generated = document->generatedTufts(fillId);
  QVERIFY(!generated.empty());
  const std::size_t triangles = document->mesh().triangleCount();
  std::vector<std::vector<Vec3>> points;
  for (std::int32_t id : generated) points.push_back(document->findTuft(id)->points);

  QTest::mouseClick(window->fillPanel()->bakeButton(), Qt::LeftButton);
  QVERIFY(document->project().fills.empty());
  QCOMPARE(document->project().tufts.size(), 2 + generated.size());
  for (std::size_t i = 0; i < generated.size(); ++i) {
    const Tuft& baked = document->project().tufts[2 + i];
    QVERIFY(baked.fill && *baked.fill == fillId);
    QVERIFY(baked.points == points[i]);
  }
  // Same hair as before the bake.
  QCOMPARE(document->mesh().triangleCount(), triangles);
}

void EditingTest::deleteRepaintsTheList() {
  auto window = openSampleCopy(temp_, "anime-fill", [this] { return makeWindow(); });
  Document* document = window->document();
  QTreeWidget* tree = window->tuftTree();
  QVERIFY(sameRows(treeRows(tree), expectedTreeRows(*document)));
  QVERIFY(listOnScreenIsCurrent(tree));

  // Select "fringe left" (4) in the list, as a user does, and press Delete: its fill "fringe"
  // goes with it.
  QTreeWidgetItem* fringeLeft = nullptr;
  for (int i = 0; i < tree->topLevelItemCount(); ++i)
    if (tree->topLevelItem(i)->text(0) == "fringe left (4)") fringeLeft = tree->topLevelItem(i);
  QVERIFY(fringeLeft);
  // Input through the window system, as the X server delivers it (sent straight to the
  // widgets, the list repaints itself either way).
  QWindow* handle = window->windowHandle();
  const QPoint atRow =
      tree->viewport()->mapTo(window.get(), tree->visualItemRect(fringeLeft).center());
  QTest::mouseMove(handle, atRow);
  QTest::mouseClick(handle, Qt::LeftButton, Qt::NoModifier, atRow);
  QCOMPARE(window->tools()->selection().id, 4);
  QVERIFY(pressKey(window.get(), Qt::Key_Delete));
  QVERIFY(!document->project().findTuft(4));
  QCOMPARE(document->project().fills.size(), std::size_t(2));

  // Every row once, the deleted tuft's and fill's gone, and so on the screen.
  const std::vector<TreeRow> rows = treeRows(tree);
  QVERIFY(sameRows(rows, expectedTreeRows(*document)));
  QCOMPARE(std::count_if(rows.begin(), rows.end(),
                         [](const TreeRow& r) { return r.label == "crown (5)"; }),
           std::ptrdiff_t(1));
  QVERIFY(std::none_of(rows.begin(), rows.end(),
                       [](const TreeRow& r) { return r.label.startsWith("fringe:"); }));
  QVERIFY2(listOnScreenIsCurrent(tree), "the list on the screen shows rows it no longer has");
  // A click on a row selects the tuft the row names.
  QTreeWidgetItem* crown = tree->topLevelItem(3);
  QCOMPARE(crown->text(0), QString("crown (5)"));
  const QPoint atCrown =
      tree->viewport()->mapTo(window.get(), tree->visualItemRect(crown).center());
  QTest::mouseMove(handle, atCrown);
  QTest::mouseClick(handle, Qt::LeftButton, Qt::NoModifier, atCrown);
  QCOMPARE(window->tools()->selection().id, 5);

  // Undo puts the tuft and its fill back, in the list and on the screen.
  QVERIFY(pressKey(window.get(), Qt::Key_Z, Qt::ControlModifier));
  QVERIFY(document->project().findTuft(4));
  QCOMPARE(document->project().fills.size(), std::size_t(3));
  QVERIFY(sameRows(treeRows(tree), expectedTreeRows(*document)));
  QVERIFY2(listOnScreenIsCurrent(tree), "the list on the screen is not the undone one");
}

void EditingTest::fillPanelEditsAreSeparateUndoSteps() {
  auto window = openSampleCopy(temp_, "anime-fill", [this] { return makeWindow(); });
  Document* document = window->document();
  QUndoStack* undo = document->undoStack();
  FillPanel* panel = window->fillPanel();
  window->tools()->select({Selection::Kind::Fill, 1});
  const Fill before = *document->project().findFill(1);
  QVERIFY(before.random && !before.followScalp);

  // Two edits of two controls, a while apart: two undo steps.
  QTest::mouseClick(panel->followScalpBox(), Qt::LeftButton);
  QVERIFY(document->project().findFill(1)->followScalp);
  QTest::qWait(300);
  QTest::mouseClick(panel->randomBox(), Qt::LeftButton);
  QVERIFY(!document->project().findFill(1)->random);
  QCOMPARE(undo->count(), 2);

  undo->undo();
  Fill expected = before;
  expected.followScalp = true;
  QVERIFY(*document->project().findFill(1) == expected);
  QVERIFY(panel->followScalpBox()->isChecked());
  QVERIFY(panel->randomBox()->isChecked());
  undo->undo();
  QVERIFY(*document->project().findFill(1) == before);
  QVERIFY(!panel->followScalpBox()->isChecked());

  // The steps of one slider drag stay one step; the next drag is another.
  QSlider* mW = panel->mWControl()->slider();
  mW->setSliderDown(true);
  for (int value : {90, 80, 70}) mW->setValue(value);
  mW->setSliderDown(false); // released: the drag is over
  QCOMPARE(document->project().findFill(1)->mW, 70);
  QCOMPARE(undo->count(), 1);
  mW->setSliderDown(true);
  mW->setValue(60);
  mW->setSliderDown(false);
  QCOMPARE(undo->count(), 2);
  undo->undo();
  QCOMPARE(document->project().findFill(1)->mW, 70);
  undo->undo();
  QCOMPARE(document->project().findFill(1)->mW, before.mW);
}

void EditingTest::bakeFillKeepsTheGeneratorsIdsAndNames() {
  auto window = openSampleCopy(temp_, "anime-fill", [this] { return makeWindow(); });
  Document* document = window->document();
  const Project project = document->project();
  // What the fill "fringe" (2) draws, and what Bake all makes of it.
  std::vector<Tuft> drawn;
  for (std::int32_t id : document->generatedTufts(2)) drawn.push_back(*document->findTuft(id));
  QVERIFY(!drawn.empty());
  const Project bakedAll = bakeAllFills(project, *document->head().surface);

  window->tools()->select({Selection::Kind::Fill, 2});
  QTest::mouseClick(window->fillPanel()->bakeButton(), Qt::LeftButton);
  const Project& baked = document->project();
  QVERIFY(!baked.findFill(2));
  QCOMPARE(baked.fills.size(), std::size_t(2));
  QCOMPARE(baked.tufts.size(), project.tufts.size() + drawn.size());
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    const Tuft& t = baked.tufts[project.tufts.size() + i];
    QCOMPARE(t.id, drawn[i].id);
    QCOMPARE(t.name, drawn[i].name);
    QVERIFY(t == drawn[i]);
    // The same tuft as Bake all and `tuft bake` make.
    const Tuft* same = bakedAll.findTuft(t.id);
    QVERIFY(same && *same == t);
  }
}

std::unique_ptr<QObject> tuft::modeler::testing::makeEditingTest() {
  return std::make_unique<EditingTest>();
}

#include "test_modeler_editing.moc"

void EditingTest::wheelOverThePanelsScrollsThem() {
  auto window = openSampleCopy(temp_, "anime-fill", [this] { return makeWindow(); });
  Document* document = window->document();
  FillPanel* panel = window->fillPanel();
  window->tools()->select({Selection::Kind::Fill, 1});
  const Project before = document->project();
  QScrollArea* scroll = nullptr;
  for (QWidget* w = panel->parentWidget(); w && !scroll; w = w->parentWidget())
    scroll = qobject_cast<QScrollArea*>(w);
  QVERIFY(scroll);
  window->view()->setFocus();

  // Wheel steps over the start tuft box, the m_W slider and the seed box, none of them with
  // the focus: the values stay, no undo step is made.
  auto wheel = [](QWidget* w) {
    const QPoint at = w->rect().center();
    QWheelEvent event(QPointF(at), QPointF(w->mapToGlobal(at)), QPoint(), QPoint(0, -120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &event);
  };
  const std::vector<QWidget*> controls = {panel->startBox(), panel->mWControl()->slider(),
                                          panel->seedBox()};
  for (QWidget* control : controls) {
    QVERIFY(!control->hasFocus());
    QVERIFY((control->focusPolicy() & Qt::WheelFocus) != Qt::WheelFocus); // no focus by wheel
    for (int i = 0; i < 3; ++i) wheel(control);
  }
  QVERIFY(document->project() == before);
  QCOMPARE(document->undoStack()->count(), 0);

  // With the focus (a click, Tab), the box takes the wheel as before.
  window->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(window.get()));
  panel->seedBox()->setFocus();
  QVERIFY(panel->seedBox()->hasFocus());
  wheel(panel->seedBox());
  QCOMPARE(document->project().findFill(1)->seed, before.findFill(1)->seed - 1);
}
