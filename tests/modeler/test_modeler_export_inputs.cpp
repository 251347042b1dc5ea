//! Modeler QTests: no export, save or screenshot replaces a file the document reads
//! (docs/modeler.md, "Files"; docs/reliability.md, "Outputs"). A project whose head is the file
//! head.obj beside it: exporting the hair over head.obj, directly or through a symbolic link,
//! exporting through a link to the project file, saving the project and taking a screenshot
//! through links to the head are refused with a message that says why, and leave every file
//! byte for byte as it was and the document as it was.

#include "modeler_support.h"

#include "tuft/vtk/head_io.h"
#include "tuft/vtk/writers.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTest>
#include <QUndoStack>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

namespace {

QByteArray contents(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.readAll();
}

} // namespace

class ExportInputsTest : public ModelerTest {
  Q_OBJECT

private slots:
  void exportOverTheHeadIsRefused();
  void saveAndScreenshotOverTheHeadAreRefused();

private:
  // A window on the project <folder>/project.tuft.json, saved, whose head is <folder>/head.obj
  // (the builtin head written as OBJ, in its own frame) and which has one tuft; the folder is
  // a new one in temp_ named `name`. Null on failure.
  std::unique_ptr<MainWindow> openProjectOnHeadFile(const QString& name);
  QString file(const QString& name) const { return QDir(folder_).filePath(name); }
  QString headPath() const { return file("head.obj"); }
  QString projectPath() const { return file("project.tuft.json"); }

  QString folder_;
};

std::unique_ptr<MainWindow> ExportInputsTest::openProjectOnHeadFile(const QString& name) {
  folder_ = temp_.filePath(name);
  if (!QDir().mkpath(folder_)) return nullptr;
  tuft::vtk::writeHair(tuft::vtk::headAsHairMesh(tuft::vtk::loadBuiltinHead("mannequin")),
                       headPath().toStdString(), "head");
  auto window = makeWindow();
  if (!window->importHead(headPath())) return nullptr;
  window->view()->setStandardView("front");
  window->view()->render();
  if (drawTuft(*window, {0.3, -0.5, 0.8}, {{20, -40}}) == 0) return nullptr;
  if (!window->saveProjectAs(projectPath())) return nullptr;
  return window;
}

void ExportInputsTest::exportOverTheHeadIsRefused() {
  auto window = openProjectOnHeadFile("export");
  QVERIFY2(window, "the project on head.obj could not be made");
  QCOMPARE(loadProject(projectPath().toStdString()).head.path, std::string("head.obj"));
  const QByteArray head = contents(headPath());
  const QByteArray project = contents(projectPath());
  QVERIFY(head.size() > 1000);
  const Project before = window->document()->project();

  // Exported over the head itself: before, the hair's OBJ replaced the head's.
  QVERIFY(!window->exportHair(headPath()));
  QVERIFY2(window->lastError().contains(": it is the head this command reads"),
           qPrintable(window->lastError()));
  QVERIFY2(window->lastError().contains("head.obj"), qPrintable(window->lastError()));
  QVERIFY2(window->lastError().endsWith(
               "Nothing was written and nothing was replaced: choose another file name."),
           qPrintable(window->lastError()));
  QVERIFY(contents(headPath()) == head);

  // Through a symbolic link of another name and format: the file at its end is the head.
  const QString link = file("hair.ply");
  QVERIFY(QFile::link(headPath(), link));
  QVERIFY(!window->exportHair(link));
  QVERIFY2(window->lastError().contains(": it is the head this command reads"),
           qPrintable(window->lastError()));
  QVERIFY(contents(headPath()) == head);
  QVERIFY(QFileInfo(link).isSymLink());

  // Through a link to the project file, which the export does not replace either.
  const QString projectLink = file("hair.stl");
  QVERIFY(QFile::link(projectPath(), projectLink));
  QVERIFY(!window->exportHair(projectLink));
  QVERIFY2(window->lastError().contains(": it is the project this command reads"),
           qPrintable(window->lastError()));
  QVERIFY(contents(projectPath()) == project);

  // Nothing else was written beside them, the document is as it was, and an export to a
  // new name still works.
  QCOMPARE(QDir(folder_).entryList(QDir::Files | QDir::System | QDir::Hidden, QDir::Name),
           QStringList({"hair.ply", "hair.stl", "head.obj", "project.tuft.json"}));
  QVERIFY(window->document()->project() == before);
  QVERIFY(!window->document()->isModified());
  const QString hair = file("hair.obj");
  QVERIFY2(window->exportHair(hair), qPrintable(window->lastError()));
  QVERIFY(QFileInfo(hair).size() > 1000);
  QVERIFY(contents(headPath()) == head);
}

void ExportInputsTest::saveAndScreenshotOverTheHeadAreRefused() {
  auto window = openProjectOnHeadFile("save");
  QVERIFY2(window, "the project on head.obj could not be made");
  const QByteArray head = contents(headPath());
  QVERIFY(drawTuft(*window, {-0.3, -0.5, 0.8}, {{-20, -40}}) != 0);
  QVERIFY(window->document()->isModified());

  // Save As to a link to the head: before, the project's JSON replaced the head.
  const QString link = file("other.tuft.json");
  QVERIFY(QFile::link(headPath(), link));
  QVERIFY(!window->saveProjectAs(link));
  QVERIFY2(window->lastError().contains(": it is the head this command reads"),
           qPrintable(window->lastError()));
  QVERIFY(contents(headPath()) == head);
  // Still the project it was, with its changes kept and unsaved.
  QCOMPARE(window->document()->path(), projectPath());
  QVERIFY(window->document()->isModified());
  QCOMPARE(window->document()->project().tufts.size(), std::size_t(2));

  // A screenshot through a link to the head.
  const QString picture = file("view.png");
  QVERIFY(QFile::link(headPath(), picture));
  QVERIFY(!window->saveScreenshot(picture));
  QVERIFY2(window->lastError().contains(": it is the head this command reads"),
           qPrintable(window->lastError()));
  QVERIFY(contents(headPath()) == head);

  // Save replaces the project file itself, as it always did.
  QVERIFY2(window->save(), qPrintable(window->lastError()));
  QCOMPARE(loadProject(projectPath().toStdString()).tufts.size(), std::size_t(2));
  QVERIFY(contents(headPath()) == head);
}

std::unique_ptr<QObject> tuft::modeler::testing::makeExportInputsTest() {
  return std::make_unique<ExportInputsTest>();
}

#include "test_modeler_export_inputs.moc"
