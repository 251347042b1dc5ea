//! Modeler QTests: reference images (references.h, docs/modeler.md "Reference images"). An
//! image set through the Reference Images dialog is in the project exactly, one undo step per
//! change; it is drawn as a plane behind the head facing its view and shown only while the
//! camera looks along that view; its path is saved relative to the project file, read back
//! absolute and relocated by Save As; a missing or corrupt file is a warning and the project
//! opens; exports are the same with or without images; and a picture of the front view with
//! an image matches its baseline.

#include "modeler_support.h"

#include "references.h"

#include "tuft/project.h"
#include "tuft/references.h"
#include "tuft/vtk/render.h"

#include "files.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTest>
#include <QUndoStack>

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkJPEGWriter.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkTexture.h>

#include <cmath>
#include <fstream>
#include <string>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

namespace {

constexpr int kShotSize = 480;

QString testImage() {
  return QString(TUFT_TEST_SOURCE_DIR) + "/modeler/data/reference-front.png";
}

// A copy of the test image at `path` (folders made).
bool copyTestImage(const QString& path) {
  QDir().mkpath(QFileInfo(path).absolutePath());
  QFile::remove(path);
  return QFile::copy(testImage(), path);
}

// Types `file` into the dialog's image box for `view` and commits it with Enter.
void setImageThroughPanel(MainWindow& window, const QString& view, const QString& file) {
  window.findChild<QAction*>("reference-images")->trigger();
  ReferencePanel* panel = window.referencePanel();
  panel->viewBox()->setCurrentIndex(panel->viewBox()->findData(view));
  panel->imageEdit()->selectAll();
  QTest::keyClicks(panel->imageEdit(), file);
  QTest::keyClick(panel->imageEdit(), Qt::Key_Return);
}

ReferenceImage expected(const std::string& view, const std::string& file) {
  ReferenceImage reference;
  reference.view = view;
  reference.image = file;
  return reference;
}

bool near(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

// A project file on the builtin head with one reference image `image` for the front view.
void writeProjectWithReference(const QString& path, const std::string& image) {
  Project project;
  project.name = "refs";
  project.references = {expected("front", image)};
  saveProject(project, path.toStdString());
}

} // namespace

class ReferencesTest : public ModelerTest {
  Q_OBJECT

private slots:
  void referenceImageThroughTheDialogIsOneUndoStepEach();
  void referencePlaneSitsBehindTheHeadInItsViewOnly();
  void referencePathsAreRelativeAndFollowSaveAs();
  void missingReferenceImageWarnsAndTheProjectOpens();
  void corruptReferenceImagesWarnWithoutACrash();
  void referenceImagesLeaveExportsUnchanged();
  void referenceImageMatchesBaseline();
};

void ReferencesTest::referenceImageThroughTheDialogIsOneUndoStepEach() {
  auto window = makeWindow();
  Document* document = window->document();
  const QString file = QDir(temp_.path()).filePath("dialog/front.png");
  QVERIFY(copyTestImage(file));
  const int steps = document->undoStack()->count();
  setImageThroughPanel(*window, "front", file);
  const std::string absolute = QFileInfo(file).absoluteFilePath().toStdString();
  QCOMPARE(document->project().references.size(), std::size_t(1));
  QVERIFY(document->project().references[0] == expected("front", absolute));
  QCOMPARE(document->undoStack()->count(), steps + 1);
  QVERIFY(window->references()->actor("front") != nullptr);
  QVERIFY(window->references()->lastWarning().isEmpty());

  // Opacity in two steps of the box: one undo step; then the height and the offset.
  ReferencePanel* panel = window->referencePanel();
  QVERIFY(panel->opacityBox()->isEnabled());
  panel->opacityBox()->setValue(0.7);
  panel->opacityBox()->setValue(0.8);
  QCOMPARE(document->undoStack()->count(), steps + 2);
  panel->heightBox()->setValue(4.0);
  panel->rightBox()->setValue(0.5);
  panel->upBox()->setValue(-0.25);
  QCOMPARE(document->undoStack()->count(), steps + 5);
  ReferenceImage full = expected("front", absolute);
  full.opacity = 0.8;
  full.height = 4.0;
  full.offset = {0.5, -0.25};
  QVERIFY(document->project().references[0] == full);
  QCOMPARE(window->references()->actor("front")->GetProperty()->GetOpacity(), 0.8);

  // A second view keeps the list in view order.
  const QString back = QDir(temp_.path()).filePath("dialog/back.png");
  QVERIFY(copyTestImage(back));
  setImageThroughPanel(*window, "back", back);
  QCOMPARE(document->project().references.size(), std::size_t(2));
  QCOMPARE(document->project().references[1].view, std::string("back"));
  QCOMPARE(document->undoStack()->count(), steps + 6);

  // Undo walks back each step exactly; redo again.
  document->undoStack()->undo();
  QCOMPARE(document->project().references.size(), std::size_t(1));
  QVERIFY(document->project().references[0] == full);
  for (int i = 0; i < 3; ++i) document->undoStack()->undo();
  ReferenceImage opaque = expected("front", absolute);
  opaque.opacity = 0.8;
  QVERIFY(document->project().references[0] == opaque);
  document->undoStack()->undo();
  QVERIFY(document->project().references[0] == expected("front", absolute));
  QCOMPARE(panel->opacityBox()->value(), 0.5);
  document->undoStack()->undo();
  QVERIFY(document->project().references.empty());
  QVERIFY(window->references()->actor("front") == nullptr);
  QVERIFY(!panel->opacityBox()->isEnabled());
  for (int i = 0; i < 6; ++i) document->undoStack()->redo();
  QCOMPARE(document->project().references.size(), std::size_t(2));
  QVERIFY(document->project().references[0] == full);
  QVERIFY(window->references()->actor("back") != nullptr);

  // Remove is a step too.
  panel->viewBox()->setCurrentIndex(panel->viewBox()->findData("front"));
  QTest::mouseClick(panel->removeButton(), Qt::LeftButton);
  QCOMPARE(document->project().references.size(), std::size_t(1));
  QCOMPARE(document->project().references[0].view, std::string("back"));
  QCOMPARE(document->undoStack()->count(), steps + 7);
  document->undoStack()->undo();
  QVERIFY(document->project().references[0] == full);
}

void ReferencesTest::referencePlaneSitsBehindTheHeadInItsViewOnly() {
  auto window = makeWindow();
  Document* document = window->document();
  const QString file = QDir(temp_.path()).filePath("plane/front.png");
  QVERIFY(copyTestImage(file));
  setImageThroughPanel(*window, "front", file);
  vtkActor* plane = window->references()->actor("front");
  QVERIFY(plane);
  // The plane x = H.x +- w/2, y just behind the head's bounds, z = H.z +- h/2 with h the
  // head's height and w = h * 96 / 128 (the picture's aspect).
  double head[6];
  document->head().polyData->GetBounds(head);
  const Vec3 h = document->head().mesh.center;
  const double height = head[5] - head[4];
  const double width = height * 96.0 / 128.0;
  const double y = head[3] + 0.01 * height;
  double b[6];
  plane->GetMapper()->GetInput()->GetBounds(b);
  QVERIFY2(near(b[0], h.x - width / 2) && near(b[1], h.x + width / 2),
           qPrintable(QString("%1 %2").arg(b[0]).arg(b[1])));
  QVERIFY2(near(b[2], y) && near(b[3], y), qPrintable(QString("%1 %2").arg(b[2]).arg(y)));
  QVERIFY(near(b[4], h.z - height / 2) && near(b[5], h.z + height / 2));
  QVERIFY(plane->GetTexture() != nullptr);

  HairView* view = window->view();
  view->setStandardView("front");
  view->render();
  QVERIFY(window->references()->shown("front"));
  for (const char* other : {"back", "left", "right", "top", "three-quarter"}) {
    view->setStandardView(other);
    view->render();
    QVERIFY2(!window->references()->shown("front"), other);
  }
  view->setStandardView("front");
  view->render();
  QVERIFY(window->references()->shown("front"));

  // A set height and offset move and size it.
  window->referencePanel()->heightBox()->setValue(2.0);
  window->referencePanel()->upBox()->setValue(0.5);
  plane = window->references()->actor("front");
  plane->GetMapper()->GetInput()->GetBounds(b);
  QVERIFY(near(b[4], h.z + 0.5 - 1.0) && near(b[5], h.z + 0.5 + 1.0));
  QVERIFY(near(b[1] - b[0], 2.0 * 96.0 / 128.0));
}

void ReferencesTest::referencePathsAreRelativeAndFollowSaveAs() {
  auto window = makeWindow();
  const QDir folder(temp_.path() + "/saved");
  const QString image = folder.filePath("refs/front.png");
  QVERIFY(copyTestImage(image));
  const QString project = folder.filePath("p.tuft.json");
  QVERIFY(window->saveProjectAs(project));
  setImageThroughPanel(*window, "front", image);
  QVERIFY(window->save());
  // In the file: relative to its folder.
  const Project onFile = loadProject(project.toStdString());
  QCOMPARE(onFile.references.size(), std::size_t(1));
  QVERIFY(onFile.references[0] == expected("front", "refs/front.png"));
  const std::string text = tuft::test::readFile(project.toStdString());
  QVERIFY(text.find("\"references\": [") != std::string::npos);

  // Opened again: absolute in memory, shown, no warning.
  auto other = makeWindow();
  QVERIFY(other->openProject(project));
  const std::string absolute = QFileInfo(image).absoluteFilePath().toStdString();
  QVERIFY(other->document()->project().references[0] == expected("front", absolute));
  QVERIFY(other->references()->actor("front") != nullptr);
  QVERIFY(other->references()->lastWarning().isEmpty());
  QVERIFY(!other->document()->isModified());

  // Save As deeper down: the path is made relative to the new folder ("../" allowed).
  const QString moved = folder.filePath("deeper/down/q.tuft.json");
  QDir().mkpath(QFileInfo(moved).absolutePath());
  QVERIFY(other->saveProjectAs(moved));
  QVERIFY(loadProject(moved.toStdString()).references[0] ==
          expected("front", "../../refs/front.png"));
  QVERIFY(other->document()->project().references[0] == expected("front", absolute));
  // And read back from there it is the same file.
  auto third = makeWindow();
  QVERIFY(third->openProject(moved));
  QVERIFY(third->document()->project().references[0] == expected("front", absolute));
  QVERIFY(third->references()->actor("front") != nullptr);
  // A relative path typed into the dialog is relative to the project's folder.
  QVERIFY(copyTestImage(folder.filePath("deeper/down/back.png")));
  setImageThroughPanel(*third, "back", "back.png");
  QCOMPARE(third->document()->project().references[1].image,
           QFileInfo(folder.filePath("deeper/down/back.png")).absoluteFilePath().toStdString());
}

void ReferencesTest::missingReferenceImageWarnsAndTheProjectOpens() {
  const QString project = QDir(temp_.path()).filePath("missing/p.tuft.json");
  QDir().mkpath(QFileInfo(project).absolutePath());
  writeProjectWithReference(project, "gone.png");
  auto window = makeWindow();
  QVERIFY(window->openProject(project));
  const std::string absolute = QDir(temp_.path()).filePath("missing/gone.png").toStdString();
  QVERIFY(window->document()->project().references[0] == expected("front", absolute));
  QVERIFY(window->references()->actor("front") == nullptr);
  const QString warning = window->references()->lastWarning();
  QCOMPARE(warning, QString("Reference image %1 (front view): no such file; it is not shown")
                        .arg(QString::fromStdString(absolute)));
  QApplication::processEvents();
  QCOMPARE(window->statusText(), warning);
  // The reference stays in the project: saved again, it is still there, relative.
  QVERIFY(window->save());
  QVERIFY(loadProject(project.toStdString()).references[0] == expected("front", "gone.png"));
  // Once the file is there, the next change shows it.
  QVERIFY(copyTestImage(QString::fromStdString(absolute)));
  window->referencePanel()->opacityBox()->setValue(0.9);
  QVERIFY(window->references()->actor("front") != nullptr);
}

void ReferencesTest::corruptReferenceImagesWarnWithoutACrash() {
  const QDir folder(temp_.path() + "/corrupt");
  folder.mkpath(".");
  // A PNG cut in half, a text file named .png, a JPEG (read), a truncated JPEG.
  const std::string png = tuft::test::readFile(testImage().toStdString());
  QVERIFY(png.size() > 100);
  {
    std::ofstream(folder.filePath("half.png").toStdString(), std::ios::binary)
        << png.substr(0, png.size() / 2);
    std::ofstream(folder.filePath("text.png").toStdString()) << "not a picture\n";
  }
  vtkSmartPointer<vtkImageData> picture = tuft::vtk::readPng(testImage().toStdString());
  auto jpeg = vtkSmartPointer<vtkJPEGWriter>::New();
  jpeg->SetInputData(picture);
  jpeg->SetFileName(folder.filePath("front.jpg").toStdString().c_str());
  jpeg->Write();
  const std::string jpegBytes = tuft::test::readFile(folder.filePath("front.jpg").toStdString());
  QVERIFY(jpegBytes.size() > 100);
  std::ofstream(folder.filePath("cut.jpg").toStdString(), std::ios::binary)
      << jpegBytes.substr(0, 40);

  const QString project = folder.filePath("p.tuft.json");
  writeProjectWithReference(project, "half.png");
  auto window = makeWindow();
  QVERIFY(window->openProject(project));
  QVERIFY(window->references()->actor("front") == nullptr);
  QVERIFY2(window->references()->lastWarning().startsWith(
               "Reference image " + folder.absoluteFilePath("half.png") + " (front view): "),
           qPrintable(window->references()->lastWarning()));
  QVERIFY(window->references()->lastWarning().endsWith("; it is not shown"));
  QCOMPARE(window->document()->project().references.size(), std::size_t(1));

  setImageThroughPanel(*window, "back", folder.filePath("text.png"));
  QCOMPARE(window->references()->lastWarning(),
           "Reference image " + folder.absoluteFilePath("text.png") +
               " (back view): not a PNG or JPEG file; it is not shown");
  QCOMPARE(window->referencePanel()->note()->text(), QString("Not shown: not a PNG or JPEG file"));
  QCOMPARE(window->document()->project().references.size(), std::size_t(2));

  setImageThroughPanel(*window, "left", folder.filePath("front.jpg"));
  QVERIFY(window->references()->actor("left") != nullptr);
  int dims[3];
  window->references()->actor("left")->GetTexture()->GetInput()->GetDimensions(dims);
  QCOMPARE(dims[0], 96);
  QCOMPARE(dims[1], 128);

  // A truncated JPEG: shown as far as libjpeg reads it, or a warning; never a crash.
  setImageThroughPanel(*window, "right", folder.filePath("cut.jpg"));
  QCOMPARE(window->document()->project().references.size(), std::size_t(4));
  QVERIFY(window->references()->actor("right") != nullptr ||
          window->references()->lastWarning().contains("cut.jpg"));
  window->view()->render();
}

void ReferencesTest::referenceImagesLeaveExportsUnchanged() {
  auto window = openSampleCopy(temp_, "anime-bob", [this] { return makeWindow(); });
  const QDir folder(temp_.path());
  QVERIFY(window->exportHair(folder.filePath("without.obj")));
  const QString image = folder.filePath("front.png");
  QVERIFY(copyTestImage(image));
  setImageThroughPanel(*window, "front", image);
  QCOMPARE(window->document()->project().references.size(), std::size_t(1));
  QVERIFY(window->exportHair(folder.filePath("with.obj")));
  const std::string without = tuft::test::readFile(folder.filePath("without.obj").toStdString());
  QVERIFY(!without.empty());
  QVERIFY(without == tuft::test::readFile(folder.filePath("with.obj").toStdString()));
}

void ReferencesTest::referenceImageMatchesBaseline() {
  auto window = makeWindow();
  window->view()->setFixedSize(kShotSize, kShotSize);
  QApplication::processEvents();
  const QString image = QDir(temp_.path()).filePath("shot/front.png");
  QVERIFY(copyTestImage(image));
  setImageThroughPanel(*window, "front", image);
  window->referencePanel()->opacityBox()->setValue(0.75);
  window->referencePanel()->heightBox()->setValue(28.0);
  window->referencePanel()->hide();
  window->view()->setStandardView("front");
  vtkSmartPointer<vtkImageData> picture = window->view()->capture();
  const QString out = QString(TUFT_TEST_OUTPUT_DIR) + "/modeler-reference-front.png";
  tuft::vtk::writePng(picture, out.toStdString());
  const QString baseline = QString(TUFT_TEST_SOURCE_DIR) + "/baselines/modeler-reference-front.png";
  if (!QFileInfo::exists(baseline))
    QFAIL(qPrintable("no baseline " + baseline + "; the picture is " + out +
                     ": look at it, then copy it there"));
  const tuft::vtk::ImageComparison result =
      tuft::vtk::compareImages(picture, baseline.toStdString(), 0.15);
  QVERIFY2(result.passed, qPrintable(QString("error %1 > threshold %2; the picture is %3")
                                         .arg(result.error)
                                         .arg(result.threshold)
                                         .arg(out)));
}

std::unique_ptr<QObject> tuft::modeler::testing::makeReferencesTest() {
  return std::make_unique<ReferencesTest>();
}

#include "test_modeler_references.moc"
