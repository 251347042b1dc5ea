//! Modeler QTests: the Swing preview (swing.h, mainwindow_swing.cpp). Turned on, the head rocks
//! and the hair moves on its spring bones; turned off, the view shows the rest hair exactly
//! as before (the same points, the same picture) and the project is as it was, unmodified. A
//! spring parameter edit is one undo step, shows at once without restarting the motion and
//! changes it. A project without rig settings or without tufts swings with the defaults.

#include "modeler_support.h"

#include "swing.h"
#include "swing_panel.h"
#include "tools.h"
#include "tufttree.h"

#include "tuft/project.h"
#include "tuft/rig.h"
#include "tuft/spring.h"
#include "tuft/vtk/scene.h"
#include "tuft/vtk/scene_export.h"
#include "tuft/vtk/scene_rig.h"
#include "tuft/vtk/writers.h"

#include "files.h"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QScrollArea>
#include <QTest>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

namespace {

std::vector<float> pointsOf(vtkPolyData* data) {
  std::vector<float> values;
  const vtkIdType n = data->GetNumberOfPoints();
  values.reserve(static_cast<std::size_t>(n) * 3);
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    data->GetPoint(i, p);
    values.insert(values.end(),
                  {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
  }
  return values;
}

// The largest distance between corresponding points.
double largestMove(const std::vector<float>& a, const std::vector<float>& b) {
  double most = 0;
  for (std::size_t i = 0; i + 2 < std::min(a.size(), b.size()); i += 3)
    most =
        std::max<double>(most, std::hypot(a[i] - b[i], a[i + 1] - b[i + 1], a[i + 2] - b[i + 2]));
  return most;
}

bool samePicture(vtkImageData* a, vtkImageData* b) {
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  return pa && pb && pa->GetDataSize() == pb->GetDataSize() &&
         std::memcmp(pa->GetPointer(0), pb->GetPointer(0),
                     static_cast<std::size_t>(pa->GetDataSize())) == 0;
}

// What `tuft export PROJECT OUTPUT [--spring-bones]` writes (app/cli/commands.cpp, runExport,
// without --with-head), through the same core calls: the scene loaded and swept with the
// project's settings, the rig of a project whose settings have one (or with springBones), the
// tuft names. Returns the files written.
std::vector<std::string> exportAsTheCliDoes(const std::string& project, const std::string& output,
                                            bool springBones) {
  tuft::vtk::Scene scene = tuft::vtk::loadSceneUnswept(project);
  tuft::vtk::sweepScene(scene, scene.project.settings.sweep);
  tuft::vtk::HairFileOptions file;
  file.projectName = scene.project.name;
  const bool rig = springBones || (tuft::vtk::sceneFormatFor(output).has_value() &&
                                   scene.project.settings.rig.has_value());
  tuft::vtk::SceneRig sceneRig;
  if (rig) {
    sceneRig = tuft::vtk::buildSceneRig(scene, springBones);
    file.rig = &sceneRig;
  }
  std::map<std::int32_t, std::string> names;
  for (const Tuft& tuft : scene.hairstyle.tufts) names[tuft.id] = tuft.name;
  for (const TuftRange& range : scene.mesh.tufts) file.tuftNames.push_back(names[range.tuftId]);
  return tuft::vtk::writeHair(scene.mesh, output, file);
}

// A binary FBX with its creation time blanked: Assimp's writer stamps the time of the export
// (the Year..Millisecond integers of CreationTimeStamp and the CreationTime string), so two
// exports a second apart differ there and nowhere else.
std::string withoutFbxCreationTime(std::string bytes) {
  for (const char* field : {"Year", "Month", "Day", "Hour", "Minute", "Second", "Millisecond"}) {
    const std::string key = std::string(field) + "I"; // the name, then an int32 property
    const std::size_t at = bytes.find(key);
    if (at != std::string::npos && at + key.size() + 4 <= bytes.size())
      bytes.replace(at + key.size(), 4, 4, '\0');
  }
  // The node name with its length byte, then a string property: uint32 length, text.
  const std::string time = std::string("\x0c") + "CreationTimeS";
  const std::size_t at = bytes.find(time);
  if (at != std::string::npos && at + time.size() + 4 <= bytes.size()) {
    std::uint32_t length = 0;
    for (int k = 3; k >= 0; --k)
      length = (length << 8) | static_cast<unsigned char>(bytes[at + time.size() + k]);
    const std::size_t text = at + time.size() + 4;
    if (text + length <= bytes.size()) bytes.replace(text, length, length, '0');
  }
  return bytes;
}

// The modeler's Export Hair of `project` (opened in `window`) into `folder`/hair<ext> and the
// CLI's into `folder`/cli/hair<ext>: the same files, byte for byte (a .gltf's buffer too).
// Returns the modeler's main file's bytes ("" when anything differs or failed).
std::string exportBothWays(MainWindow& window, const QDir& folder, const std::string& project,
                           const std::string& extension, bool springBones) {
  folder.mkpath("cli");
  const QString ours = folder.filePath(QString::fromStdString("hair" + extension));
  if (!window.exportHair(ours)) {
    qWarning("export failed: %s", qPrintable(window.lastError()));
    return "";
  }
  const std::string theirs =
      folder.filePath(QString::fromStdString("cli/hair" + extension)).toStdString();
  const std::vector<std::string> written = exportAsTheCliDoes(project, theirs, springBones);
  for (const std::string& file : written) {
    const std::string name = QFileInfo(QString::fromStdString(file)).fileName().toStdString();
    std::string mine =
        tuft::test::readFile(folder.filePath(QString::fromStdString(name)).toStdString());
    std::string cli = tuft::test::readFile(file);
    if (extension == ".fbx") {
      mine = withoutFbxCreationTime(mine);
      cli = withoutFbxCreationTime(cli);
    }
    if (mine.empty() || mine != cli) {
      qWarning("%s differs from tuft export's", name.c_str());
      return "";
    }
  }
  if (written.size() != (extension == ".gltf" ? 2u : 1u)) return "";
  return tuft::test::readFile(ours.toStdString());
}

bool contains(const std::string& bytes, const char* text) {
  return bytes.find(text) != std::string::npos;
}

// Every joint of the simulation, flattened.
std::vector<Vec3> jointsOf(const SwingPreview& swing) {
  std::vector<Vec3> all;
  for (const auto& chain : swing.simulation()->joints())
    all.insert(all.end(), chain.begin(), chain.end());
  return all;
}

double largestJointMove(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double most = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    most = std::max(most, glm::length(a[i] - b[i]));
  return most;
}

} // namespace

class SwingTest : public ModelerTest {
  Q_OBJECT

private slots:
  void swingMovesTheHairAndTheHead();
  void swingOffShowsTheExactRestHair();
  void swingLeavesTheProjectUnchanged();
  void stiffnessEditIsOneUndoStepAndChangesTheMotion();
  void swingOnAnEmptyProjectRocksTheHead();
  void swingWithoutARigUsesTheDefaults();
  void editingIsOffWhileSwinging();
  void exportOfARiggedProjectIsTuftExports();
  void exportWithoutSpringSettingsHasNoSpringBones();
  void exportOfAProjectWithoutRigIsPlain();
};

// The action turns it on; the timer steps it (in real time): after some frames the shown hair
// has moved from rest and so has the head, and the document's own hair has not.
void SwingTest::swingMovesTheHairAndTheHead() {
  auto window = openSampleCopy(temp_, "anime-bob", [this] { return makeWindow(); });
  Document* document = window->document();
  HairView* view = window->view();
  const std::vector<float> rest = pointsOf(document->hairPolyData());
  QVERIFY(!rest.empty());
  window->action("swing")->trigger();
  SwingPreview* swing = window->swing();
  QVERIFY(swing->running());
  QVERIFY(window->action("swing")->isChecked());
  QVERIFY(window->swingDock()->isVisible());
  QVERIFY(view->posed());
  QVERIFY(view->shownHair() == swing->posedPolyData());
  QTRY_VERIFY_WITH_TIMEOUT(swing->steps() >= 20, 10000);
  // A quarter period in, the head has turned by most of the amplitude (20 degrees) about the
  // vertical through H.
  QVERIFY(view->headPose() != glm::dmat4(1.0));
  QCOMPARE(view->headPose(), swing->headPose());
  const double turn = std::atan2(view->headPose()[0][1], view->headPose()[0][0]) * 180 / M_PI;
  QVERIFY2(std::abs(turn) > 1.0, qPrintable(QString("turned %1 degrees").arg(turn)));
  // The hair shown moved by more than a millimetre; the document's did not move at all.
  const double moved = largestMove(rest, pointsOf(view->shownHair()));
  QVERIFY2(moved > 0.1, qPrintable(QString("moved %1 cm").arg(moved)));
  QCOMPARE(pointsOf(document->hairPolyData()), rest);
  QCOMPARE(swing->posedMesh().vertexCount(), document->mesh().vertexCount());
  window->action("swing")->trigger();
  QVERIFY(!swing->running());
}

// Off again, the view shows the document's hair (whose points never moved) and the head at
// rest: the same picture as before Swing, pixel for pixel.
void SwingTest::swingOffShowsTheExactRestHair() {
  auto window = openSampleCopy(temp_, "anime-bob", [this] { return makeWindow(); });
  Document* document = window->document();
  HairView* view = window->view();
  vtkPolyData* hair = document->hairPolyData();
  const std::vector<float> rest = pointsOf(hair);
  vtkSmartPointer<vtkImageData> before = view->capture();
  QVERIFY(window->setSwing(true));
  SwingPreview* swing = window->swing();
  swing->setTimerEnabled(false);
  swing->advance(40);
  view->render();
  QVERIFY(largestMove(rest, pointsOf(view->shownHair())) > 0.1);
  QVERIFY(!samePicture(before, view->capture()));
  QVERIFY(window->setSwing(false));
  QVERIFY(!view->posed());
  QVERIFY(view->shownHair() == hair);
  QCOMPARE(view->headPose(), glm::dmat4(1.0));
  QCOMPARE(pointsOf(view->shownHair()), rest);
  QVERIFY(samePicture(before, view->capture()));
  QVERIFY(!window->action("swing")->isChecked());
}

// The project is the same (==) after Swing on and off, not marked modified, and no undo step
// was pushed: a project without rig or spring settings keeps none (the preview's rig is its own).
void SwingTest::swingLeavesTheProjectUnchanged() {
  auto window = openSampleCopy(temp_, "anime-bob", [this] { return makeWindow(); });
  Document* document = window->document();
  const Project before = document->project();
  QVERIFY(!before.settings.rig.has_value());
  QVERIFY(!before.settings.spring.has_value());
  QVERIFY(!document->isModified());
  const int steps = document->undoStack()->count();
  QVERIFY(window->setSwing(true));
  window->swing()->setTimerEnabled(false);
  window->swing()->advance(30);
  QVERIFY(window->document()->project() == before);
  // The head rock is the preview's own: changing it is no edit either.
  window->swingPanel()->amplitudeBox()->setValue(35);
  QCOMPARE(window->swing()->rock().amplitudeDegrees, 35.0);
  window->swing()->advance(5);
  QVERIFY(window->setSwing(false));
  QVERIFY(document->project() == before);
  QVERIFY(!document->isModified());
  QVERIFY(!window->isWindowModified());
  QCOMPARE(document->undoStack()->count(), steps);
}

// A stiffness change in the Swing panel while it runs: one undo step (the arrow steps of one
// edit merge), shown at once (the same simulation goes on with it, its time not reset), and it
// changes the motion from what the old stiffness makes; undo brings back the project before.
void SwingTest::stiffnessEditIsOneUndoStepAndChangesTheMotion() {
  auto window = openSampleCopy(temp_, "anime-bob", [this] { return makeWindow(); });
  Document* document = window->document();
  QUndoStack* undo = document->undoStack();
  const Project before = document->project();
  SwingPanel* panel = window->swingPanel();
  QCOMPARE(panel->stiffnessBox()->value(), 1.0);

  // The motion with the default stiffness: 30 steps, then 30 more.
  QVERIFY(window->setSwing(true));
  SwingPreview* swing = window->swing();
  swing->setTimerEnabled(false);
  swing->advance(30);
  swing->advance(30);
  const std::vector<Vec3> unchanged = jointsOf(*swing);
  QVERIFY(window->setSwing(false));

  // The same 30 steps, then the stiffness from 1.0 up two arrow steps to 1.2, then 30 more.
  QVERIFY(window->setSwing(true));
  swing->setTimerEnabled(false);
  swing->advance(30);
  const SpringSimulation* simulation = swing->simulation();
  const int steps = undo->count();
  panel->stiffnessBox()->stepUp();
  panel->stiffnessBox()->stepUp();
  emit panel->stiffnessBox()->editingFinished();
  QCOMPARE(undo->count(), steps + 1);
  QVERIFY(document->project().settings.spring.has_value());
  QCOMPARE(document->project().settings.spring->stiffness, 1.2);
  QVERIFY(document->isModified());
  // Not restarted: the same simulation at the same time, with the new stiffness in every chain.
  QVERIFY(swing->running());
  QVERIFY(swing->simulation() == simulation);
  QCOMPARE(swing->steps(), 30LL);
  QVERIFY(!simulation->rig().chains.empty());
  for (const SpringChain& chain : simulation->rig().chains) QCOMPARE(chain.settings.stiffness, 1.2);
  swing->advance(30);
  const double difference = largestJointMove(unchanged, jointsOf(*swing));
  QVERIFY2(difference > 1e-4, qPrintable(QString("joints differ by %1 cm").arg(difference)));

  // One undo step back to the project before, and the panel shows its stiffness again.
  undo->undo();
  QVERIFY(document->project() == before);
  QCOMPARE(panel->stiffnessBox()->value(), 1.0);
  QVERIFY(!document->isModified());
  QVERIFY(swing->simulation() == simulation);
  QCOMPARE(simulation->rig().chains.front().settings.stiffness, 1.0);
  QVERIFY(window->setSwing(false));
}

// No tufts: Swing runs, the head rocks, there is nothing to pose, and off is as before.
void SwingTest::swingOnAnEmptyProjectRocksTheHead() {
  auto window = makeWindow();
  const Project before = window->document()->project();
  QVERIFY(before.tufts.empty());
  QVERIFY(window->setSwing(true));
  SwingPreview* swing = window->swing();
  swing->setTimerEnabled(false);
  QCOMPARE(swing->simulation()->rig().chains.size(), std::size_t(0));
  swing->advance(18); // a quarter of the 1.2 s period: the head at its full 20 degrees
  const double turn =
      std::atan2(window->view()->headPose()[0][1], window->view()->headPose()[0][0]) * 180 / M_PI;
  QVERIFY2(std::abs(std::abs(turn) - 20.0) < 0.5, qPrintable(QString("turned %1").arg(turn)));
  QCOMPARE(window->view()->shownHair()->GetNumberOfPoints(), vtkIdType(0));
  QVERIFY(window->swingPanel()->note().contains("No tufts"));
  QVERIFY(window->setSwing(false));
  QVERIFY(window->document()->project() == before);
  QVERIFY(!window->document()->isModified());
}

// A hairstyle with no rig settings swings on chains made with the defaults: one per tuft
// (generated ones included), each of rigJointCount(length, {}) joints and the tail joint; the
// project still has no rig settings afterwards.
void SwingTest::swingWithoutARigUsesTheDefaults() {
  auto window = openSampleCopy(temp_, "anime-bob", [this] { return makeWindow(); });
  Document* document = window->document();
  QVERIFY(!document->project().settings.rig.has_value());
  QVERIFY(window->setSwing(true));
  const SpringRig& rig = window->swing()->simulation()->rig();
  QCOMPARE(rig.chains.size(), document->hairstyle().tufts.size());
  const std::vector<TuftRig> rigs =
      buildRigs(document->project(), document->hairstyle(), document->head().surface->center());
  QCOMPARE(rigs.size(), rig.chains.size());
  for (const TuftRig& tuftRig : rigs) {
    const auto chain =
        std::find_if(rig.chains.begin(), rig.chains.end(),
                     [&](const SpringChain& c) { return c.tuftId == tuftRig.tuftId; });
    QVERIFY(chain != rig.chains.end());
    QCOMPARE(chain->rest.size(),
             static_cast<std::size_t>(rigJointCount(tuftRig.length, RigSettings{}) + 1));
    QCOMPARE(chain->settings, SpringSettings{});
  }
  QVERIFY(window->setSwing(false));
  QVERIFY(!document->project().settings.rig.has_value());
}

// While Swing runs the editing actions, the panels and the list are off and a click on a tuft
// selects nothing (the camera gets the input); W turns it off and editing is back.
void SwingTest::editingIsOffWhileSwinging() {
  auto window = openSampleCopy(temp_, "anime-bob", [this] { return makeWindow(); });
  HairView* view = window->view();
  QVERIFY(pressKey(window.get(), Qt::Key_W));
  QVERIFY(window->swing()->running());
  window->swing()->setTimerEnabled(false);
  for (const char* name : {"draw", "select", "delete", "duplicate", "mirror", "new-fill"})
    QVERIFY2(!window->action(name)->isEnabled(), name);
  QVERIFY(!window->tuftTree()->isEnabled());
  QVERIFY(!window->tuftPanel()->isEnabled());
  QVERIFY(window->statusText().startsWith("Swing"));
  // A click where a tuft is drawn at rest selects nothing.
  const Tuft& first = window->document()->project().tufts.front();
  click(view, screenPoint(view, first.points[first.points.size() / 2]));
  QCOMPARE(window->tools()->selection().kind, Selection::Kind::None);
  QVERIFY(pressKey(window.get(), Qt::Key_W));
  QVERIFY(!window->swing()->running());
  for (const char* name : {"draw", "select", "delete", "duplicate", "mirror", "new-fill"})
    QVERIFY2(window->action(name)->isEnabled(), name);
  QVERIFY(window->tuftTree()->isEnabled());
  click(view, screenPoint(view, first.points[first.points.size() / 2]));
  QCOMPARE(window->tools()->selection().kind, Selection::Kind::Tuft);
}

// Export Hair of a project whose settings have a rig and spring settings (the rigged sample):
// .gltf and .glb rigged with spring bones, .fbx rigged, each byte for byte what `tuft export`
// (with --spring-bones for glTF) writes; the project stays unmodified.
void SwingTest::exportOfARiggedProjectIsTuftExports() {
  auto window = openSampleCopy(temp_, "anime-bob-rig", [this] { return makeWindow(); });
  const std::string project = temp_.filePath("anime-bob-rig.tuft.json").toStdString();
  const QDir folder(temp_.filePath("rigged"));
  QVERIFY(QDir().mkpath(folder.path()));
  const std::string glb = exportBothWays(*window, folder, project, ".glb", true);
  QVERIFY(!glb.empty());
  QVERIFY(contains(glb, "JOINTS_0"));
  QVERIFY(contains(glb, "VRMC_springBone"));
  QVERIFY(window->statusText().endsWith(", rigged with spring bones"));
  const std::string gltf = exportBothWays(*window, folder, project, ".gltf", true);
  QVERIFY(!gltf.empty());
  QVERIFY(contains(gltf, "\"skins\""));
  QVERIFY(contains(gltf, "VRMC_springBone"));
  const std::string fbx = exportBothWays(*window, folder, project, ".fbx", false);
  QVERIFY(!fbx.empty());
  QVERIFY(window->statusText().endsWith(", rigged"));
  // The rigged files are not the plain ones.
  const QString plain = folder.filePath("plain.glb");
  QVERIFY(tuft::vtk::writeHair(window->document()->mesh(), plain.toStdString(),
                               window->document()->project().name)
              .size() == 1);
  QVERIFY(tuft::test::readFile(plain.toStdString()) != glb);
  QVERIFY(!window->document()->undoStack()->canUndo());
  QVERIFY(!window->document()->isModified());
}

// A rig without spring settings: rigged, no VRMC_springBone, as plain `tuft export` writes it.
void SwingTest::exportWithoutSpringSettingsHasNoSpringBones() {
  Project rigged =
      loadProject(std::string(TUFT_TEST_DATA_DIR) + "/samples/anime-bob-rig.tuft.json");
  rigged.settings.spring.reset();
  const QString path = temp_.filePath("rig-only.tuft.json");
  saveProject(rigged, path.toStdString());
  auto window = makeWindow();
  QVERIFY2(window->openProject(path), qPrintable(window->lastError()));
  const QDir folder(temp_.filePath("rig-only"));
  QVERIFY(QDir().mkpath(folder.path()));
  for (const char* extension : {".glb", ".gltf"}) {
    const std::string bytes = exportBothWays(*window, folder, path.toStdString(), extension, false);
    QVERIFY2(!bytes.empty(), extension);
    QVERIFY2(contains(bytes, "JOINTS_0") || extension == std::string(".gltf"), extension);
    QVERIFY2(!contains(bytes, "VRMC_springBone"), extension);
    QVERIFY(window->statusText().endsWith(", rigged"));
  }
}

// A project without rig or spring settings exports as before: no joints.
void SwingTest::exportOfAProjectWithoutRigIsPlain() {
  auto window = openSampleCopy(temp_, "anime-bob", [this] { return makeWindow(); });
  QVERIFY(!window->document()->project().settings.rig);
  const QString path = temp_.filePath("bob.glb");
  QVERIFY2(window->exportHair(path), qPrintable(window->lastError()));
  const std::string bytes = tuft::test::readFile(path.toStdString());
  QVERIFY(!bytes.empty());
  QVERIFY(!contains(bytes, "JOINTS_0"));
  QVERIFY(!contains(bytes, "VRMC_springBone"));
  const QString plain = temp_.filePath("bob-plain.glb");
  tuft::vtk::writeHair(window->document()->mesh(), plain.toStdString(),
                       window->document()->project().name);
  QCOMPARE(bytes, tuft::test::readFile(plain.toStdString()));
  QVERIFY(!window->statusText().contains("rigged"));
}

std::unique_ptr<QObject> tuft::modeler::testing::makeSwingTest() {
  return std::make_unique<SwingTest>();
}

#include "test_modeler_swing.moc"
