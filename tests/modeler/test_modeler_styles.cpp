//! Modeler QTests: styles, pictures and speed.
//! The tuft style's fields through the panel and their undo steps, a style edit that
//! regenerates a fill, the toon shading and the scripted session's picture against its
//! baseline, and the time of one edit among a thousand tufts or of a large fill's start tuft.

#include "modeler_support.h"
#include "thousand_tufts.h"

#include "tools.h"

#include "tuft/fill.h"
#include "tuft/vtk/render.h"
#include "tuft/vtk/writers.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>

#include <vtkImageData.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

namespace {

// The view's size in the screenshot test: fixed, so that the picture does not depend on
// the fonts that size the docks.
constexpr int kShotSize = 480;

} // namespace

class StylesTest : public ModelerTest {
  Q_OBJECT

private slots:
  void styleFieldsThroughPanel();
  void styleSpinBoxDragIsOneUndoStep();
  void styleEditRegeneratesFill();
  void toonShadingChangesPicture();
  void sessionMatchesBaseline();
  void editOneTuftOfThousand();
  void editStartOfLargeFill();
};

void StylesTest::styleFieldsThroughPanel() {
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

void StylesTest::styleSpinBoxDragIsOneUndoStep() {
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

void StylesTest::styleEditRegeneratesFill() {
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

void StylesTest::toonShadingChangesPicture() {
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

void StylesTest::sessionMatchesBaseline() {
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

void StylesTest::editOneTuftOfThousand() {
  auto window = makeWindow();
  Document* document = window->document();
  // 1000 user tufts on a grid of directions over the upper head.
  const Project project =
      tuft::test::withThousandTufts(document->project(), *document->head().surface);
  QCOMPARE(project.tufts.size(), std::size_t(1000));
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

void StylesTest::editStartOfLargeFill() {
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

std::unique_ptr<QObject> tuft::modeler::testing::makeStylesTest() {
  return std::make_unique<StylesTest>();
}

#include "test_modeler_styles.moc"
