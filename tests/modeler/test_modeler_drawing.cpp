//! Modeler QTests: drawing a tuft on the head and its plane, selecting and dragging.
//! A tuft drawn through the view: the root is the head point under the click, the further
//! points lie on the plane through it (turned with its arrow, snapped to the axes); clicks off
//! the head, Backspace, Escape and a double click; a tuft selected by a click on it and its
//! points dragged, the root staying on the head.

#include "modeler_support.h"

#include "tools.h"
#include "tufttree.h"

#include <QAction>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>

#include <vtkCamera.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <set>
#include <vector>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

class DrawingTest : public ModelerTest {
  Q_OBJECT

private slots:
  void drawTuftRootOnHeadPointsOnPlane();
  void rotatePlaneWithItsArrow();
  void snapPlaneToAxes();
  void clickOffHeadCreatesNothing();
  void backspaceAndEscape();
  void doubleClickFinishes();
  void selectTuftByClickingIt();
  void dragRootStaysOnHead();
};

void DrawingTest::drawTuftRootOnHeadPointsOnPlane() {
  auto window = makeWindow();
  HairView* view = window->view();
  Document* document = window->document();
  window->action("draw")->trigger();
  QVERIFY(window->statusText().contains("click on the head"));

  const Vec3 target = scalp(*document, {0.35, -0.45, 0.8});
  const QPoint root = screenPoint(view, target);
  click(view, root);
  QCOMPARE(window->tools()->draftPoints().size(), std::size_t(1));
  const Vec3 s1 = window->tools()->draftPoints().front();
  // The root is the head point under the click: near the target, and on the surface.
  QVERIFY(glm::length(s1 - target) < 0.02 * headSize(*document));
  QVERIFY(distanceToHeadAlongView(*document, view, s1) < 1e-6 * headSize(*document));
  QVERIFY(view->planeShown());
  // The plane faces the camera and passes through the root.
  QVERIFY(glm::length(view->planeNormal() - view->towardsCamera()) < 1e-9);
  double origin[3];
  view->planeRepresentation()->GetOrigin(origin);
  QVERIFY(glm::length(Vec3(origin[0], origin[1], origin[2]) - s1) < 1e-9);
  QVERIFY(window->statusText().contains("plane"));

  // Each further click adds the ray/plane intersection.
  const std::vector<QPoint> offsets = {{25, -40}, {60, -10}, {90, 45}};
  std::vector<Vec3> expected = {s1};
  for (const QPoint& offset : offsets) {
    const QPoint at = root + offset;
    const auto hit = intersectPlane(view->ray(at), s1, view->planeNormal());
    QVERIFY(hit.has_value());
    expected.push_back(*hit);
    click(view, at);
  }
  QCOMPARE(window->tools()->draftPoints().size(), std::size_t(4));
  QVERIFY(document->project().tufts.empty());

  QTest::keyClick(view, Qt::Key_Return);
  QCOMPARE(document->project().tufts.size(), std::size_t(1));
  const Tuft tuft = document->project().tufts.front();
  QCOMPARE(tuft.points.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    QVERIFY(glm::length(tuft.points[i] - expected[i]) < 1e-9);
    QVERIFY(std::abs(glm::dot(tuft.points[i] - s1, view->planeNormal())) < 1e-9);
  }
  QCOMPARE(tuft.d, 50);
  QCOMPARE(tuft.p, 50);
  // It is swept at once, into the one hair polydata, and selected.
  QVERIFY(document->mesh().triangleCount() > 100);
  QCOMPARE(cellTuftIds(document->hairPolyData()), std::set<int>{tuft.id});
  QCOMPARE(window->tools()->selection().kind, Selection::Kind::Tuft);
  QCOMPARE(window->tools()->selection().id, tuft.id);
  QVERIFY(!view->planeShown());
  QCOMPARE(window->tuftTree()->topLevelItemCount(), 1);
  QVERIFY(window->isWindowModified());
}

void DrawingTest::rotatePlaneWithItsArrow() {
  auto window = makeWindow();
  HairView* view = window->view();
  window->action("draw")->trigger();
  const Vec3 target = scalp(*window->document(), {-0.3, -0.5, 0.8});
  click(view, screenPoint(view, target));
  QVERIFY(view->planeShown());
  const Vec3 s1 = window->tools()->draftPoints().front();

  // Facing the camera the arrow points at the viewer; turn the camera to see it.
  view->renderer()->GetActiveCamera()->Azimuth(50);
  view->renderer()->GetActiveCamera()->Elevation(20);
  view->render();
  const Vec3 before = view->planeNormal();
  // Find the arrow on the screen: walk from the root along the normal's image until the
  // representation says a press there would rotate the plane (it classifies a press the way
  // the widget does: from the Moving state).
  vtkImplicitPlaneRepresentation* rep = view->planeRepresentation();
  const QPointF from = view->widgetPosition(s1);
  const QPointF towards = view->widgetPosition(s1 + before * (0.3 * headSize(*window->document())));
  QPoint grab;
  bool found = false;
  const int height = view->renderWindow()->GetSize()[1];
  for (int i = 1; i <= 400 && !found; ++i) {
    const QPointF at = from + (towards - from) * (i / 200.0);
    const int x = static_cast<int>(std::lround(at.x()));
    const int y = static_cast<int>(std::lround(at.y()));
    rep->SetInteractionState(vtkImplicitPlaneRepresentation::Moving);
    if (rep->ComputeInteractionState(x, height - y - 1, 0) ==
        vtkImplicitPlaneRepresentation::Rotating) {
      grab = QPoint(x, y);
      found = true;
    }
  }
  rep->SetInteractionState(vtkImplicitPlaneRepresentation::Outside);
  QVERIFY2(found, "the plane's arrow was not found on the screen");

  drag(view, grab, grab + QPoint(70, 40), 12);
  const Vec3 after = view->planeNormal();
  QVERIFY2(glm::length(after - before) > 0.05, "the plane did not turn");
  QVERIFY(std::abs(glm::length(after) - 1.0) < 1e-9);
  // Still through the root, and a drag on the arrow adds no point.
  double origin[3];
  rep->GetOrigin(origin);
  QVERIFY(glm::length(Vec3(origin[0], origin[1], origin[2]) - s1) < 1e-9);
  QCOMPARE(window->tools()->draftPoints().size(), std::size_t(1));

  // Later points lie on the turned plane.
  view->setStandardView("front");
  view->render();
  const QPoint root = screenPoint(view, s1);
  click(view, root + QPoint(40, -30));
  click(view, root + QPoint(80, 20));
  QTest::keyClick(view, Qt::Key_Return);
  QCOMPARE(window->document()->project().tufts.size(), std::size_t(1));
  for (const Vec3& p : window->document()->project().tufts.front().points)
    QVERIFY(std::abs(glm::dot(p - s1, after)) < 1e-9);
}

void DrawingTest::snapPlaneToAxes() {
  auto window = makeWindow();
  HairView* view = window->view();
  window->action("draw")->trigger();
  click(view, screenPoint(view, scalp(*window->document(), {0.0, -0.6, 0.7})));
  QVERIFY(view->planeShown());
  QTest::keyClick(view, Qt::Key_X);
  QCOMPARE(view->planeNormal(), Vec3(1, 0, 0));
  QTest::keyClick(view, Qt::Key_Z);
  QCOMPARE(view->planeNormal(), Vec3(0, 0, 1));
  QTest::keyClick(view, Qt::Key_Y);
  QCOMPARE(view->planeNormal(), Vec3(0, 1, 0));
  QTest::keyClick(view, Qt::Key_C);
  QVERIFY(glm::length(view->planeNormal() - view->towardsCamera()) < 1e-12);
}

void DrawingTest::clickOffHeadCreatesNothing() {
  auto window = makeWindow();
  HairView* view = window->view();
  const Project before = window->document()->project();
  window->action("draw")->trigger();
  // The top-left corner shows only the background.
  click(view, QPoint(5, 5));
  QVERIFY(window->tools()->draftPoints().empty());
  QVERIFY(!view->planeShown());
  QVERIFY(window->statusText().contains("Missed the head"));
  QTest::keyClick(view, Qt::Key_Return);
  QVERIFY(window->document()->project() == before);
  QCOMPARE(window->document()->undoStack()->count(), 0);
  QCOMPARE(window->document()->mesh().triangleCount(), std::size_t(0));
}

void DrawingTest::backspaceAndEscape() {
  auto window = makeWindow();
  HairView* view = window->view();
  window->action("draw")->trigger();
  const QPoint root = screenPoint(view, scalp(*window->document(), {0.2, -0.5, 0.8}));
  click(view, root);
  click(view, root + QPoint(30, -30));
  click(view, root + QPoint(60, 0));
  QCOMPARE(window->tools()->draftPoints().size(), std::size_t(3));
  QTest::keyClick(view, Qt::Key_Backspace);
  QCOMPARE(window->tools()->draftPoints().size(), std::size_t(2));
  QTest::keyClick(view, Qt::Key_Escape);
  QVERIFY(window->tools()->draftPoints().empty());
  QVERIFY(!view->planeShown());
  QVERIFY(window->document()->project().tufts.empty());

  // Enter with the root alone makes nothing and says why.
  click(view, root);
  QTest::keyClick(view, Qt::Key_Return);
  QVERIFY(window->document()->project().tufts.empty());
  QVERIFY(window->statusText().contains("at least 2 points"));
  // Backspace on the root leaves nothing drawn.
  QTest::keyClick(view, Qt::Key_Backspace);
  QVERIFY(window->tools()->draftPoints().empty());
  QVERIFY(!view->planeShown());
}

void DrawingTest::doubleClickFinishes() {
  auto window = makeWindow();
  HairView* view = window->view();
  window->action("draw")->trigger();
  const QPoint root = screenPoint(view, scalp(*window->document(), {-0.2, -0.5, 0.8}));
  click(view, root);
  click(view, root + QPoint(-30, 30));
  doubleClick(view, root + QPoint(-50, 80));
  QCOMPARE(window->document()->project().tufts.size(), std::size_t(1));
  // The double click's first click added the last point; the second added none.
  QCOMPARE(window->document()->project().tufts.front().points.size(), std::size_t(3));
  QVERIFY(window->tools()->draftPoints().empty());
}

void DrawingTest::selectTuftByClickingIt() {
  auto window = makeWindow();
  const std::int32_t id = drawTuft(*window, {0.3, -0.5, 0.8}, {{20, -40}, {50, 10}});
  QVERIFY(id != 0);
  window->action("select")->trigger();
  window->tools()->select({});
  HairView* view = window->view();
  // A vertex half way along the tuft, where it is widest: its screen position hits the tuft.
  const HairMesh* mesh = window->document()->tuftMesh(id);
  std::size_t widest = 0;
  for (std::size_t i = 0; i < mesh->radius.size(); ++i)
    if (mesh->radius[i] > mesh->radius[widest]) widest = i;
  // The ring's centre: the mean of the vertices with that radius and arc fraction.
  Vec3 centre(0.0);
  int n = 0;
  for (std::size_t i = 0; i < mesh->positions.size(); ++i) {
    if (mesh->arcFraction[i] == mesh->arcFraction[widest]) {
      centre += Vec3(mesh->positions[i]);
      ++n;
    }
  }
  centre /= n;
  click(view, screenPoint(view, centre));
  QCOMPARE(window->tools()->selection().kind, Selection::Kind::Tuft);
  QCOMPARE(window->tools()->selection().id, id);
  QCOMPARE(window->tuftTree()->selectedItems().size(), 1);
  QCOMPARE(window->tuftPanel()->dControl()->value(), 50);
  // A click on the background selects nothing.
  click(view, QPoint(5, 5));
  QCOMPARE(window->tools()->selection().kind, Selection::Kind::None);
  // Selecting in the list selects in the view.
  window->tuftTree()->topLevelItem(0)->setSelected(true);
  QCOMPARE(window->tools()->selection().id, id);
}

void DrawingTest::dragRootStaysOnHead() {
  auto window = makeWindow();
  Document* document = window->document();
  const std::int32_t id = drawTuft(*window, {0.3, -0.5, 0.8}, {{20, -40}, {50, 10}});
  QVERIFY(id != 0);
  window->action("select")->trigger();
  HairView* view = window->view();
  const Tuft before = *document->project().findTuft(id);

  // Drag the root 30 pixels to the left: it moves over the head.
  const QPoint root = screenPoint(view, before.points[0]);
  drag(view, root, root + QPoint(-30, 10));
  const Tuft moved = *document->project().findTuft(id);
  QVERIFY(glm::length(moved.points[0] - before.points[0]) > 0.01 * headSize(*document));
  QVERIFY(distanceToHeadAlongView(*document, view, moved.points[0]) < 1e-6 * headSize(*document));
  for (std::size_t i = 1; i < before.points.size(); ++i)
    QCOMPARE(moved.points[i], before.points[i]);

  // Drag the tip: it moves in the plane through it that faces the camera.
  const Vec3 normal = view->towardsCamera();
  const QPoint tip = screenPoint(view, before.points.back());
  drag(view, tip, tip + QPoint(20, 25));
  const Tuft shaped = *document->project().findTuft(id);
  QVERIFY(glm::length(shaped.points.back() - before.points.back()) > 0.01 * headSize(*document));
  QVERIFY(std::abs(glm::dot(shaped.points.back() - before.points.back(), normal)) < 1e-9);
  // Each drag is one undo step.
  QCOMPARE(document->undoStack()->count(), 3);
  document->undoStack()->undo();
  document->undoStack()->undo();
  QVERIFY(*document->project().findTuft(id) == before);
}

std::unique_ptr<QObject> tuft::modeler::testing::makeDrawingTest() {
  return std::make_unique<DrawingTest>();
}

#include "test_modeler_drawing.moc"
