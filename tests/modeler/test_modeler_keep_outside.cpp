//! Modeler QTests: keeping hair outside the head. The draw tool's live preview of a stroke
//! down the face (kept outside the head, as the tuft made of it will be) is made and shown, and
//! a preview that cannot be made leaves the last one shown and says why in the status bar
//! instead of ending the modeler. The Tuft and Fill panels' "Keep outside the head" and its
//! margin edit the selected tuft or fill, each change one undo step. Random clicks and moves of
//! the draw tool, on the head and beside it, never make a preview with a position that is not
//! finite.

#include "modeler_support.h"

#include "tools.h"

#include "tuft/error.h"
#include "tuft/keep_outside.h"

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <random>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

namespace {

// The scalp direction from H at an azimuth (degrees, 0 facing the front view's camera, -y)
// and an elevation (degrees above the horizontal plane through H).
Vec3 direction(double azimuth, double elevation) {
  const double a = azimuth * M_PI / 180.0, e = elevation * M_PI / 180.0;
  return {std::sin(a) * std::cos(e), -std::cos(a) * std::cos(e), std::sin(e)};
}

bool allFinite(const HairMesh& mesh) {
  for (const glm::vec3& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  return true;
}

} // namespace

class KeepOutsideTest : public ModelerTest {
  Q_OBJECT

private slots:
  void previewDownTheFaceIsFinite();
  void failedPreviewKeepsTheLastOne();
  void tuftPanelSwitchesKeepOutside();
  void fillPanelSwitchesKeepOutside();
  void previewOfRandomClicksIsFinite();
};

// A stroke straight down the face from the brow, its points 30 and 70 pixels below the root,
// every mouse position on the way previewed: each preview is made (kept outside the head) and
// finite, and so is the tuft made of it. (A failing preview there was seen to end the modeler
// with "hair mesh: position 625 is not finite", thrown by the view's conversion.)
void KeepOutsideTest::previewDownTheFaceIsFinite() {
  auto window = makeWindow();
  HairView* view = window->view();
  Document* document = window->document();
  window->action("draw")->trigger();
  const QPoint root = screenPoint(view, scalp(*document, direction(-20, 15)));
  click(view, root);
  QCOMPARE(window->tools()->draftPoints().size(), std::size_t(1));
  // Every mouse position on the way down, as the X server reports them.
  for (int y = 1; y <= 70; ++y) {
    send(view, QEvent::MouseMove, root + QPoint(0, y), Qt::NoButton, Qt::NoButton);
    QVERIFY2(window->tools()->previewError().isEmpty(),
             qPrintable(QString("%1 px: %2").arg(y).arg(window->tools()->previewError())));
    QVERIFY(allFinite(window->tools()->draftPreview()));
    if (y == 30) click(view, root + QPoint(0, 30));
  }
  click(view, root + QPoint(0, 70));
  QCOMPARE(window->tools()->draftPoints().size(), std::size_t(3));
  QVERIFY(window->tools()->draftPreview().triangleCount() > 0);
  QVERIFY(allFinite(window->tools()->draftPreview()));
  QTest::keyClick(view, Qt::Key_Return);
  QCOMPARE(document->project().tufts.size(), std::size_t(1));
  QVERIFY(document->mesh().triangleCount() > 0);
  QVERIFY(allFinite(document->mesh()));
}

// A preview that throws (here made to by the tools' check) keeps the last preview shown and
// says why in the status bar; the next one that can be made replaces it.
void KeepOutsideTest::failedPreviewKeepsTheLastOne() {
  auto window = makeWindow();
  HairView* view = window->view();
  Document* document = window->document();
  window->action("draw")->trigger();
  const QPoint root = screenPoint(view, scalp(*document, {0.2, -0.2, 1.0}));
  click(view, root);
  send(view, QEvent::MouseMove, root + QPoint(30, -40), Qt::NoButton, Qt::NoButton);
  const HairMesh good = window->tools()->draftPreview();
  QVERIFY(good.triangleCount() > 0);
  QVERIFY(window->tools()->previewError().isEmpty());

  window->tools()->setPreviewCheck(
      [](const HairMesh&) { throw InvalidInput("hair mesh: position 625 is not finite"); });
  send(view, QEvent::MouseMove, root + QPoint(30, -60), Qt::NoButton, Qt::NoButton);
  QCOMPARE(window->tools()->previewError(), QString("hair mesh: position 625 is not finite"));
  QVERIFY2(window->statusText().contains("hair mesh: position 625 is not finite"),
           qPrintable(window->statusText()));
  QCOMPARE(window->tools()->draftPreview().positions, good.positions);
  QCOMPARE(window->tools()->draftPoints().size(), std::size_t(1));
  // A click there still adds the point; the preview stays the last good one.
  click(view, root + QPoint(30, -60));
  QCOMPARE(window->tools()->draftPoints().size(), std::size_t(2));
  QCOMPARE(window->tools()->draftPreview().positions, good.positions);

  window->tools()->setPreviewCheck({});
  send(view, QEvent::MouseMove, root + QPoint(40, -80), Qt::NoButton, Qt::NoButton);
  QVERIFY(window->tools()->previewError().isEmpty());
  QVERIFY(window->tools()->draftPreview().triangleCount() > 0);
  QVERIFY(window->tools()->draftPreview().positions != good.positions);
  QTest::keyClick(view, Qt::Key_Return);
  QCOMPARE(document->project().tufts.size(), std::size_t(1));
}

// Unticked, the selected tuft has no keepOutside; undo gives back the 0.2 it was drawn with; the
// margin box sets the margin, one undo step.
void KeepOutsideTest::tuftPanelSwitchesKeepOutside() {
  auto window = makeWindow();
  Document* document = window->document();
  const std::int32_t id = drawTuft(*window, {0.2, -0.2, 1.0}, {{30, -60}});
  QVERIFY(id != 0);
  window->action("select")->trigger();
  window->tools()->select({Selection::Kind::Tuft, id});
  TuftPanel* panel = window->tuftPanel();
  QVERIFY(panel->keepOutsideBox()->isEnabled());
  QVERIFY(panel->keepOutsideBox()->isChecked());
  QCOMPARE(panel->outsideMarginBox()->value(), kDefaultOutsideMargin);
  QUndoStack* undo = document->undoStack();
  const int steps = undo->count();

  panel->keepOutsideBox()->click();
  QVERIFY(!document->project().findTuft(id)->keepOutside.has_value());
  QCOMPARE(undo->count(), steps + 1);
  QVERIFY(!panel->outsideMarginBox()->isEnabled());
  undo->undo();
  QCOMPARE(document->project().findTuft(id)->keepOutside, std::optional<double>(0.2));
  QVERIFY(panel->keepOutsideBox()->isChecked());

  panel->outsideMarginBox()->setValue(0.5);
  QCOMPARE(document->project().findTuft(id)->keepOutside, std::optional<double>(0.5));
  QCOMPARE(undo->count(), steps + 1);
  undo->undo();
  QCOMPARE(document->project().findTuft(id)->keepOutside, std::optional<double>(0.2));
  QCOMPARE(panel->outsideMarginBox()->value(), 0.2);
}

// The same for a fill: its own keepOutside, which its generated tufts take.
void KeepOutsideTest::fillPanelSwitchesKeepOutside() {
  auto window = makeWindow();
  Document* document = window->document();
  const auto [a, b] = drawTwoBackTufts(*window);
  QVERIFY(a != 0 && b != 0);
  FillPanel* panel = window->fillPanel();
  // Without a fill the boxes show what New fill gives, and cannot be changed.
  QVERIFY(panel->keepOutsideBox()->isChecked());
  QVERIFY(!panel->keepOutsideBox()->isEnabled());
  Fill values;
  values.start = a;
  values.end = b;
  QVERIFY2(window->createFill(values), qPrintable(window->lastError()));
  const std::int32_t fillId = document->project().fills.front().id;
  QCOMPARE(document->project().fills.front().keepOutside, std::optional<double>(0.2));
  window->action("select")->trigger();
  window->tools()->select({Selection::Kind::Fill, fillId});
  QVERIFY(panel->keepOutsideBox()->isEnabled());
  QVERIFY(panel->keepOutsideBox()->isChecked());
  QUndoStack* undo = document->undoStack();
  const int steps = undo->count();

  panel->keepOutsideBox()->click();
  QVERIFY(!document->project().findFill(fillId)->keepOutside.has_value());
  QCOMPARE(undo->count(), steps + 1);
  const std::vector<std::int32_t> generated = document->generatedTufts(fillId);
  QVERIFY(!generated.empty());
  QVERIFY(!document->findTuft(generated.front())->keepOutside.has_value());
  undo->undo();
  QCOMPARE(document->project().findFill(fillId)->keepOutside, std::optional<double>(0.2));
  QVERIFY(panel->keepOutsideBox()->isChecked());

  panel->outsideMarginBox()->setValue(0.5);
  QCOMPARE(document->project().findFill(fillId)->keepOutside, std::optional<double>(0.5));
  QCOMPARE(undo->count(), steps + 1);
  QCOMPARE(document->findTuft(document->generatedTufts(fillId).front())->keepOutside,
           std::optional<double>(0.5));
  undo->undo();
  QCOMPARE(document->project().findFill(fillId)->keepOutside, std::optional<double>(0.2));
}

// Strokes of random clicks anywhere in the view (on the head, beside it, on one spot twice),
// every mouse move and click between them previewed, a fixed seed: no preview, and no tuft
// made of one, has a position that is not finite, and the modeler stays up.
void KeepOutsideTest::previewOfRandomClicksIsFinite() {
  auto window = makeWindow();
  HairView* view = window->view();
  Document* document = window->document();
  window->action("draw")->trigger();
  std::mt19937 random(20261225u);
  std::uniform_int_distribution<int> xs(0, view->width() - 1), ys(0, view->height() - 1);
  std::uniform_int_distribution<int> clicks(1, 6), small(-3, 3);
  int previews = 0, made = 0;
  for (int stroke = 0; stroke < 24; ++stroke) {
    QPoint at(xs(random), ys(random));
    const int n = clicks(random);
    for (int i = 0; i < n; ++i) {
      // Far or near: a new random place, or a pixel or two from the last (a double click).
      const QPoint next =
          (i % 3 == 2) ? at + QPoint(small(random), small(random)) : QPoint(xs(random), ys(random));
      for (int step = 1; step <= 4; ++step) {
        send(view, QEvent::MouseMove, at + (next - at) * step / 4, Qt::NoButton, Qt::NoButton);
        QVERIFY2(allFinite(window->tools()->draftPreview()),
                 qPrintable(QString("stroke %1, point %2, step %3").arg(stroke).arg(i).arg(step)));
        if (window->tools()->draftPreview().triangleCount() > 0) ++previews;
      }
      at = next;
      click(view, at);
      QVERIFY2(allFinite(window->tools()->draftPreview()),
               qPrintable(QString("stroke %1, click %2").arg(stroke).arg(i)));
    }
    if (stroke % 2 == 0 && window->tools()->draftPoints().size() >= 2) {
      QTest::keyClick(view, Qt::Key_Return);
      ++made;
      QVERIFY2(allFinite(document->mesh()), qPrintable(QString("stroke %1 made").arg(stroke)));
    }
    window->tools()->cancelDrawing();
    QVERIFY(window->tools()->draftPoints().empty());
  }
  // The strokes were seen: most moves previewed something, and some tufts were made.
  QVERIFY2(previews > 100, qPrintable(QString::number(previews)));
  QVERIFY2(made > 3, qPrintable(QString::number(made)));
  QVERIFY(allFinite(document->mesh()));
}

std::unique_ptr<QObject> tuft::modeler::testing::makeKeepOutsideTest() {
  return std::make_unique<KeepOutsideTest>();
}

#include "test_modeler_keep_outside.moc"
