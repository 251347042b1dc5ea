//! Modeler QTests: fills that go where the user means. The fill panel's Direction, chosen
//! through the panel (each choice one undo step, undone and redone exactly); the 3D view's
//! preview of the span while Start, End and Direction are chosen (the arc and the ghost roots
//! exactly as tuft/fill_span.h finds them, the face crossing of eq. 8 in the warning colour
//! and in words); no fill once around the head made by a Start or End picked on the way to
//! other ends; new fills following the scalp; a refusal in the panel's words.

#include "modeler_support.h"

#include "fillpreview.h"
#include "tools.h"

#include "tuft/fill.h"
#include "tuft/fill_span.h"

#include <QAbstractItemView>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTest>
#include <QUndoStack>

#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The direction from H of azimuth and elevation in degrees.
Vec3 towards(double azimuthDeg, double elevationDeg) {
  const double t = azimuthDeg * kDeg, p = elevationDeg * kDeg;
  return {std::cos(p) * std::cos(t), std::cos(p) * std::sin(t), std::sin(p)};
}

// Picks the item with `data` as a user does with the keyboard: opens the list, moves to the
// item, presses Enter (the combo box reports it as activated, as it does a click).
bool pick(QComboBox* box, int data) {
  const int index = box->findData(data);
  if (index < 0) return false;
  box->showPopup();
  QAbstractItemView* list = box->view();
  if (!QTest::qWaitForWindowExposed(list->window())) return false;
  list->setCurrentIndex(list->model()->index(index, box->modelColumn(), list->rootIndex()));
  QTest::keyClick(list, Qt::Key_Return);
  QApplication::processEvents();
  return box->currentIndex() == index && !list->window()->isVisible();
}

// The points of a polydata.
std::vector<Vec3> pointsOf(vtkPolyData* data) {
  std::vector<Vec3> out;
  if (!data->GetPoints()) return out;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
    double p[3];
    data->GetPoint(i, p);
    out.emplace_back(p[0], p[1], p[2]);
  }
  return out;
}

// `points` as the preview draws them: lifted off the scalp along their rays from H.
std::vector<Vec3> lifted(const std::vector<Vec3>& points, const Document& document) {
  const Vec3 h = document.head().surface->center();
  const double lift = FillPreview::lift(headSize(document));
  std::vector<Vec3> out;
  for (const Vec3& p : points) out.push_back(p + lift / glm::length(p - h) * (p - h));
  return out;
}

// Every value of the fill panel (the fill's other options are not the panel's).
bool sameChoices(const Fill& a, const Fill& b) {
  return a.id == b.id && a.name == b.name && a.start == b.start && a.end == b.end && a.mW == b.mW &&
         a.mU == b.mU && a.mD == b.mD && a.random == b.random && a.seed == b.seed &&
         a.resample == b.resample && a.followScalp == b.followScalp && a.direction == b.direction;
}

bool near(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(glm::length(a[i] - b[i]) < 1e-9)) return false;
  return true;
}

} // namespace

class FillDirectionTest : public ModelerTest {
  Q_OBJECT

  //! Two side locks above the ears, at azimuths -20 and -160 degrees (the face side of eq. 8
  //! is -150..-30): the paper's counter-clockwise fill between them goes round the back; the
  //! clockwise one (and the shorter way, 140 degrees) across the face.
  std::pair<std::int32_t, std::int32_t> drawSideLocks(MainWindow& window) {
    return {drawTuft(window, towards(-20, 15), {{22, 15}, {38, 80}}),
            drawTuft(window, towards(-160, 15), {{-22, 15}, {-38, 80}})};
  }

private slots:
  void directionChosenWithAPreview();
  void directionChangeIsOneUndoStep();
  void noFullCircleOnTheWayToOtherEnds();
  void newFillsFollowTheScalp();
  void refusalNamesThePanelsControls();
};
void FillDirectionTest::directionChosenWithAPreview() {
  auto window = makeWindow();
  Document* document = window->document();
  const auto [a, b] = drawSideLocks(*window);
  QVERIFY(a != 0 && b != 0);
  window->tools()->select({});
  FillPanel* panel = window->fillPanel();
  FillPreview* preview = window->fillPreview();
  QVERIFY(!preview->shown()); // nothing is being chosen yet

  // Start and End chosen: the span the paper's rule gives, round the back, no warning.
  QVERIFY(pick(panel->startBox(), a));
  QVERIFY(preview->shown());
  QVERIFY(pick(panel->endBox(), b));
  const Project& project = document->project();
  Fill expected;
  expected.start = a;
  expected.end = b;
  expected.followScalp = true; // the modeler's default for new fills
  expected.id = 1;
  FillSpanPreview span = previewFillSpan(expected, *project.findTuft(a), *project.findTuft(b),
                                         *document->head().surface, project.settings);
  QVERIFY(span.span.alpha > 0);
  QVERIFY(!span.face.any());
  QVERIFY(!span.roots.empty());
  QVERIFY(near(pointsOf(preview->arc()), lifted(span.arc, *document)));
  QVERIFY(near(pointsOf(preview->roots()), lifted(span.roots, *document)));
  QCOMPARE(preview->arc()->GetNumberOfLines(), vtkIdType(1));
  QVERIFY(!preview->warning());
  QVERIFY(!panel->noteLabel()->isHidden());
  QCOMPARE(panel->noteLabel()->text(),
           QString("The fill makes %1 tufts around the head (%2 in all).")
               .arg(span.span.count)
               .arg(span.roots.size()));
  QVERIFY(document->project().fills.empty()); // choosing makes nothing

  // Clockwise: across the face, flagged in the view and in the panel before anything is made.
  QVERIFY(pick(panel->directionBox(), static_cast<int>(FillDirection::Clockwise)));
  expected.direction = FillDirection::Clockwise;
  span = previewFillSpan(expected, *project.findTuft(a), *project.findTuft(b),
                         *document->head().surface, project.settings);
  QVERIFY(span.span.alpha < 0);
  QVERIFY(span.face.acrossFace);
  QVERIFY(near(pointsOf(preview->arc()), lifted(span.arc, *document)));
  QVERIFY(near(pointsOf(preview->roots()), lifted(span.roots, *document)));
  QVERIFY(preview->warning());
  QCOMPARE(preview->warningText(), QString("Warning: this fill runs across the face"));
  QVERIFY2(panel->noteLabel()->text().contains("runs across the face"),
           qPrintable(panel->noteLabel()->text()));
  QVERIFY(document->project().fills.empty());

  // The shorter way is the clockwise one here (140 degrees against 220).
  QVERIFY(pick(panel->directionBox(), static_cast<int>(FillDirection::Shorter)));
  QVERIFY(preview->warning());
  QVERIFY(near(pointsOf(preview->arc()), lifted(span.arc, *document)));

  // Made with the choices exactly; the preview goes with the choice.
  QVERIFY(pick(panel->directionBox(), static_cast<int>(FillDirection::Clockwise)));
  QTest::mouseClick(panel->createButton(), Qt::LeftButton);
  QCOMPARE(document->project().fills.size(), std::size_t(1));
  expected.name = "Fill 1";
  QVERIFY(sameChoices(document->project().fills.front(), expected));
  QVERIFY(!preview->shown());
  QVERIFY(panel->noteLabel()->isHidden());
  // The fill's tufts around the head are where the preview's ghost roots were.
  const std::vector<std::int32_t> made = document->generatedTufts(1);
  QCOMPARE(made.size(), span.roots.size());
  for (std::size_t i = 0; i < made.size(); ++i)
    QCOMPARE(document->findTuft(made[i])->points.front(), span.roots[i]);
}

void FillDirectionTest::directionChangeIsOneUndoStep() {
  auto window = makeWindow();
  Document* document = window->document();
  const auto [a, b] = drawSideLocks(*window);
  QVERIFY(a != 0 && b != 0);
  FillPanel* panel = window->fillPanel();
  chooseFillEnds(*panel, a, b);
  QTest::mouseClick(panel->createButton(), Qt::LeftButton);
  QCOMPARE(document->project().fills.size(), std::size_t(1));
  const Project ccw = document->project();
  const int aroundCcw = document->hairstyle().fills.front().around;
  QUndoStack* undo = document->undoStack();
  const int steps = undo->count();

  // The selected fill is edited live: one choice, one undo step, the fill regenerated.
  QVERIFY(pick(panel->directionBox(), static_cast<int>(FillDirection::Clockwise)));
  QCOMPARE(undo->count(), steps + 1);
  Project cw = ccw;
  cw.fills.front().direction = FillDirection::Clockwise;
  QVERIFY(document->project() == cw);
  QVERIFY(hairIsFresh(*document));
  // 140 degrees instead of 220: fewer tufts around the head.
  QVERIFY(document->hairstyle().fills.front().around < aroundCcw);
  QVERIFY(window->fillPreview()->warning()); // across the face, and said so

  undo->undo();
  QVERIFY(document->project() == ccw);
  QCOMPARE(panel->directionBox()->currentData().toInt(),
           static_cast<int>(FillDirection::CounterClockwise));
  QVERIFY(hairIsFresh(*document));
  undo->redo();
  QVERIFY(document->project() == cw);
  QCOMPARE(panel->directionBox()->currentData().toInt(),
           static_cast<int>(FillDirection::Clockwise));
  QCOMPARE(undo->count(), steps + 1);
}

void FillDirectionTest::noFullCircleOnTheWayToOtherEnds() {
  auto window = makeWindow();
  Document* document = window->document();
  const auto [a, b] = drawSideLocks(*window);
  const std::int32_t c = drawTuft(*window, towards(-90, 60), {{0, -30}, {0, -70}});
  QVERIFY(a != 0 && b != 0 && c != 0);
  FillPanel* panel = window->fillPanel();
  chooseFillEnds(*panel, a, b);
  QTest::mouseClick(panel->createButton(), Qt::LeftButton);
  QCOMPARE(document->project().fills.size(), std::size_t(1));
  const Project before = document->project();
  QUndoStack* undo = document->undoStack();
  const int steps = undo->count();

  // From a-b to b-c, Start first: b-b on the way is not made, and offered to be made.
  QVERIFY(pick(panel->startBox(), b));
  QVERIFY(document->project() == before);
  QCOMPARE(undo->count(), steps);
  QVERIFY(!panel->fullCircleButton()->isHidden());
  QVERIFY2(panel->noteLabel()->text().contains("Go once around"),
           qPrintable(panel->noteLabel()->text()));
  QVERIFY(window->fillPreview()->shown()); // the circle it would be, previewed
  QVERIFY(pick(panel->endBox(), c));
  Project expected = before;
  expected.fills.front().start = b;
  expected.fills.front().end = c;
  QVERIFY(document->project() == expected);
  QCOMPARE(undo->count(), steps + 1); // one step from a-b to b-c
  QVERIFY(panel->fullCircleButton()->isHidden());
  undo->undo();
  QVERIFY(document->project() == before);

  // Once around on purpose: the same tuft twice, then Go once around.
  undo->redo();
  QVERIFY(pick(panel->endBox(), b));
  QVERIFY(document->project() == expected);
  QTest::mouseClick(panel->fullCircleButton(), Qt::LeftButton);
  Project circle = expected;
  circle.fills.front().end = b;
  QVERIFY(document->project() == circle);
  QCOMPARE(undo->count(), steps + 2);
  QVERIFY(panel->fullCircleButton()->isHidden());
  QVERIFY(hairIsFresh(*document));
}

void FillDirectionTest::newFillsFollowTheScalp() {
  // Crown and neck tufts from two side locks, m_U = m_D = 40, through the panel.
  auto window = makeWindow();
  Document* document = window->document();
  const auto [a, b] = drawSideLocks(*window);
  QVERIFY(a != 0 && b != 0);
  FillPanel* panel = window->fillPanel();
  QVERIFY(panel->followScalpBox()->isChecked());
  chooseFillEnds(*panel, a, b);
  panel->mUControl()->spinBox()->setValue(40);
  panel->mDControl()->spinBox()->setValue(40);
  QTest::mouseClick(panel->createButton(), Qt::LeftButton);
  QCOMPARE(document->project().fills.size(), std::size_t(1));
  const Fill fill = document->project().fills.front();
  QVERIFY(fill.followScalp);
  QCOMPARE(fill.mU, 40);
  QCOMPARE(fill.mD, 40);

  // No control point of a crown or neck tuft is under the scalp (along its ray from H),
  // where the paper's rigid rotation puts some on this head.
  const HeadSurface& head = *document->head().surface;
  const Vec3 h = head.center();
  // How far each control point of the crown and neck tufts is above the scalp, along its
  // ray from H (negative: inside the head).
  const auto heights = [&](const FillResult& result) {
    std::vector<double> out;
    for (const std::vector<Tuft>* kind : {&result.crown, &result.neck})
      for (const Tuft& t : *kind)
        for (const Vec3& p : t.points)
          if (const auto scalpHit = head.scalpPoint(p - h))
            out.push_back(glm::length(p - h) - glm::length(scalpHit->point - h));
    return out;
  };
  const Project& project = document->project();
  const FillResult following =
      generateFill(fill, *project.findTuft(a), *project.findTuft(b), head, project.settings);
  Fill rigid = fill;
  rigid.followScalp = false;
  const FillResult standing =
      generateFill(rigid, *project.findTuft(a), *project.findTuft(b), head, project.settings);
  QVERIFY(following.crown.size() + following.neck.size() >= 10);
  const std::vector<double> along = heights(following), off = heights(standing);
  const double highest = *std::max_element(along.begin(), along.end());
  const double spike = *std::max_element(off.begin(), off.end());
  qInfo("crown and neck points %zu, following: %.3f..%.3f, rigid: %.3f..%.3f", along.size(),
        *std::min_element(along.begin(), along.end()), highest,
        *std::min_element(off.begin(), off.end()), spike);
  QVERIFY(*std::min_element(along.begin(), along.end()) > -1e-9); // none inside the head
  QVERIFY(highest < spike);
  QVERIFY(*std::min_element(off.begin(), off.end()) < 0); // rigid: some inside the head
  // The hair shown is the generator's with followScalp, crown and neck tufts included.
  std::size_t shown = 0;
  for (const Tuft& t : document->hairstyle().tufts)
    for (const std::vector<Tuft>* kind : {&following.crown, &following.neck})
      for (const Tuft& c : *kind)
        if (t.name == c.name && t.points == c.points) ++shown;
  QCOMPARE(shown, following.crown.size() + following.neck.size());
  QVERIFY(hairIsFresh(*document));
}

void FillDirectionTest::refusalNamesThePanelsControls() {
  auto window = makeWindow();
  Document* document = window->document();
  const std::int32_t a = drawTuft(*window, towards(-20, 15), {{22, 15}, {38, 80}});
  const std::int32_t b = drawTuft(*window, towards(-160, 15), {{-22, 15}});
  QVERIFY(a != 0 && b != 0);
  window->tools()->select({});
  FillPanel* panel = window->fillPanel();
  QVERIFY(pick(panel->startBox(), a));
  QVERIFY(pick(panel->endBox(), b));
  const QString expected = QString("Start tuft (tuft %1) has 3 control points, End tuft (tuft "
                                   "%2) has 2; give them the same number or tick Resample to "
                                   "one point count")
                               .arg(a)
                               .arg(b);
  // Said while choosing, with the span still shown...
  QCOMPARE(panel->noteLabel()->text(), expected);
  QVERIFY(window->fillPreview()->shown());
  QCOMPARE(window->fillPreview()->roots()->GetNumberOfPoints(), vtkIdType(0));
  // ...and when New fill is pressed anyway.
  QTest::mouseClick(panel->createButton(), Qt::LeftButton);
  QVERIFY(document->project().fills.empty());
  QCOMPARE(window->lastError(), expected);
  // The CLI and the file format keep their own words.
  QCOMPARE(panelFillMessage("fills[0]: T_A (tuft 1) has 3 control points, T_B (tuft 2) has 2; "
                            "give them the same number or set resample"),
           QString("Start tuft (tuft 1) has 3 control points, End tuft (tuft 2) has 2; give "
                   "them the same number or tick Resample to one point count"));
  QCOMPARE(panelFillMessage("the fill would make 24030 tufts (1500 around, 13518 towards the "
                            "crown, 9012 towards the neck), more than the limit of 20000 per "
                            "fill; lower mW, mU or mD"),
           QString("the fill would make 24030 tufts (1500 around, 13518 towards the crown, 9012 "
                   "towards the neck), more than the limit of 20000 per fill; lower m_W, m_U "
                   "or m_D"));
}

std::unique_ptr<QObject> tuft::modeler::testing::makeFillDirectionTest() {
  return std::make_unique<FillDirectionTest>();
}

#include "test_modeler_fill_direction.moc"
