//! QTest suite of tuft-modeler: drives the real main window with simulated mouse and key
//! input (clicks at the screen positions of known head points), and checks the project, the
//! swept hair and the picture that come out. Needs an X display (the ctest fixture's Xvfb);
//! the xcb platform is forced, since the offscreen one draws black framebuffers.

#include "document.h"
#include "hairview.h"
#include "mainwindow.h"
#include "panels.h"
#include "recovery.h"
#include "tools.h"
#include "tufttree.h"

#include "tuft/error.h"
#include "tuft/fill.h"
#include "tuft/vtk/head_io.h"
#include "tuft/vtk/polydata.h"
#include "tuft/vtk/render.h"
#include "tuft/vtk/writers.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPushButton>
#include <QScreen>
#include <QSlider>
#include <QSpinBox>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>
#include <QWindow>

#include <QProcess>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <set>
#include <utility>

using namespace tuft;
using namespace tuft::modeler;

namespace {

// The view's size in the screenshot test: fixed, so that the picture does not depend on
// the fonts that size the docks.
constexpr int kShotSize = 480;

MainWindowOptions quietOptions(const QString& recoveryFolder = {}) {
  MainWindowOptions options;
  options.interactive = false;
  options.autosave = !recoveryFolder.isEmpty();
  options.recoveryFolder = recoveryFolder;
  return options;
}

// Mouse input as an X server delivers it: press, release and, for a double click, a
// double-click event and a second release. Sent straight to the view (QTest::mouseMove would
// move the real pointer and deliver later).
void send(QWidget* widget, QEvent::Type type, const QPoint& at, Qt::MouseButton button,
          Qt::MouseButtons buttons) {
  QMouseEvent event(type, QPointF(at), QPointF(widget->mapToGlobal(at)), button, buttons,
                    Qt::NoModifier);
  QApplication::sendEvent(widget, &event);
}

void click(QWidget* widget, const QPoint& at) {
  send(widget, QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton);
  send(widget, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  send(widget, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
}

void doubleClick(QWidget* widget, const QPoint& at) {
  click(widget, at);
  send(widget, QEvent::MouseButtonDblClick, at, Qt::LeftButton, Qt::LeftButton);
  send(widget, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
}

void drag(QWidget* widget, const QPoint& from, const QPoint& to, int steps = 8) {
  send(widget, QEvent::MouseMove, from, Qt::NoButton, Qt::NoButton);
  send(widget, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= steps; ++i) {
    const QPoint at = from + (to - from) * i / steps;
    send(widget, QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton);
  }
  send(widget, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
}

QPoint screenPoint(HairView* view, const Vec3& world) {
  return view->widgetPosition(world).toPoint();
}

// A point on the scalp: the ray from H in `direction` leaves the head there.
Vec3 scalp(const Document& document, const Vec3& direction) {
  const auto hit = document.head().surface->scalpPoint(direction);
  if (!hit) qFatal("no scalp point in that direction");
  return hit->point;
}

double headSize(const Document& document) {
  const Bounds b = headBounds(document.head().mesh);
  return glm::length(b.max - b.min);
}

// Distance from `p` to the head surface along the view ray through it: 0 when `p` is the
// first surface point the camera sees there.
double distanceToHeadAlongView(const Document& document, HairView* view, const Vec3& p) {
  double position[3];
  view->renderer()->GetActiveCamera()->GetPosition(position);
  const Vec3 eye(position[0], position[1], position[2]);
  const auto hit = document.head().surface->firstHit(eye, p - eye);
  if (!hit) return 1e300;
  return glm::length(hit->point - p);
}

// The largest Radius of the swept vertices of one tuft.
double maxRadius(const Document& document, std::int32_t id) {
  const HairMesh* mesh = document.tuftMesh(id);
  if (!mesh || mesh->radius.empty()) return 0;
  return *std::max_element(mesh->radius.begin(), mesh->radius.end());
}

std::set<int> cellTuftIds(vtkPolyData* hair) {
  std::set<int> ids;
  vtkDataArray* array = hair->GetCellData()->GetArray(tuft::vtk::arrays::kTuftId);
  if (!array) return ids;
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    ids.insert(static_cast<int>(array->GetTuple1(i)));
  return ids;
}

// Whether the document's hair is exactly what a build from scratch makes of its project (no
// swept tuft was taken from the cache after a change that should have re-swept it).
bool hairIsFresh(const Document& document) {
  const auto fresh = Document::build(document.project(), "", nullptr);
  const HairMesh& shown = document.mesh();
  return fresh->mesh.positions == shown.positions && fresh->mesh.normals == shown.normals &&
         fresh->mesh.triangles == shown.triangles && fresh->mesh.radius == shown.radius;
}

// Chooses the item with `data` in a combo box as a user would (the panel reports it).
void choose(QComboBox* box, int data) {
  const int index = box->findData(data);
  if (index < 0) qFatal("no such item");
  box->setCurrentIndex(index);
}

int treeChildren(QTreeWidget* tree, int kindFill, std::int32_t fillId) {
  for (int i = 0; i < tree->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = tree->topLevelItem(i);
    if (item->data(0, Qt::UserRole).toInt() == kindFill &&
        item->data(0, Qt::UserRole + 1).toInt() == fillId)
      return item->childCount();
  }
  return -1;
}

// Chooses the fill panel's start and end tufts.
void chooseFillEnds(FillPanel& panel, std::int32_t start, std::int32_t end) {
  panel.startBox()->setCurrentIndex(panel.startBox()->findData(start));
  panel.endBox()->setCurrentIndex(panel.endBox()->findData(end));
}

// The rows of the "Tufts and fills" list as (kind, id, label), children after their fill.
struct TreeRow {
  int kind;
  std::int32_t id;
  QString label;
  bool operator==(const TreeRow& o) const {
    return kind == o.kind && id == o.id && label == o.label;
  }
};

std::vector<TreeRow> treeRows(QTreeWidget* tree) {
  std::vector<TreeRow> rows;
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
    rows.push_back({(*it)->data(0, Qt::UserRole).toInt(), (*it)->data(0, Qt::UserRole + 1).toInt(),
                    (*it)->text(0)});
  return rows;
}

// The rows the list must show for the document: its tufts, then each fill and its tufts.
std::vector<TreeRow> expectedTreeRows(const Document& document) {
  std::vector<TreeRow> rows;
  const Project& project = document.project();
  for (const Tuft& t : project.tufts)
    rows.push_back({0, t.id, QString("%1 (%2)").arg(QString::fromStdString(t.name)).arg(t.id)});
  for (const Fill& f : project.fills) {
    rows.push_back({1, f.id, QString()});
    for (std::int32_t id : document.generatedTufts(f.id))
      rows.push_back({2, id, QString("Generated %1").arg(id)});
  }
  return rows;
}

// Whether the rows match, fill labels aside (their text is checked elsewhere).
bool sameRows(std::vector<TreeRow> shown, const std::vector<TreeRow>& expected) {
  for (std::size_t i = 0; i < shown.size() && i < expected.size(); ++i)
    if (expected[i].kind == 1) shown[i].label.clear();
  return shown == expected;
}

// The list as the X server shows it, against the list painted afresh: a list that changed but
// was not repainted differs.
bool listOnScreenIsCurrent(QTreeWidget* tree) {
  QApplication::processEvents();
  QTest::qWait(200);
  QWidget* viewport = tree->viewport();
  const QPoint at = viewport->mapTo(viewport->window(), QPoint(0, 0));
  const QImage shown = viewport->window()
                           ->windowHandle()
                           ->screen()
                           ->grabWindow(viewport->window()->winId(), at.x(), at.y(),
                                        viewport->width(), viewport->height())
                           .toImage()
                           .convertToFormat(QImage::Format_RGB32);
  const QImage fresh = viewport->grab().toImage().convertToFormat(QImage::Format_RGB32);
  if (shown.size() != fresh.size()) return false;
  if (shown == fresh) return true;
  shown.save(QString(TUFT_TEST_OUTPUT_DIR) + "/list-on-screen.png");
  fresh.save(QString(TUFT_TEST_OUTPUT_DIR) + "/list-fresh.png");
  return false;
}

// A key pressed as the X server delivers it, to the window (shortcuts included). Shortcuts go
// to the active window only, and the modeler tests running beside this one have windows on the
// same display: the window is made active first.
bool pressKey(QWidget* window, Qt::Key key, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  window->activateWindow();
  if (!QTest::qWaitForWindowActive(window)) return false;
  QTest::keyClick(window->windowHandle(), key, modifiers);
  return true;
}

// A copy of a bundled sample in `folder`, opened in a new window.
std::unique_ptr<MainWindow>
openSampleCopy(const QTemporaryDir& folder, const QString& sample,
               const std::function<std::unique_ptr<MainWindow>()>& make) {
  const QString copy = folder.filePath(sample + ".tuft.json");
  QFile::remove(copy);
  if (!QFile::copy(QString(TUFT_TEST_DATA_DIR) + "/samples/" + sample + ".tuft.json", copy))
    qFatal("cannot copy the sample %s", qPrintable(sample));
  auto window = make();
  if (!window->openProject(copy)) qFatal("cannot open %s", qPrintable(window->lastError()));
  QApplication::processEvents();
  return window;
}

} // namespace

class ModelerTest : public QObject {
  Q_OBJECT

public:
  //! The modeler that recoveryAfterKill kills (this program run with --recovery-victim): it
  //! draws two tufts with autosave on, waits until the autosave timer has written them,
  //! saves what it has to `expected`, prints "ready" and runs until it is killed.
  int runRecoveryVictim(const QString& folder, const QString& expected);

private:
  //! A shown main window on an empty project (the builtin head), front view.
  std::unique_ptr<MainWindow> makeWindow(const MainWindowOptions& options = quietOptions());
  //! Draws a tuft through the view: a click on the head at the scalp point in `direction`,
  //! then clicks at `offsets` (pixels from the root) on the camera-facing plane, then Enter.
  //! Returns the new tuft's id.
  std::int32_t drawTuft(MainWindow& window, const Vec3& direction,
                        const std::vector<QPoint>& offsets);
  //! Two short tufts drawn with drawTuft, one on each side of the back of the head.
  std::pair<std::int32_t, std::int32_t> drawTwoBackTufts(MainWindow& window);
  //! The scripted session of the screenshot test and of the undo test.
  std::vector<Project> scriptedSession(MainWindow& window);

  QTemporaryDir temp_;

private slots:
  void initTestCase();
  void drawTuftRootOnHeadPointsOnPlane();
  void rotatePlaneWithItsArrow();
  void snapPlaneToAxes();
  void clickOffHeadCreatesNothing();
  void backspaceAndEscape();
  void doubleClickFinishes();
  void dSliderChangesDiameter();
  void fillMadeThroughPanelsAppears();
  void fillBetweenDifferentCountsIsRefused();
  void undoRedoRestoreEachState();
  void saveAndOpenInNewWindow();
  void selectTuftByClickingIt();
  void dragRootStaysOnHead();
  void mirrorDuplicateDelete();
  void bakeFill();
  void corruptProjectLeavesWorkUntouched();
  void unreadableHeadLeavesWorkUntouched();
  void importHeadFile();
  void exportEveryFormat();
  void recoveryAfterCrash();
  void recoveryAfterKill();
  void styleFieldsThroughPanel();
  void styleSpinBoxDragIsOneUndoStep();
  void styleEditRegeneratesFill();
  void toonShadingChangesPicture();
  void sessionMatchesBaseline();
  void editOneTuftOfThousand();
  void editStartOfLargeFill();
  void deleteRepaintsTheList();
  void fillPanelEditsAreSeparateUndoSteps();
  void bakeFillKeepsTheGeneratorsIdsAndNames();
};

void ModelerTest::initTestCase() {
  QVERIFY(temp_.isValid());
  // The view must really render (not the offscreen platform) for picking and pictures.
  QCOMPARE(QGuiApplication::platformName(), QString("xcb"));
}

std::unique_ptr<MainWindow> ModelerTest::makeWindow(const MainWindowOptions& options) {
  auto window = std::make_unique<MainWindow>(options);
  window->resize(1400, 900);
  if (!window->newProject()) qFatal("no builtin head: %s", qPrintable(window->lastError()));
  window->show();
  if (!QTest::qWaitForWindowExposed(window.get())) qFatal("window not exposed");
  // Keyboard shortcuts go to the active window only.
  window->activateWindow();
  if (!QTest::qWaitForWindowActive(window.get())) qWarning("the window did not become active");
  window->view()->setStandardView("front");
  window->view()->render();
  QApplication::processEvents();
  return window;
}

std::int32_t ModelerTest::drawTuft(MainWindow& window, const Vec3& direction,
                                   const std::vector<QPoint>& offsets) {
  HairView* view = window.view();
  window.action("draw")->trigger();
  const std::size_t before = window.document()->project().tufts.size();
  const QPoint root = screenPoint(view, scalp(*window.document(), direction));
  click(view, root);
  if (window.tools()->draftPoints().size() != 1) return 0;
  for (const QPoint& offset : offsets) click(view, root + offset);
  QTest::keyClick(view, Qt::Key_Return);
  if (window.document()->project().tufts.size() != before + 1) {
    qWarning("drawing failed: %s / %s", qPrintable(window.statusText()),
             qPrintable(window.lastError()));
    return 0;
  }
  return window.document()->project().tufts.back().id;
}

std::pair<std::int32_t, std::int32_t> ModelerTest::drawTwoBackTufts(MainWindow& window) {
  const std::vector<QPoint> shape = {{0, -40}, {10, -80}};
  return {drawTuft(window, {0.55, -0.55, 0.6}, shape),
          drawTuft(window, {-0.55, -0.55, 0.6}, shape)};
}

void ModelerTest::drawTuftRootOnHeadPointsOnPlane() {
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

void ModelerTest::rotatePlaneWithItsArrow() {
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

void ModelerTest::snapPlaneToAxes() {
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

void ModelerTest::clickOffHeadCreatesNothing() {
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

void ModelerTest::backspaceAndEscape() {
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

void ModelerTest::doubleClickFinishes() {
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

void ModelerTest::dSliderChangesDiameter() {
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

void ModelerTest::fillMadeThroughPanelsAppears() {
  auto window = makeWindow();
  Document* document = window->document();
  const auto [a, b] = drawTwoBackTufts(*window);
  QVERIFY(a != 0 && b != 0);

  FillPanel* panel = window->fillPanel();
  chooseFillEnds(*panel, a, b);
  panel->mWControl()->slider()->setValue(80);
  panel->mUControl()->spinBox()->setValue(30);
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

void ModelerTest::fillBetweenDifferentCountsIsRefused() {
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

std::vector<Project> ModelerTest::scriptedSession(MainWindow& window) {
  // Two side locks seen from the front, out and down over the ears, a fill between them
  // around the back of the head, then the first lock made wider.
  std::vector<Project> states = {window.document()->project()};
  const std::int32_t a = drawTuft(window, {0.75, -0.25, 0.6}, {{22, 15}, {38, 80}, {40, 150}});
  states.push_back(window.document()->project());
  const std::int32_t b = drawTuft(window, {-0.75, -0.25, 0.6}, {{-22, 15}, {-38, 80}, {-40, 150}});
  states.push_back(window.document()->project());
  if (a == 0 || b == 0) return {};
  FillPanel* panel = window.fillPanel();
  chooseFillEnds(*panel, a, b);
  panel->mWControl()->spinBox()->setValue(60);
  QTest::mouseClick(panel->createButton(), Qt::LeftButton);
  states.push_back(window.document()->project());
  window.tools()->select({Selection::Kind::Tuft, a});
  window.tuftPanel()->dControl()->slider()->setValue(75);
  states.push_back(window.document()->project());
  window.tools()->select({});
  window.action("select")->trigger();
  return states;
}

void ModelerTest::undoRedoRestoreEachState() {
  auto window = makeWindow();
  Document* document = window->document();
  const std::vector<Project> states = scriptedSession(*window);
  QCOMPARE(states.size(), std::size_t(5));
  for (std::size_t i = 1; i < states.size(); ++i) QVERIFY(!(states[i] == states[i - 1]));
  QCOMPARE(document->undoStack()->count(), 4);

  std::vector<std::size_t> triangles;
  for (std::size_t i = states.size(); i-- > 0;) {
    QVERIFY(document->project() == states[i]);
    triangles.insert(triangles.begin(), document->mesh().triangleCount());
    QCOMPARE(static_cast<std::size_t>(document->hairPolyData()->GetNumberOfCells()),
             document->mesh().triangleCount());
    if (i > 0) window->action("undo")->trigger();
  }
  QCOMPARE(triangles.front(), std::size_t(0));
  QVERIFY(!window->isWindowModified());
  for (std::size_t i = 1; i < states.size(); ++i) {
    window->action("redo")->trigger();
    QVERIFY2(document->project() == states[i], qPrintable(QString("redo to state %1").arg(i)));
    QCOMPARE(document->mesh().triangleCount(), triangles[i]);
  }
  // The keys: Ctrl+Z and Ctrl+Shift+Z (Ctrl+Y too).
  QCOMPARE(window->action("undo")->shortcut(), QKeySequence("Ctrl+Z"));
  QVERIFY(window->action("redo")->shortcuts().contains(QKeySequence("Ctrl+Shift+Z")));
  QVERIFY(window->action("redo")->shortcuts().contains(QKeySequence("Ctrl+Y")));
  // Shortcuts reach the active window only; tests running side by side on one X server take
  // the focus from each other, so the key presses are checked when this window has it.
  window->activateWindow();
  if (QTest::qWaitForWindowActive(window.get())) {
    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(document->project() == states[3]);
    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(document->project() == states[4]);
  } else {
    qWarning("the window is not active: the key presses were not checked");
  }
}

void ModelerTest::saveAndOpenInNewWindow() {
  auto window = makeWindow();
  const std::vector<Project> states = scriptedSession(*window);
  QVERIFY(!states.empty());
  const QString path = temp_.filePath("session.tuft.json");
  QVERIFY(window->saveProjectAs(path));
  QVERIFY(!window->isWindowModified());
  QCOMPARE(window->document()->path(), QFileInfo(path).absoluteFilePath());

  auto other = makeWindow();
  QVERIFY(other->openProject(path));
  QVERIFY(other->document()->project() == window->document()->project());
  QCOMPARE(other->document()->mesh().triangleCount(), window->document()->mesh().triangleCount());
  QVERIFY(other->document()->mesh().positions == window->document()->mesh().positions);
  QCOMPARE(other->tuftTree()->topLevelItemCount(), window->tuftTree()->topLevelItemCount());
  // And it is the file the CLI reads.
  QVERIFY(loadProject(path.toStdString()) == other->document()->project());
}

void ModelerTest::selectTuftByClickingIt() {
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

void ModelerTest::dragRootStaysOnHead() {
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

void ModelerTest::mirrorDuplicateDelete() {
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

void ModelerTest::bakeFill() {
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

void ModelerTest::corruptProjectLeavesWorkUntouched() {
  auto window = makeWindow();
  const std::int32_t id = drawTuft(*window, {0.3, -0.5, 0.8}, {{20, -40}});
  QVERIFY(id != 0);
  const Project before = window->document()->project();
  const QString path = temp_.filePath("corrupt.tuft.json");
  QFile file(path);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write("{\"format\": \"tuft\", \"version\": 1, \"tufts\": [ {\"id\": 1, ");
  file.close();
  QVERIFY(!window->openProject(path));
  QVERIFY(window->lastError().contains("corrupt.tuft.json"));
  QVERIFY(window->document()->project() == before);
  QCOMPARE(window->document()->undoStack()->count(), 1);
  QVERIFY(window->isWindowModified());

  // A valid file with a bad value: the message names the JSON path.
  Project bad = before;
  const QString badPath = temp_.filePath("bad-d.tuft.json");
  saveProject(bad, badPath.toStdString());
  QString text;
  {
    QFile f(badPath);
    QVERIFY(f.open(QIODevice::ReadOnly));
    text = QString::fromUtf8(f.readAll());
  }
  text.replace("\"d\": 50", "\"d\": 0");
  {
    QFile f(badPath);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text.toUtf8());
  }
  QVERIFY(!window->openProject(badPath));
  QVERIFY2(window->lastError().contains("tufts[0].d"), qPrintable(window->lastError()));
  QVERIFY(window->document()->project() == before);
}

void ModelerTest::unreadableHeadLeavesWorkUntouched() {
  auto window = makeWindow();
  const std::int32_t id = drawTuft(*window, {0.3, -0.5, 0.8}, {{20, -40}});
  QVERIFY(id != 0);
  const Project before = window->document()->project();
  const QString path = temp_.filePath("broken-head.obj");
  QFile file(path);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write("this is not a mesh\n");
  file.close();
  QVERIFY(!window->importHead(path));
  QVERIFY(window->lastError().contains("broken-head.obj"));
  QVERIFY(window->document()->project() == before);
  QVERIFY(!window->importHead(temp_.filePath("missing.ply")));
  QVERIFY(window->lastError().contains("missing.ply"));
  QVERIFY(window->document()->project() == before);
  QCOMPARE(window->document()->undoStack()->count(), 1);
}

void ModelerTest::importHeadFile() {
  auto window = makeWindow();
  Document* document = window->document();
  // The builtin head written as a PLY file, lying on its back (up = -y, face towards +z).
  const HeadMesh builtin = tuft::vtk::loadBuiltinHead("mannequin");
  const QString path = temp_.filePath("head.vtp");
  tuft::HairMesh asMesh;
  for (const Vec3& v : builtin.vertices) {
    asMesh.positions.emplace_back(static_cast<float>(v.x), static_cast<float>(v.z),
                                  static_cast<float>(-v.y));
  }
  // Written through the hair writer, triangles and all, to get a VTP file.
  asMesh.normals.assign(asMesh.positions.size(), glm::vec3(0, 0, 1));
  asMesh.texCoords.assign(asMesh.positions.size(), glm::vec2(0));
  asMesh.radius.assign(asMesh.positions.size(), 0.f);
  asMesh.arcFraction.assign(asMesh.positions.size(), 0.f);
  asMesh.vertexTuft.assign(asMesh.positions.size(), 0);
  for (const auto& t : builtin.triangles)
    asMesh.triangles.insert(asMesh.triangles.end(), t.begin(), t.end());
  asMesh.triangleTuft.assign(builtin.triangles.size(), 0);
  tuft::vtk::writeHair(asMesh, path.toStdString(), "head");

  QVERIFY2(window->importHead(path, "+y", "+z"), qPrintable(window->lastError()));
  QCOMPARE(document->project().head.builtin, std::string());
  QCOMPARE(QString::fromStdString(document->project().head.path),
           QFileInfo(path).absoluteFilePath());
  const Bounds a = headBounds(builtin);
  const Bounds b = headBounds(document->head().mesh);
  // Back in the modelling frame: the same extents (float precision of the file).
  for (int axis = 0; axis < 3; ++axis) {
    QVERIFY(std::abs((a.max[axis] - a.min[axis]) - (b.max[axis] - b.min[axis])) < 1e-4);
  }
  // Tufts can be drawn on it.
  window->view()->setStandardView("front");
  window->view()->render();
  QVERIFY(drawTuft(*window, {0.3, -0.5, 0.8}, {{20, -40}}) != 0);
  // Saved with a path relative to the project.
  const QString project = temp_.filePath("on-imported.tuft.json");
  QVERIFY(window->saveProjectAs(project));
  QCOMPARE(loadProject(project.toStdString()).head.path, std::string("head.vtp"));
  // Undo brings the builtin head back.
  document->undoStack()->undo();
  document->undoStack()->undo();
  QCOMPARE(document->project().head.builtin, std::string("mannequin"));
  QCOMPARE(document->head().mesh.vertices.size(), builtin.vertices.size());
}

void ModelerTest::exportEveryFormat() {
  auto window = makeWindow();
  QVERIFY(!scriptedSession(*window).empty());
  for (const std::string& extension : tuft::vtk::hairFormats()) {
    const QString path = temp_.filePath(QString::fromStdString("hair" + extension));
    QVERIFY2(window->exportHair(path), qPrintable(window->lastError()));
    QVERIFY(QFileInfo(path).size() > 1000);
  }
  QVERIFY(!window->exportHair(temp_.filePath("hair.xyz")));
  QVERIFY(window->lastError().contains(".xyz"));
  QVERIFY(!QFileInfo::exists(temp_.filePath("hair.xyz")));
  const QString png = temp_.filePath("view.png");
  QVERIFY(window->saveScreenshot(png));
  vtkSmartPointer<vtkImageData> image = tuft::vtk::readPng(png.toStdString());
  int dims[3];
  image->GetDimensions(dims);
  QCOMPARE(dims[0], window->view()->renderWindow()->GetSize()[0]);
}

void ModelerTest::recoveryAfterCrash() {
  const QString folder = temp_.filePath("recovery-a");
  Project edited;
  QString recoveryPath;
  {
    auto window = makeWindow(quietOptions(folder));
    QVERIFY(drawTuft(*window, {0.3, -0.5, 0.8}, {{20, -40}, {40, 0}}) != 0);
    window->writeRecovery();
    recoveryPath = window->recovery()->path();
    QVERIFY(QFileInfo::exists(recoveryPath));
    edited = window->document()->project();
    // A running modeler's recovery file is not offered to another one.
    auto other = makeWindow(quietOptions(folder));
    QVERIFY(other->recovery()->orphans().empty());

    // A crash leaves the file without its owner: copy it to another folder, with no lock.
    const QString crashed = temp_.filePath("recovery-b");
    QDir().mkpath(crashed);
    const QString base = QFileInfo(recoveryPath).fileName().chopped(QString(".tuft.json").size());
    for (const QString& suffix : {QString(".tuft.json"), QString(".info.json")})
      QVERIFY(
          QFile::copy(QDir(folder).filePath(base + suffix), QDir(crashed).filePath(base + suffix)));

    auto next = makeWindow(quietOptions(crashed));
    QCOMPARE(next->recovery()->orphans().size(), std::size_t(1));
    next->offerRecovery();
    QVERIFY(next->document()->project() == edited);
    QVERIFY(next->isWindowModified());
    // Undo goes back to what was saved (nothing: a new project).
    next->document()->undoStack()->undo();
    QVERIFY(next->document()->project().tufts.empty());
    QVERIFY(next->recovery()->orphans().empty());
  }
  // A clean exit removed the recovery file.
  QVERIFY(!QFileInfo::exists(recoveryPath));
}

int ModelerTest::runRecoveryVictim(const QString& folder, const QString& expected) {
  MainWindowOptions options = quietOptions(folder);
  auto window = makeWindow(options);
  if (drawTuft(*window, {0.3, -0.5, 0.8}, {{20, -40}, {40, 0}}) == 0 ||
      drawTuft(*window, {-0.4, -0.4, 0.8}, {{-20, -40}, {-40, 0}}) == 0)
    return 3;
  // No writeRecovery() here: the file has to come from the modeler's own timers.
  const QString recovery = window->recovery()->path();
  QElapsedTimer clock;
  clock.start();
  while (!QFileInfo::exists(recovery) && clock.elapsed() < 60000) QTest::qWait(50);
  if (!QFileInfo::exists(recovery)) return 4;
  try {
    saveProject(window->document()->project(), expected.toStdString());
  } catch (const Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 5;
  }
  std::printf("ready\n");
  std::fflush(stdout);
  return QApplication::exec();
}

void ModelerTest::recoveryAfterKill() {
  // A real modeler process, killed (SIGKILL: no clean-up of any kind) after its autosave.
  const QString folder = temp_.filePath("recovery-kill");
  const QString expected = temp_.filePath("victim-expected.tuft.json");
  QProcess victim;
  victim.setProcessChannelMode(QProcess::ForwardedErrorChannel);
  victim.start(QCoreApplication::applicationFilePath(), {"--recovery-victim", folder, expected});
  QVERIFY(victim.waitForStarted());
  QByteArray out;
  QElapsedTimer clock;
  clock.start();
  while (!out.contains("ready") && victim.state() == QProcess::Running &&
         clock.elapsed() < 120000) {
    victim.waitForReadyRead(500);
    out += victim.readAllStandardOutput();
  }
  QVERIFY2(out.contains("ready"), qPrintable("the victim did not get ready, exit code " +
                                             QString::number(victim.exitCode())));
  victim.kill();
  QVERIFY(victim.waitForFinished());
  QCOMPARE(victim.exitStatus(), QProcess::CrashExit);

  // The next start finds the file of the dead modeler and recovers exactly its work.
  const Project wanted = loadProject(expected.toStdString());
  QCOMPARE(wanted.tufts.size(), std::size_t(2));
  auto next = makeWindow(quietOptions(folder));
  QCOMPARE(next->recovery()->orphans().size(), std::size_t(1));
  next->offerRecovery();
  const Project& got = next->document()->project();
  QVERIFY(got.tufts == wanted.tufts);
  QVERIFY(got.fills == wanted.fills);
  QVERIFY(got.settings == wanted.settings);
  QVERIFY(next->isWindowModified());
  QVERIFY(next->recovery()->orphans().empty());
}

void ModelerTest::styleFieldsThroughPanel() {
  auto window = makeWindow();
  const std::int32_t id = drawTuft(*window, {0.3, -0.5, 0.8}, {{20, -40}, {50, 10}});
  QVERIFY(id != 0);
  Document* document = window->document();
  QUndoStack* undo = document->undoStack();
  TuftPanel* panel = window->tuftPanel();
  QVERIFY(panel->shapeBox()->isEnabled());
  // A fresh tuft is the paper's: round, straight, untwisted; Round has no flatness and no
  // curl has no amplitude, turns or start to edit.
  QVERIFY(!panel->flatnessBox()->isEnabled());
  QVERIFY(!panel->curlAmplitudeBox()->isEnabled());
  QVERIFY(!panel->profileCurveTable()->isEnabled());

  // One edit through the panel: exactly the value asked for lands in the document, the hair
  // is swept again (the same as a build from scratch), the edit is one undo step, and undo
  // and redo give back the projects before and after it exactly.
  const auto edit = [&](const char* what, const std::function<void()>& change,
                        const std::function<bool(const Tuft&)>& check, bool meshChanges) {
    const Project before = document->project();
    const auto positionsBefore = document->tuftMesh(id)->positions;
    const int steps = undo->count();
    change();
    // The next change is a new undo step, as after leaving a spin box.
    emit panel->editingFinished();
    const Project after = document->project();
    QVERIFY2(!(after == before), what);
    QVERIFY2(check(*after.findTuft(id)), what);
    QCOMPARE(undo->count(), steps + 1);
    QVERIFY2(hairIsFresh(*document), what);
    QCOMPARE(document->tuftMesh(id)->positions != positionsBefore, meshChanges);
    undo->undo();
    QVERIFY2(document->project() == before, what);
    QVERIFY2(document->tuftMesh(id)->positions == positionsBefore, what);
    undo->redo();
    QVERIFY2(document->project() == after, what);
    QVERIFY2(hairIsFresh(*document), what);
  };

  edit(
      "shape", [&] { choose(panel->shapeBox(), static_cast<int>(CrossSectionShape::Triangle)); },
      [](const Tuft& t) { return t.style.shape == CrossSectionShape::Triangle; }, true);
  if (QTest::currentTestFailed()) return;
  QVERIFY(panel->flatnessBox()->isEnabled());
  edit(
      "flatness", [&] { panel->flatnessBox()->setValue(0.35); },
      [](const Tuft& t) { return t.style.flatness == 0.35; }, true);
  if (QTest::currentTestFailed()) return;
  edit(
      "twist", [&] { panel->twistBox()->setValue(-97.5); },
      [](const Tuft& t) { return t.style.twist == -97.5; }, true);
  if (QTest::currentTestFailed()) return;
  // A curl kind without amplitude and turns does not move the centre line yet.
  edit(
      "curl kind", [&] { choose(panel->curlKindBox(), static_cast<int>(CurlKind::Spiral)); },
      [](const Tuft& t) { return t.style.curl.kind == CurlKind::Spiral; }, false);
  if (QTest::currentTestFailed()) return;
  QVERIFY(panel->curlTurnsBox()->isEnabled());
  edit(
      "curl turns", [&] { panel->curlTurnsBox()->setValue(1.75); },
      [](const Tuft& t) { return t.style.curl.turns == 1.75; }, false);
  if (QTest::currentTestFailed()) return;
  edit(
      "curl amplitude", [&] { panel->curlAmplitudeBox()->setValue(0.4); },
      [](const Tuft& t) { return t.style.curl.amplitude == 0.4; }, true);
  if (QTest::currentTestFailed()) return;
  edit(
      "curl start", [&] { panel->curlStartBox()->setValue(0.25); },
      [](const Tuft& t) { return t.style.curl.start == 0.25; }, true);
  if (QTest::currentTestFailed()) return;

  // The Curve profile: the tuft's smooth profile at p = 50, sampled at five evenly spaced
  // values, becomes its curve; the table shows it.
  const std::vector<double> starting = startingProfileCurve(*document->project().findTuft(id));
  QCOMPARE(starting.size(), kStartingProfileCurveValues);
  QCOMPARE(starting[2], 1.0); // s = 1/2 is the smooth profile's peak at p = 50
  QCOMPARE(starting[0], std::sin(M_PI / 2 * (1.0 / 6) / 0.5));
  edit(
      "profile", [&] { choose(panel->profileBox(), static_cast<int>(ProfileShape::Curve)); },
      [&](const Tuft& t) { return t.profile == ProfileShape::Curve && t.profileCurve == starting; },
      true);
  if (QTest::currentTestFailed()) return;
  QTableWidget* table = panel->profileCurveTable();
  QVERIFY(table->isEnabled());
  QCOMPARE(table->rowCount(), 5);
  QCOMPARE(table->item(1, 0)->text(), QString("0.333"));
  QCOMPARE(panel->profileCurveValueBox(4)->value(), starting[4]);

  std::vector<double> edited = starting;
  edited[1] = 0.425;
  edit(
      "profile curve value", [&] { panel->profileCurveValueBox(1)->setValue(0.425); },
      [&](const Tuft& t) { return t.profileCurve == edited; }, true);
  if (QTest::currentTestFailed()) return;
  edit(
      "add a profile curve value",
      [&] { QTest::mouseClick(panel->addCurveValueButton(), Qt::LeftButton); },
      [&](const Tuft& t) { return t.profileCurve == resampleProfileCurve(edited, 6); }, true);
  if (QTest::currentTestFailed()) return;
  QCOMPARE(table->rowCount(), 6);
  const std::vector<double> six = document->project().findTuft(id)->profileCurve;
  edit(
      "remove a profile curve value",
      [&] { QTest::mouseClick(panel->removeCurveValueButton(), Qt::LeftButton); },
      [&](const Tuft& t) { return t.profileCurve == resampleProfileCurve(six, 5); }, true);
  if (QTest::currentTestFailed()) return;

  // Back to the smooth profile: the curve is kept (docs/styles.md), so choosing Curve again
  // brings it back rather than a new starting curve.
  const std::vector<double> kept = document->project().findTuft(id)->profileCurve;
  edit(
      "profile back", [&] { choose(panel->profileBox(), static_cast<int>(ProfileShape::Smooth)); },
      [&](const Tuft& t) { return t.profile == ProfileShape::Smooth && t.profileCurve == kept; },
      true);
  if (QTest::currentTestFailed()) return;
  QVERIFY(!table->isEnabled());
  choose(panel->profileBox(), static_cast<int>(ProfileShape::Curve));
  QCOMPARE(document->project().findTuft(id)->profileCurve, kept);

  // The whole style survives saving and opening again.
  const QString path = temp_.filePath("styled.tuft.json");
  document->save(path);
  const auto reopened = Document::read(path.toStdString());
  QVERIFY(reopened->project.findTuft(id)->style == document->project().findTuft(id)->style);
  QCOMPARE(reopened->project.findTuft(id)->profileCurve, kept);

  // Undoing everything gives back the plain tuft exactly.
  while (undo->canUndo() && undo->index() > 1) undo->undo();
  const Tuft& plain = *document->project().findTuft(id);
  QVERIFY(plain.style == TuftStyle());
  QVERIFY(plain.profile == ProfileShape::Smooth);
  QVERIFY(plain.profileCurve.empty());
  QCOMPARE(panel->shapeBox()->currentData().toInt(), static_cast<int>(CrossSectionShape::Round));
  QCOMPARE(panel->twistBox()->value(), 0.0);
  QVERIFY(hairIsFresh(*document));
}

void ModelerTest::styleSpinBoxDragIsOneUndoStep() {
  auto window = makeWindow();
  const std::int32_t id = drawTuft(*window, {0.3, -0.5, 0.8}, {{20, -40}, {50, 10}});
  QVERIFY(id != 0);
  Document* document = window->document();
  QUndoStack* undo = document->undoStack();
  const Project before = document->project();
  QDoubleSpinBox* twist = window->tuftPanel()->twistBox();
  // Arrow steps in one box are one edit, up to leaving it.
  twist->stepUp();
  twist->stepUp();
  twist->stepUp();
  QCOMPARE(document->project().findTuft(id)->style.twist, 45.0);
  QCOMPARE(undo->count(), 2); // draw + the twist
  emit twist->editingFinished();
  twist->stepDown();
  QCOMPARE(document->project().findTuft(id)->style.twist, 30.0);
  QCOMPARE(undo->count(), 3);
  undo->undo();
  QCOMPARE(document->project().findTuft(id)->style.twist, 45.0);
  QCOMPARE(twist->value(), 45.0);
  undo->undo();
  QVERIFY(document->project() == before);
  QCOMPARE(twist->value(), 0.0);

  // A profile curve needs values above 0 (a 0 would cut the tuft in two): the value boxes
  // go no lower than kMinProfileCurveValue, and that is what the tuft gets.
  choose(window->tuftPanel()->profileBox(), static_cast<int>(ProfileShape::Curve));
  QDoubleSpinBox* value = window->tuftPanel()->profileCurveValueBox(0);
  QVERIFY(value);
  value->setValue(0.0);
  QCOMPARE(value->value(), kMinProfileCurveValue);
  QCOMPARE(document->project().findTuft(id)->profileCurve.front(), kMinProfileCurveValue);
}

void ModelerTest::styleEditRegeneratesFill() {
  auto window = makeWindow();
  Document* document = window->document();
  const auto [a, b] = drawTwoBackTufts(*window);
  QVERIFY(a != 0 && b != 0);
  FillPanel* fills = window->fillPanel();
  chooseFillEnds(*fills, a, b);
  QTest::mouseClick(fills->createButton(), Qt::LeftButton);
  QCOMPARE(document->project().fills.size(), std::size_t(1));
  const Fill fill = document->project().fills.front();
  const std::vector<std::int32_t> generated = document->generatedTufts(fill.id);
  QVERIFY(generated.size() >= 2);

  // A generated tuft's style is the fill's: shown, not editable.
  window->tools()->select({Selection::Kind::Tuft, generated.front()});
  QVERIFY(!window->tuftPanel()->shapeBox()->isEnabled());
  QVERIFY(!window->tuftPanel()->twistBox()->isEnabled());

  // Twisting the start tuft twists the tufts between A and B by the generator's eq. 4:
  // exactly what generateFill makes of the edited tufts.
  window->tools()->select({Selection::Kind::Tuft, a});
  const Project before = document->project();
  window->tuftPanel()->twistBox()->setValue(120.0);
  QCOMPARE(document->project().findTuft(a)->style.twist, 120.0);
  const FillResult expected =
      generateFill(fill, *document->project().findTuft(a), *document->project().findTuft(b),
                   *document->head().surface, document->project().settings);
  QVERIFY(!expected.around.empty());
  int twisted = 0;
  for (std::size_t i = 0; i < expected.around.size(); ++i) {
    const Tuft* made = document->findTuft(document->generatedTufts(fill.id)[i]);
    QVERIFY(made);
    QCOMPARE(made->style.twist, expected.around[i].style.twist);
    if (made->style.twist > 0 && made->style.twist < 120.0) ++twisted;
  }
  QVERIFY(twisted > 0);
  // The user tuft and the fill's tufts were swept again, nothing else, and the hair is what a
  // build from scratch makes.
  QCOMPARE(document->lastTiming().swept,
           static_cast<int>(1 + document->generatedTufts(fill.id).size()));
  QVERIFY(hairIsFresh(*document));
  document->undoStack()->undo();
  QVERIFY(document->project() == before);
  for (std::int32_t made : document->generatedTufts(fill.id))
    QCOMPARE(document->findTuft(made)->style.twist, 0.0);
  QVERIFY(hairIsFresh(*document));
}

void ModelerTest::toonShadingChangesPicture() {
  auto window = makeWindow();
  QVERIFY(!scriptedSession(*window).empty());
  window->view()->setStandardView("three-quarter");
  vtkSmartPointer<vtkImageData> shaded = window->view()->capture();
  window->action("toon")->trigger();
  QVERIFY(window->view()->toon());
  vtkSmartPointer<vtkImageData> toon = window->view()->capture();
  const tuft::vtk::ImageComparison difference = tuft::vtk::compareImages(toon, shaded, 0.0);
  QVERIFY2(difference.error > 1.0, qPrintable(QString::number(difference.error)));
  const QString out = QString(TUFT_TEST_OUTPUT_DIR) + "/modeler-toon.png";
  tuft::vtk::writePng(toon, out.toStdString());
  window->action("toon")->trigger();
  const tuft::vtk::ImageComparison back =
      tuft::vtk::compareImages(window->view()->capture(), shaded, 0.0);
  QCOMPARE(back.error, 0.0);
}

void ModelerTest::sessionMatchesBaseline() {
  auto window = makeWindow();
  window->view()->setFixedSize(kShotSize, kShotSize);
  QApplication::processEvents();
  window->view()->setStandardView("front");
  window->view()->render();
  QVERIFY(!scriptedSession(*window).empty());
  // From behind: the two locks at the sides and the fill between them around the back.
  window->view()->setStandardView("back");
  vtkSmartPointer<vtkImageData> picture = window->view()->capture();
  const QString out = QString(TUFT_TEST_OUTPUT_DIR) + "/modeler-session.png";
  tuft::vtk::writePng(picture, out.toStdString());
  const QString baseline = QString(TUFT_TEST_SOURCE_DIR) + "/baselines/modeler-session.png";
  if (!QFileInfo::exists(baseline))
    QFAIL(qPrintable("no baseline " + baseline + "; the picture is " + out +
                     ": look at it, then copy it there"));
  const tuft::vtk::ImageComparison result =
      tuft::vtk::compareImages(picture, baseline.toStdString(), 0.15);
  QVERIFY2(result.passed, qPrintable(QString("error %1 > threshold %2, picture %3x%4, baseline "
                                             "%5x%6; the picture is %7")
                                         .arg(result.error)
                                         .arg(result.threshold)
                                         .arg(result.width)
                                         .arg(result.height)
                                         .arg(result.baselineWidth)
                                         .arg(result.baselineHeight)
                                         .arg(out)));
}

void ModelerTest::editOneTuftOfThousand() {
  auto window = makeWindow();
  Document* document = window->document();
  // 1000 user tufts on a grid of directions over the upper head.
  Project project = document->project();
  int id = 1;
  for (int row = 0; row < 20; ++row) {
    for (int column = 0; column < 50; ++column) {
      const double theta = 2 * M_PI * column / 50.0;
      const double phi = 0.1 + 1.2 * row / 20.0;
      const Vec3 direction(std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta),
                           std::sin(phi));
      const auto root = document->head().surface->scalpPoint(direction);
      QVERIFY(root.has_value());
      Tuft tuft;
      tuft.id = id++;
      tuft.points = {root->point, root->point + direction * 1.5 - Vec3(0, 0, 1.0),
                     root->point + direction * 2.0 - Vec3(0, 0, 3.0)};
      tuft.d = 30;
      project.tufts.push_back(tuft);
    }
  }
  QElapsedTimer clock;
  clock.start();
  document->change("Make 1000 tufts", project);
  window->view()->render();
  const qint64 full = clock.elapsed();
  QCOMPARE(document->hairstyle().tufts.size(), std::size_t(1000));
  QCOMPARE(document->lastTiming().swept, 1000);

  window->tools()->select({Selection::Kind::Tuft, 500});
  QSlider* slider = window->tuftPanel()->dControl()->slider();
  std::vector<qint64> edits, frames;
  for (int d : {31, 32, 33, 34, 35}) {
    clock.restart();
    slider->setValue(d);
    edits.push_back(clock.elapsed());
    clock.restart();
    window->view()->render();
    frames.push_back(clock.elapsed());
    QCOMPARE(document->lastTiming().swept, 1);
    QCOMPARE(document->lastTiming().reused, 999);
    QVERIFY(document->lastTiming().patched);
  }
  QCOMPARE(document->project().findTuft(500)->d, 35);
  std::sort(edits.begin(), edits.end());
  std::sort(frames.begin(), frames.end());
  const RebuildTiming& t = document->lastTiming();
  qInfo("1000 tufts, %zu triangles: first build and frame %lld ms; one d change: edit (re-sweep, "
        "merge, panels) median %lld ms [fills %.2f, sweep %.2f, merge %.2f, polydata %.2f ms], "
        "frame median %lld ms",
        document->mesh().triangleCount(), static_cast<long long>(full),
        static_cast<long long>(edits[edits.size() / 2]), t.expand, t.sweep, t.merge, t.convert,
        static_cast<long long>(frames[frames.size() / 2]));
}

void ModelerTest::editStartOfLargeFill() {
  auto window = makeWindow();
  Document* document = window->document();
  const std::int32_t a = drawTuft(*window, {0.55, -0.55, 0.6}, {{20, 20}, {35, 90}});
  QVERIFY(a != 0);
  // Once around the head from one tuft, dense: about a thousand generated tufts.
  Project project = document->project();
  project.settings.k = 4.0;
  Fill fill;
  fill.id = 1;
  fill.start = a;
  fill.end = a;
  fill.mW = 100;
  fill.mU = 90;
  fill.mD = 60;
  project.fills.push_back(fill);
  document->change("Large fill", project);
  const std::size_t generated = document->generatedTufts(1).size();
  QVERIFY2(generated >= 800, qPrintable(QString::number(generated)));
  window->tools()->select({Selection::Kind::Tuft, a});
  QElapsedTimer clock;
  std::vector<qint64> edits, frames;
  for (int d : {51, 52, 53}) {
    clock.start();
    window->tuftPanel()->dControl()->slider()->setValue(d);
    edits.push_back(clock.elapsed());
    clock.restart();
    window->view()->render();
    frames.push_back(clock.elapsed());
    // The start tuft and everything its fill makes, nothing else.
    QCOMPARE(document->lastTiming().swept, static_cast<int>(1 + generated));
  }
  std::sort(edits.begin(), edits.end());
  std::sort(frames.begin(), frames.end());
  const RebuildTiming& t = document->lastTiming();
  qInfo("fill of %zu tufts, %zu triangles: d of its start tuft: edit median %lld ms [fills %.2f, "
        "sweep %.2f, merge %.2f, polydata %.2f ms], frame median %lld ms",
        generated, document->mesh().triangleCount(),
        static_cast<long long>(edits[edits.size() / 2]), t.expand, t.sweep, t.merge, t.convert,
        static_cast<long long>(frames[frames.size() / 2]));
}

void ModelerTest::deleteRepaintsTheList() {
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

void ModelerTest::fillPanelEditsAreSeparateUndoSteps() {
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

void ModelerTest::bakeFillKeepsTheGeneratorsIdsAndNames() {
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

int main(int argc, char* argv[]) {
  // The xcb platform: the offscreen one draws black framebuffers for VTK.
  qputenv("QT_QPA_PLATFORM", "xcb");
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  // Recent files and settings of the tests stay out of the user's.
  QApplication::setOrganizationName("tuft-tests");
  QApplication::setApplicationName("tuft-modeler-tests");
  QTest::setMainSourcePath(__FILE__);
  ModelerTest test;
  if (argc == 4 && QString(argv[1]) == "--recovery-victim")
    return test.runRecoveryVictim(argv[2], argv[3]);
  return QTest::qExec(&test, argc, argv);
}

#include "test_modeler.moc"
