//! The modeler tests' shared input, readers and windows (modeler_support.h).

#include "modeler_support.h"

#include "tools.h"

#include "tuft/fill.h"
#include "tuft/vtk/polydata.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QMouseEvent>
#include <QScreen>
#include <QSlider>
#include <QSpinBox>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>
#include <QWindow>

#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <glm/geometric.hpp>

#include <algorithm>

namespace tuft::modeler::testing {

MainWindowOptions quietOptions(const QString& recoveryFolder) {
  MainWindowOptions options;
  options.interactive = false;
  options.autosave = !recoveryFolder.isEmpty();
  options.recoveryFolder = recoveryFolder;
  return options;
}

void send(QWidget* widget, QEvent::Type type, const QPoint& at, Qt::MouseButton button,
          Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers) {
  QMouseEvent event(type, QPointF(at), QPointF(widget->mapToGlobal(at)), button, buttons,
                    modifiers);
  QApplication::sendEvent(widget, &event);
}

void click(QWidget* widget, const QPoint& at, Qt::KeyboardModifiers modifiers) {
  send(widget, QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton, modifiers);
  send(widget, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, modifiers);
  send(widget, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton, modifiers);
}

void doubleClick(QWidget* widget, const QPoint& at) {
  click(widget, at);
  send(widget, QEvent::MouseButtonDblClick, at, Qt::LeftButton, Qt::LeftButton);
  send(widget, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
}

void drag(QWidget* widget, const QPoint& from, const QPoint& to, int steps,
          Qt::KeyboardModifiers modifiers) {
  send(widget, QEvent::MouseMove, from, Qt::NoButton, Qt::NoButton, modifiers);
  send(widget, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, modifiers);
  for (int i = 1; i <= steps; ++i) {
    const QPoint at = from + (to - from) * i / steps;
    send(widget, QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton, modifiers);
  }
  send(widget, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, modifiers);
}

QPoint screenPoint(HairView* view, const Vec3& world) {
  return view->widgetPosition(world).toPoint();
}

QPoint tuftPoint(MainWindow& window, std::int32_t id) {
  const Tuft* t = window.document()->project().findTuft(id);
  return screenPoint(window.view(), t->points[t->points.size() / 2]);
}

Vec3 scalp(const Document& document, const Vec3& direction) {
  const auto hit = document.head().surface->scalpPoint(direction);
  if (!hit) qFatal("no scalp point in that direction");
  return hit->point;
}

double headSize(const Document& document) {
  const Bounds b = headBounds(document.head().mesh);
  return glm::length(b.max - b.min);
}

double distanceToHeadAlongView(const Document& document, HairView* view, const Vec3& p) {
  double position[3];
  view->renderer()->GetActiveCamera()->GetPosition(position);
  const Vec3 eye(position[0], position[1], position[2]);
  const auto hit = document.head().surface->firstHit(eye, p - eye);
  if (!hit) return 1e300;
  return glm::length(hit->point - p);
}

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

bool hairIsFresh(const Document& document) {
  const auto fresh = Document::build(document.project(), "", nullptr);
  const HairMesh& shown = document.mesh();
  return fresh->mesh.positions == shown.positions && fresh->mesh.normals == shown.normals &&
         fresh->mesh.triangles == shown.triangles && fresh->mesh.radius == shown.radius;
}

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

void chooseFillEnds(FillPanel& panel, std::int32_t start, std::int32_t end) {
  panel.startBox()->setCurrentIndex(panel.startBox()->findData(start));
  panel.endBox()->setCurrentIndex(panel.endBox()->findData(end));
}

std::vector<TreeRow> treeRows(QTreeWidget* tree) {
  std::vector<TreeRow> rows;
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
    rows.push_back({(*it)->data(0, Qt::UserRole).toInt(), (*it)->data(0, Qt::UserRole + 1).toInt(),
                    (*it)->text(0)});
  return rows;
}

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

bool sameRows(std::vector<TreeRow> shown, const std::vector<TreeRow>& expected) {
  for (std::size_t i = 0; i < shown.size() && i < expected.size(); ++i)
    if (expected[i].kind == 1) shown[i].label.clear();
  return shown == expected;
}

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

bool pressKey(QWidget* window, Qt::Key key, Qt::KeyboardModifiers modifiers) {
  window->activateWindow();
  if (!QTest::qWaitForWindowActive(window)) return false;
  QTest::keyClick(window->windowHandle(), key, modifiers);
  return true;
}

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

void ModelerTest::oneStep(MainWindow& window, const char* what, const std::function<void()>& step,
                          const std::function<Project(const Project&)>& expected) {
  Document* document = window.document();
  QUndoStack* undo = document->undoStack();
  const Project before = document->project();
  const int steps = undo->count();
  step();
  const Project after = document->project();
  QVERIFY2(!(after == before), what);
  QVERIFY2(after == expected(before), what);
  QCOMPARE(undo->count(), steps + 1);
  QVERIFY2(hairIsFresh(*document), what);
  undo->undo();
  QVERIFY2(document->project() == before, what);
  undo->redo();
  QVERIFY2(document->project() == after, what);
}

std::vector<std::int32_t> ModelerTest::drawThree(MainWindow& window) {
  const std::vector<QPoint> shape = {{0, -40}, {10, -80}};
  return {drawTuft(window, {0.55, -0.55, 0.6}, shape), drawTuft(window, {-0.55, -0.55, 0.6}, shape),
          drawTuft(window, {0.0, -0.45, 0.9}, shape)};
}

std::pair<std::int32_t, std::int32_t> ModelerTest::drawTwoBackTufts(MainWindow& window) {
  const std::vector<QPoint> shape = {{0, -40}, {10, -80}};
  return {drawTuft(window, {0.55, -0.55, 0.6}, shape),
          drawTuft(window, {-0.55, -0.55, 0.6}, shape)};
}

std::vector<Project> ModelerTest::scriptedSession(MainWindow& window) {
  // Two side locks seen from the front, out and down over the ears, a fill between them
  // around the back of the head (then not kept outside the head), then the first lock made
  // wider.
  std::vector<Project> states = {window.document()->project()};
  const std::int32_t a = drawTuft(window, {0.75, -0.25, 0.6}, {{22, 15}, {38, 80}, {40, 150}});
  states.push_back(window.document()->project());
  const std::int32_t b = drawTuft(window, {-0.75, -0.25, 0.6}, {{-22, 15}, {-38, 80}, {-40, 150}});
  states.push_back(window.document()->project());
  if (a == 0 || b == 0) return {};
  FillPanel* panel = window.fillPanel();
  chooseFillEnds(*panel, a, b);
  // The paper's rigid crown and neck tufts, as the baseline picture shows them (new fills in
  // the modeler follow the scalp by default).
  panel->followScalpBox()->setChecked(false);
  panel->mWControl()->spinBox()->setValue(60);
  QTest::mouseClick(panel->createButton(), Qt::LeftButton);
  states.push_back(window.document()->project());
  // Rigid neck tufts kept outside the head wrap round the neck like a collar: the fill is
  // unticked from Keep outside the head, as its picture shows the paper's tufts.
  if (window.document()->project().fills.empty()) return {};
  window.action("select")->trigger();
  window.tools()->select({Selection::Kind::Fill, window.document()->project().fills.back().id});
  if (!panel->keepOutsideBox()->isEnabled() || !panel->keepOutsideBox()->isChecked()) return {};
  panel->keepOutsideBox()->click();
  states.push_back(window.document()->project());
  window.tools()->select({Selection::Kind::Tuft, a});
  window.tuftPanel()->dControl()->slider()->setValue(75);
  states.push_back(window.document()->project());
  window.tools()->select({});
  window.action("select")->trigger();
  return states;
}

} // namespace tuft::modeler::testing
