//! Modeler QTests: strokes that go into the head. While a tuft is drawn, the pieces of its
//! stroke that enter the head are marked in the warning colour and the status bar says where;
//! the tuft made of it is kept outside the head (its hair, swept, has nothing inside); a
//! selected tuft whose stroke enters the head is marked and named the same way.

#include "modeler_support.h"

#include "outside_warning.h"
#include "tools.h"

#include "tuft/hairstyle.h"
#include "tuft/inside.h"
#include "tuft/keep_outside.h"
#include "tuft/vtk/render.h"

#include <QAction>
#include <QTest>

#include <vtkImageData.h>

#include <cmath>
#include <cstdlib>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

namespace {

// Pixels of a captured picture within 30 of the warning colour in every channel.
int warningPixels(vtkImageData* image) {
  const int* size = image->GetDimensions();
  int count = 0;
  for (int y = 0; y < size[1]; ++y)
    for (int x = 0; x < size[0]; ++x) {
      const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
      bool near = true;
      for (int c = 0; c < 3; ++c)
        near =
            near && std::abs(int(p[c]) - int(std::lround(255 * OutsideWarning::kColor[c]))) <= 30;
      if (near) ++count;
    }
  return count;
}

// The hair of the document inside its head, each tuft's buried root left out (as tuft info).
InsideReport hairInside(const Document& document) {
  const Project& project = document.project();
  InsideOptions options;
  options.rootFraction = 0.0;
  options.tuftRootFractions =
      rootArcFractions(hairGeometry(document.hairstyle().tufts, project.settings),
                       document.head().mesh.center, project.settings.f);
  return measureInside(document.mesh(), *document.head().surface, options);
}

} // namespace

class OutsideTest : public ModelerTest {
  Q_OBJECT

private slots:
  void strokeIntoTheHeadIsMarked();
  void selectedTuftIntoTheHeadIsMarked();
};

// From the forehead, seen from the front, straight down on the plane through the root: the
// face stands out in front of that plane, so the stroke goes through it.
void OutsideTest::strokeIntoTheHeadIsMarked() {
  auto window = makeWindow();
  HairView* view = window->view();
  Document* document = window->document();
  window->action("draw")->trigger();
  const QPoint root = screenPoint(view, scalp(*document, {0.15, -0.6, 0.55}));
  click(view, root);
  QCOMPARE(window->tools()->draftPoints().size(), std::size_t(1));
  // Nothing marked with the root alone (the head's shading has a few pixels of about the
  // warning colour: the marks are counted against them).
  QVERIFY(window->tools()->outsideWarning().entries().empty());
  QVERIFY(!window->statusText().contains("enters the head"));
  view->render();
  const int unmarked = warningPixels(view->capture());

  click(view, root + QPoint(0, 110));
  QCOMPARE(window->tools()->draftPoints().size(), std::size_t(2));
  const std::vector<StrokeEntry>& pieces = window->tools()->outsideWarning().entries();
  QCOMPARE(pieces.size(), std::size_t(1));
  QCOMPARE(pieces.front().segment, std::size_t(0));
  QVERIFY(pieces.front().depth > 0.5);
  QVERIFY2(window->statusText().contains("enters the head between points 1 and 2"),
           qPrintable(window->statusText()));
  view->render();
  vtkSmartPointer<vtkImageData> picture = view->capture();
  // The picture, to look at: <build>/Testing/Temporary/modeler-outside-warning.png.
  tuft::vtk::writePng(picture, TUFT_TEST_OUTPUT_DIR "/modeler-outside-warning.png");
  const int marked = warningPixels(picture);
  QVERIFY2(marked > unmarked + 100, qPrintable(QString("%1 %2").arg(marked).arg(unmarked)));

  // The tuft made of it keeps the stroke as drawn and its hair outside the head.
  QTest::keyClick(view, Qt::Key_Return);
  QCOMPARE(document->project().tufts.size(), std::size_t(1));
  const Tuft& tuft = document->project().tufts.front();
  QVERIFY(tuft.keepOutside.has_value());
  QCOMPARE(*tuft.keepOutside, kDefaultOutsideMargin);
  QCOMPARE(tuft.points.size(), std::size_t(2));
  QVERIFY2(window->statusText().contains("enters the head") &&
               window->statusText().contains("Keep outside"),
           qPrintable(window->statusText()));
  QCOMPARE(hairInside(*document).inside, std::size_t(0));
  // Without the option the same stroke's hair is in the face.
  Project plain = document->project();
  plain.tufts.front().keepOutside.reset();
  document->change("plain", plain);
  QVERIFY(hairInside(*document).inside > 0);

  // A stroke up and away from the head: nothing marked, nothing said.
  window->action("draw")->trigger();
  const QPoint top = screenPoint(view, scalp(*document, {0.2, -0.2, 1.0}));
  click(view, top);
  click(view, top + QPoint(30, -60));
  QCOMPARE(window->tools()->draftPoints().size(), std::size_t(2));
  QVERIFY(window->tools()->outsideWarning().entries().empty());
  QVERIFY2(!window->statusText().contains("enters the head"), qPrintable(window->statusText()));
  view->render();
  QVERIFY(warningPixels(view->capture()) < marked - 100);
}

// A tuft selected: its stroke, as drawn, marked where it enters the head, and the status bar
// says whether it is kept outside.
void OutsideTest::selectedTuftIntoTheHeadIsMarked() {
  auto window = makeWindow();
  HairView* view = window->view();
  Document* document = window->document();
  const std::int32_t into = drawTuft(*window, {0.15, -0.6, 0.55}, {{0, 110}});
  const std::int32_t clear = drawTuft(*window, {0.2, -0.2, 1.0}, {{30, -60}});
  QVERIFY(into != 0 && clear != 0);
  window->action("select")->trigger();

  window->tools()->select({Selection::Kind::Tuft, clear});
  QVERIFY(window->tools()->outsideWarning().entries().empty());
  QVERIFY(window->tools()->selectionWarning().isEmpty());
  view->render();
  const int unmarked = warningPixels(view->capture());

  window->tools()->select({Selection::Kind::Tuft, into});
  QCOMPARE(window->tools()->outsideWarning().entries().size(), std::size_t(1));
  QVERIFY2(window->tools()->selectionWarning().contains("between points 1 and 2") &&
               window->tools()->selectionWarning().contains("Keep outside"),
           qPrintable(window->tools()->selectionWarning()));
  view->render();
  const int marked = warningPixels(view->capture());
  QVERIFY2(marked > unmarked + 100, qPrintable(QString("%1 %2").arg(marked).arg(unmarked)));

  // Clicked in the view, the status bar says it. The tuft's swept tip is outside the head, in
  // front of the face: a click on its last ring.
  const HairMesh* mesh = document->tuftMesh(into);
  QVERIFY(mesh && mesh->vertexCount() > 20);
  const Vec3 nearTip(mesh->positions[mesh->vertexCount() - 20]);
  window->tools()->select({});
  click(view, screenPoint(view, nearTip));
  QCOMPARE(window->tools()->selection().id, into);
  QVERIFY2(window->statusText().contains("enters the head"), qPrintable(window->statusText()));

  // Without the option, the words say that its hair is inside the head.
  Project plain = document->project();
  for (Tuft& t : plain.tufts)
    if (t.id == into) t.keepOutside.reset();
  document->change("plain", plain);
  window->tools()->refresh();
  QVERIFY2(window->tools()->selectionWarning().contains("inside the head there"),
           qPrintable(window->tools()->selectionWarning()));
}

std::unique_ptr<QObject> tuft::modeler::testing::makeOutsideTest() {
  return std::make_unique<OutsideTest>();
}

#include "test_modeler_outside.moc"
