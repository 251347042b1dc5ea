//! Modeler QTests: undo and redo, files and recovery.
//! Undo and redo through a scripted session, saving and opening, corrupt projects and
//! unreadable heads that leave the work untouched, importing a head, exporting every hair
//! format, and the recovery of the work of a modeler that crashed or was killed.

#include "modeler_support.h"

#include "recovery.h"
#include "tufttree.h"

#include "tuft/error.h"
#include "tuft/vtk/head_io.h"
#include "tuft/vtk/render.h"
#include "tuft/vtk/writers.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>

#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

class FilesTest : public ModelerTest {
  Q_OBJECT

private slots:
  void undoRedoRestoreEachState();
  void saveAndOpenInNewWindow();
  void corruptProjectLeavesWorkUntouched();
  void unreadableHeadLeavesWorkUntouched();
  void importHeadFile();
  void exportEveryFormat();
  void recoveryAfterCrash();
  void recoveryAfterKill();
};

void FilesTest::undoRedoRestoreEachState() {
  auto window = makeWindow();
  Document* document = window->document();
  const std::vector<Project> states = scriptedSession(*window);
  QCOMPARE(states.size(), std::size_t(6));
  for (std::size_t i = 1; i < states.size(); ++i) QVERIFY(!(states[i] == states[i - 1]));
  QCOMPARE(document->undoStack()->count(), 5);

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
    QVERIFY(document->project() == states[4]);
    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(document->project() == states[5]);
  } else {
    qWarning("the window is not active: the key presses were not checked");
  }
}

void FilesTest::saveAndOpenInNewWindow() {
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

void FilesTest::corruptProjectLeavesWorkUntouched() {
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

void FilesTest::unreadableHeadLeavesWorkUntouched() {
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

void FilesTest::importHeadFile() {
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

void FilesTest::exportEveryFormat() {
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

void FilesTest::recoveryAfterCrash() {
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

void FilesTest::recoveryAfterKill() {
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

std::unique_ptr<QObject> tuft::modeler::testing::makeFilesTest() {
  return std::make_unique<FilesTest>();
}

#include "test_modeler_files.moc"
