//! Modeler QTests: the rough edges a new user meets in the first hour. The bundled sample
//! opens as an untitled copy and the unsaved-changes question defaults to Cancel; tool bar
//! buttons that stay put; a selection shown as an outline, the tuft's colour left visible;
//! a status bar that says the current state; a picture opened by mistake named as such;
//! undo from a spin box; the fill panel reachable at 1280x800; a visible toon button state;
//! and the coarse level of detail while the camera moves.

#include "modeler_support.h"

#include "tools.h"

#include "tuft/vtk/render.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QCryptographicHash>
#include <QFile>
#include <QImage>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QTest>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QWindow>

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <memory>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

namespace {

QByteArray fileHash(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QCryptographicHash::hash(file.readAll(), QCryptographicHash::Sha256);
}

// The RGB of a captured picture at a widget position (the picture's rows go bottom up).
std::array<int, 3> pixel(vtkImageData* image, const QPoint& at) {
  const int* size = image->GetDimensions();
  const int x = std::clamp(at.x(), 0, size[0] - 1);
  const int y = std::clamp(size[1] - 1 - at.y(), 0, size[1] - 1);
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
  return {p[0], p[1], p[2]};
}

int differingPixels(vtkImageData* a, vtkImageData* b) {
  const int* size = a->GetDimensions();
  int count = 0;
  for (int y = 0; y < size[1]; ++y)
    for (int x = 0; x < size[0]; ++x) {
      const auto* p = static_cast<const unsigned char*>(a->GetScalarPointer(x, y, 0));
      const auto* q = static_cast<const unsigned char*>(b->GetScalarPointer(x, y, 0));
      if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2]) ++count;
    }
  return count;
}

// The middle of a tuft's swept tube: the centre of its ring nearest half its length.
Vec3 tuftMiddle(const Document& document, std::int32_t id) {
  const HairMesh* mesh = document.tuftMesh(id);
  float best = 2;
  for (float s : mesh->arcFraction) best = std::min(best, std::abs(s - 0.5f));
  Vec3 sum(0.0);
  int n = 0;
  for (std::size_t i = 0; i < mesh->positions.size(); ++i) {
    if (std::abs(mesh->arcFraction[i] - 0.5f) != best) continue;
    sum += Vec3(mesh->positions[i]);
    ++n;
  }
  return sum / double(std::max(n, 1));
}

// Mean absolute difference per channel of two pictures of one size.
double meanDifference(const QImage& a, const QImage& b) {
  double sum = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
      sum += std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) +
             std::abs(qBlue(p) - qBlue(q));
    }
  return sum / (3.0 * a.width() * a.height());
}

// Calls `answer` with the first modal widget that shows up, from inside its exec().
void whenModal(const std::function<void(QWidget*)>& answer) {
  auto* poll = new QTimer;
  poll->setInterval(20);
  auto tries = std::make_shared<int>(0);
  QObject::connect(poll, &QTimer::timeout, [poll, answer, tries] {
    QWidget* modal = QApplication::activeModalWidget();
    // Shown and given the focus (or a second gone by): only then does it take keys as a
    // user's.
    if (!modal || !modal->windowHandle() || !modal->windowHandle()->isExposed()) return;
    if (QApplication::activeWindow() != modal && ++*tries < 50) return;
    poll->stop();
    poll->deleteLater();
    answer(modal);
  });
  poll->start();
}

} // namespace

class FirstHourTest : public ModelerTest {
  Q_OBJECT

private slots:
  void bundledSampleOpensAsUntitledCopy();
  void unsavedChangesQuestionDefaultsToCancel();
  void toolbarButtonsStayPut();
  void selectedTuftKeepsItsColour();
  void statusBarShowsTheCurrentState();
  void openingAPictureSaysWhatItIs();
  void undoKeysWorkInSpinBoxes();
  void fillPanelComesIntoViewInAShortWindow();
  void toonButtonShowsItsState();
  void cameraMoveDrawsCoarseHair();
  void coarseHairCounts();
  void cameraMoveDrawsCoarseHead();
};

void FirstHourTest::bundledSampleOpensAsUntitledCopy() {
  auto window = makeWindow();
  const QString sample = QString(TUFT_TEST_DATA_DIR) + "/samples/anime-bob.tuft.json";
  QVERIFY(isBundledSample(sample));
  const QByteArray before = fileHash(sample);
  QVERIFY2(window->openProject(sample), qPrintable(window->lastError()));
  // An untitled copy: no file to save to, so Save must ask where.
  QCOMPARE(window->document()->path(), QString());
  QVERIFY(!window->document()->project().tufts.empty());
  QVERIFY(window->statusText().contains("untitled copy"));
  const std::int32_t first = window->document()->project().tufts.front().id;
  window->tools()->select({Selection::Kind::Tuft, first});
  QVERIFY(window->deleteSelection());
  bool askedWhere = false;
  whenModal([&askedWhere](QWidget* modal) {
    askedWhere = modal->inherits("QFileDialog");
    modal->close();
  });
  QVERIFY(pressKey(window.get(), Qt::Key_S, Qt::ControlModifier));
  QTRY_VERIFY(askedWhere);
  QCOMPARE(fileHash(sample), before);
  QVERIFY(window->document()->isModified());
  // A copy elsewhere opens as itself.
  QVERIFY(!isBundledSample(temp_.filePath("anime-bob.tuft.json")));
}

void FirstHourTest::unsavedChangesQuestionDefaultsToCancel() {
  MainWindowOptions options = quietOptions();
  options.interactive = true;
  auto window =
      openSampleCopy(temp_, "anime-fill", [&] { return std::make_unique<MainWindow>(options); });
  window->show();
  QVERIFY(QTest::qWaitForWindowExposed(window.get()));
  const QString path = window->document()->path();
  const QByteArray saved = fileHash(path);
  window->tools()->select({Selection::Kind::Tuft, window->document()->project().tufts[0].id});
  QVERIFY(window->deleteSelection());
  const Project edited = window->document()->project();
  QMessageBox::StandardButton defaultButton = QMessageBox::NoButton;
  // The question of File > New, answered with Enter as a hurried user would.
  whenModal([&defaultButton](QWidget* modal) {
    auto* box = qobject_cast<QMessageBox*>(modal);
    if (!box) {
      modal->close();
      return;
    }
    if (box->defaultButton()) defaultButton = box->standardButton(box->defaultButton());
    QTest::keyClick(box->windowHandle(), Qt::Key_Return);
  });
  window->action("new")->trigger();
  QCOMPARE(defaultButton, QMessageBox::Cancel);
  // Nothing written, nothing lost.
  QCOMPARE(fileHash(path), saved);
  QVERIFY(window->document()->project() == edited);
  QVERIFY(window->document()->isModified());
}

void FirstHourTest::toolbarButtonsStayPut() {
  auto window = makeWindow();
  auto* bar = window->findChild<QToolBar*>("toolbar");
  QVERIFY(bar);
  QWidget* undo = bar->widgetForAction(window->action("undo"));
  QWidget* toon = bar->widgetForAction(window->action("toon"));
  QVERIFY(undo && toon);
  const QRect undoBefore = undo->geometry(), toonBefore = toon->geometry();
  QVERIFY(drawTuft(*window, {0.3, -0.5, 0.8}, {{20, -40}}) != 0);
  QApplication::processEvents();
  // The menu names the step; the button keeps its label and says the step in its tool tip.
  QCOMPARE(window->action("undo")->text(), QString("&Undo Draw tuft"));
  QCOMPARE(undo->toolTip(), QString("Undo Draw tuft"));
  QCOMPARE(undo->geometry(), undoBefore);
  QCOMPARE(toon->geometry(), toonBefore);
}

void FirstHourTest::selectedTuftKeepsItsColour() {
  auto window = makeWindow();
  const std::int32_t id = drawTuft(*window, {0.3, -0.5, 0.8}, {{25, -45}, {40, -90}});
  QVERIFY(id != 0);
  // Without the handles and their polygon the selection is all the picture can differ by.
  window->action("show-points")->setChecked(false);
  const Color red{217, 26, 26};
  window->tools()->select({Selection::Kind::Tuft, id});
  emit window->tuftPanel()->colorChosen(red);
  QCOMPARE(window->document()->project().findTuft(id)->color, red);
  vtkSmartPointer<vtkImageData> selected = window->view()->capture();
  window->tools()->select({});
  vtkSmartPointer<vtkImageData> plain = window->view()->capture();
  const QPoint middle = screenPoint(window->view(), tuftMiddle(*window->document(), id));
  const std::array<int, 3> shown = pixel(selected, middle);
  // The tuft itself as without the selection: its new colour is what the user sees.
  QCOMPARE(shown, pixel(plain, middle));
  QVERIFY2(shown[0] > 2 * shown[1] && shown[0] > 2 * shown[2],
           qPrintable(QString("%1 %2 %3").arg(shown[0]).arg(shown[1]).arg(shown[2])));
  // And an outline around it: a few hundred pixels at most, not the tuft's whole area.
  const int outline = differingPixels(selected, plain);
  QVERIFY2(outline > 50, qPrintable(QString::number(outline)));
}

void FirstHourTest::statusBarShowsTheCurrentState() {
  MainWindowOptions options = quietOptions();
  options.statusMessageMs = 150;
  auto window = makeWindow(options);
  // No tufts: nothing to click yet.
  QVERIFY2(!window->statusText().contains("click a tuft", Qt::CaseInsensitive),
           qPrintable(window->statusText()));
  QVERIFY(window->statusText().contains("No tufts yet"));
  window->action("draw")->trigger();
  window->action("select")->trigger();
  QVERIFY2(window->statusText().contains("No tufts yet"), qPrintable(window->statusText()));

  const auto [a, b] = drawTwoBackTufts(*window);
  QVERIFY(a != 0 && b != 0);
  window->action("select")->trigger();
  chooseFillEnds(*window->fillPanel(), a, b);
  QTest::mouseClick(window->fillPanel()->createButton(), Qt::LeftButton);
  QVERIFY2(window->statusText().startsWith("Fill 1 made"), qPrintable(window->statusText()));
  // The message goes; the state comes back.
  QTRY_COMPARE_WITH_TIMEOUT(window->statusText(), window->stateText(), 2000);
  QCOMPARE(window->statusText(), QString("Fill 1 selected: change it in the fill panel; Esc "
                                         "clears the selection"));
  window->tools()->select({});
  QCOMPARE(window->statusText(),
           QString("Select: click a tuft to select it; press D to draw a new one"));
}

void FirstHourTest::openingAPictureSaysWhatItIs() {
  auto window = makeWindow();
  const Project before = window->document()->project();
  const QString png = temp_.filePath("picture.png");
  tuft::vtk::writePng(window->view()->capture(), png.toStdString());
  QVERIFY(!window->openProject(png));
  QCOMPARE(window->lastError(), QString("picture.png is a PNG picture, not a tuft project (a "
                                        ".tuft.json file)"));
  const QString ply = temp_.filePath("head.ply");
  QFile file(ply);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write("ply\nformat ascii 1.0\nelement vertex 0\nend_header\n");
  file.close();
  QVERIFY(!window->openProject(ply));
  QVERIFY2(window->lastError().startsWith("head.ply is a PLY mesh (import it with File > Import "
                                          "Head)"),
           qPrintable(window->lastError()));
  QVERIFY(window->document()->project() == before);
}

void FirstHourTest::undoKeysWorkInSpinBoxes() {
  auto window = makeWindow();
  const std::int32_t id = drawTuft(*window, {0.3, -0.5, 0.8}, {{20, -40}});
  QVERIFY(id != 0);
  window->action("select")->trigger();
  window->tools()->select({Selection::Kind::Tuft, id});
  const int d0 = window->document()->project().findTuft(id)->d;
  QSpinBox* spin = window->tuftPanel()->dControl()->spinBox();
  window->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(window.get()));
  spin->setFocus();
  QTRY_VERIFY(spin->hasFocus());
  QWindow* input = window->windowHandle();
  // A value typed and confirmed, then one typed and not confirmed yet.
  spin->selectAll();
  QTest::keyClick(input, Qt::Key_7);
  QTest::keyClick(input, Qt::Key_0);
  QTest::keyClick(input, Qt::Key_Return);
  QCOMPARE(window->document()->project().findTuft(id)->d, 70);
  spin->selectAll();
  QTest::keyClick(input, Qt::Key_8);
  QTest::keyClick(input, Qt::Key_5);
  // Ctrl+Z with the focus in the box: the typed value becomes its own step and is undone.
  // Shortcuts go to the active window only, and other tests' windows on the same display may
  // take the activation meanwhile: each shortcut is pressed with the window made active.
  QVERIFY(pressKey(window.get(), Qt::Key_Z, Qt::ControlModifier));
  QCOMPARE(window->document()->project().findTuft(id)->d, 70);
  QVERIFY(pressKey(window.get(), Qt::Key_Z, Qt::ControlModifier));
  QCOMPARE(window->document()->project().findTuft(id)->d, d0);
  QCOMPARE(spin->value(), d0);
  QVERIFY(pressKey(window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier));
  QCOMPARE(window->document()->project().findTuft(id)->d, 70);
  QVERIFY(pressKey(window.get(), Qt::Key_Y, Qt::ControlModifier));
  QCOMPARE(window->document()->project().findTuft(id)->d, 85);
  // The focus stayed in the box (the window's focus widget, whether or not another test's
  // window on the display is active now).
  QCOMPARE(window->focusWidget(), static_cast<QWidget*>(spin));
}

void FirstHourTest::fillPanelComesIntoViewInAShortWindow() {
  auto window = std::make_unique<MainWindow>(quietOptions());
  QVERIFY(window->newProject());
  window->resize(1280, 800);
  window->show();
  QVERIFY(QTest::qWaitForWindowExposed(window.get()));
  window->view()->setStandardView("front");
  QApplication::processEvents();
  const auto [a, b] = drawTwoBackTufts(*window);
  QVERIFY(a != 0 && b != 0);
  Fill values = window->fillPanel()->values();
  values.start = a;
  values.end = b;
  QVERIFY2(window->createFill(values), qPrintable(window->lastError()));
  window->tools()->select({});
  window->tools()->select({Selection::Kind::Tuft, a});
  QApplication::processEvents();
  auto* scroll = qobject_cast<QScrollArea*>(
      window->fillPanel()->parentWidget()->parentWidget()->parentWidget());
  QVERIFY(scroll);
  QWidget* viewport = scroll->viewport();
  auto shown = [viewport](QWidget* control) {
    return viewport->rect().contains(
        QRect(control->mapTo(viewport, QPoint(0, 0)), control->size()));
  };
  // The window is too short for both panels: a drawn tuft shows the tuft panel's top ...
  QVERIFY(scroll->verticalScrollBar()->maximum() > 0);
  QVERIFY(shown(window->tuftPanel()->dControl()));
  // ... and a fill, chosen in the list, brings the whole fill panel into view, its buttons too.
  window->tools()->select({Selection::Kind::Fill, 1});
  QApplication::processEvents();
  for (QWidget* control : {static_cast<QWidget*>(window->fillPanel()->mWControl()),
                           static_cast<QWidget*>(window->fillPanel()->createButton())})
    QVERIFY2(shown(control), qPrintable(QString("%1 at %2 of a viewport %3 high")
                                            .arg(control->metaObject()->className())
                                            .arg(control->mapTo(viewport, QPoint(0, 0)).y())
                                            .arg(viewport->height())));
}

void FirstHourTest::toonButtonShowsItsState() {
  auto window = makeWindow();
  auto* bar = window->findChild<QToolBar*>("toolbar");
  QWidget* button = bar->widgetForAction(window->action("toon"));
  QVERIFY(button);
  const QRect place = button->geometry();
  const QImage off = button->grab().toImage().convertToFormat(QImage::Format_RGB32);
  window->action("toon")->setChecked(true);
  QApplication::processEvents();
  const QImage on = button->grab().toImage().convertToFormat(QImage::Format_RGB32);
  // Toggled in place: the same size, nothing moved.
  QCOMPARE(button->geometry(), place);
  // The whole button changes colour, not only its frame.
  const double difference = meanDifference(on, off);
  QVERIFY2(difference > 40, qPrintable(QString::number(difference)));
}

void FirstHourTest::cameraMoveDrawsCoarseHair() {
  auto window = openSampleCopy(temp_, "anime-fill", [] {
    auto w = std::make_unique<MainWindow>(quietOptions());
    w->resize(1000, 700);
    w->show();
    return w;
  });
  QVERIFY(QTest::qWaitForWindowExposed(window.get()));
  HairView* view = window->view();
  QVERIFY(view->levelOfDetail());
  // Whatever this machine's speed: any full frame is slower than a million a second.
  view->interactor()->SetDesiredUpdateRate(1e6);
  view->render();
  QVERIFY(!view->lastFrameCoarse());
  const QPoint centre(view->width() / 2, view->height() / 2);
  bool coarseDuringDrag = false;
  send(view, QEvent::MouseMove, centre, Qt::NoButton, Qt::NoButton);
  send(view, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= 4; ++i) {
    send(view, QEvent::MouseMove, centre + QPoint(15 * i, 0), Qt::NoButton, Qt::LeftButton);
    view->renderWindow()->Render();
    coarseDuringDrag = coarseDuringDrag || view->lastFrameCoarse();
  }
  QVERIFY(coarseDuringDrag);
  send(view, QEvent::MouseButtonRelease, centre + QPoint(60, 0), Qt::LeftButton, Qt::NoButton);
  view->renderWindow()->Render();
  // Still again: the full mesh.
  QVERIFY(!view->lastFrameCoarse());
  const vtkIdType full = window->document()->hairPolyData()->GetNumberOfCells();
  const vtkIdType coarse = view->coarseHairFilter()->GetOutput()->GetNumberOfCells();
  QVERIFY2(coarse > 0 && 3 * coarse < full, qPrintable(QString("%1 of %2").arg(coarse).arg(full)));
  QCOMPARE(view->coarseHairFilter()->GetExecutions(), 1);
  // Off: every frame is the full mesh.
  view->setLevelOfDetail(false);
  send(view, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
  send(view, QEvent::MouseMove, centre + QPoint(20, 0), Qt::NoButton, Qt::LeftButton);
  view->renderWindow()->Render();
  QVERIFY(!view->lastFrameCoarse());
  send(view, QEvent::MouseButtonRelease, centre + QPoint(20, 0), Qt::LeftButton, Qt::NoButton);
}

void FirstHourTest::coarseHairCounts() {
  auto window = makeWindow();
  const std::int32_t id = drawTuft(*window, {0.3, -0.5, 0.8}, {{20, -40}, {30, -90}});
  QVERIFY(id != 0);
  const HairMesh* mesh = window->document()->tuftMesh(id);
  const int sides = window->document()->project().settings.sweep.sides;
  const auto rings = static_cast<int>((mesh->vertexCount() - 2) / sides);
  vtkSmartPointer<vtkPolyData> coarse = coarseHair(window->document()->hairPolyData(), 2, 2);
  // Rings 0, 2, 4, ... and the last; every other vertex of a ring; the two apexes.
  const int keptRings = (rings + 1) / 2 + (rings % 2 == 0 ? 1 : 0);
  const int keptSides = sides / 2;
  QCOMPARE(coarse->GetNumberOfPoints(), vtkIdType(keptRings * keptSides + 2));
  QCOMPARE(coarse->GetNumberOfCells(), vtkIdType(2 * keptRings * keptSides));
}

// The head is drawn coarse with the coarse hair: decimated once per head to about a quarter
// of its triangles, and drawn whole again when the camera stops.
void FirstHourTest::cameraMoveDrawsCoarseHead() {
  auto window = openSampleCopy(temp_, "anime-fill", [] {
    auto w = std::make_unique<MainWindow>(quietOptions());
    w->resize(1000, 700);
    w->show();
    return w;
  });
  QVERIFY(QTest::qWaitForWindowExposed(window.get()));
  HairView* view = window->view();
  view->interactor()->SetDesiredUpdateRate(1e6);
  view->render();
  const vtkIdType full = view->headTriangles();
  QVERIFY2(full > 4 * kMinCoarseHeadTriangles, qPrintable(QString::number(full)));
  QCOMPARE(view->shownHead()->GetNumberOfCells(), full);
  QCOMPARE(view->coarseHeadFilter()->GetExecutions(), 0); // not made before it is drawn
  const QPoint centre(view->width() / 2, view->height() / 2);
  // Two drags: the coarse head is made on the first one's first coarse frame only.
  for (int drag = 0; drag < 2; ++drag) {
    send(view, QEvent::MouseMove, centre, Qt::NoButton, Qt::NoButton);
    send(view, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
    int coarseFrames = 0;
    for (int i = 1; i <= 4; ++i) {
      send(view, QEvent::MouseMove, centre + QPoint(15 * i, 0), Qt::NoButton, Qt::LeftButton);
      view->renderWindow()->Render();
      if (!view->lastFrameCoarse()) {
        QCOMPARE(view->shownHead()->GetNumberOfCells(), full);
        continue;
      }
      ++coarseFrames;
      const vtkIdType coarse = view->shownHead()->GetNumberOfCells();
      QCOMPARE(coarse, view->coarseHeadTriangles());
      // vtkQuadricDecimation to a quarter, within a percent of the head.
      QVERIFY2(std::abs(4 * coarse - full) < full / 25,
               qPrintable(QString("%1 of %2").arg(coarse).arg(full)));
      QCOMPARE(view->shownHead()->GetPointData()->GetNormals() != nullptr, true);
    }
    QVERIFY(coarseFrames > 0);
    send(view, QEvent::MouseButtonRelease, centre + QPoint(60, 0), Qt::LeftButton, Qt::NoButton);
    view->renderWindow()->Render();
    QVERIFY(!view->lastFrameCoarse());
    QCOMPARE(view->shownHead()->GetNumberOfCells(), full);
    QCOMPARE(view->coarseHeadFilter()->GetExecutions(), 1);
  }
  // Off: the head is drawn whole while the camera moves.
  view->setLevelOfDetail(false);
  send(view, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
  send(view, QEvent::MouseMove, centre + QPoint(20, 0), Qt::NoButton, Qt::LeftButton);
  view->renderWindow()->Render();
  QCOMPARE(view->shownHead()->GetNumberOfCells(), full);
  send(view, QEvent::MouseButtonRelease, centre + QPoint(20, 0), Qt::LeftButton, Qt::NoButton);
  QCOMPARE(view->coarseHeadFilter()->GetExecutions(), 1);
}

std::unique_ptr<QObject> tuft::modeler::testing::makeFirstHourTest() {
  return std::make_unique<FirstHourTest>();
}

#include "test_modeler_first_hour.moc"
