//! Modeler QTests: presets. File > Save Selection as Preset... writes the selected tuft, or the
//! selected fill with its two tufts, as a preset file; Insert Preset... puts a preset file into
//! the project (another window's, or the same one) and Insert Sample a bundled sample, each one
//! undo step whose result is exactly tuft::insertPreset's. The file dialogs are answered by
//! MainWindow::setNextPresetFile.

#include "modeler_support.h"

#include "tools.h"

#include "tuft/presets.h"
#include "tuft/vtk/head_io.h"

#include <QAction>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTest>
#include <QUndoStack>

#include <glm/geometric.hpp>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

namespace {

// The largest distance between the points of two lists of tufts of the same shape; -1 when
// their shapes differ.
double largestPointDistance(const std::vector<Tuft>& a, const std::vector<Tuft>& b) {
  if (a.size() != b.size()) return -1;
  double largest = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].points.size() != b[i].points.size()) return -1;
    for (std::size_t j = 0; j < a[i].points.size(); ++j)
      largest = std::max(largest, glm::length(a[i].points[j] - b[i].points[j]));
  }
  return largest;
}

} // namespace

class PresetsTest : public ModelerTest {
  Q_OBJECT

private slots:
  void presetOfATuftGoesIntoAnotherProject();
  void presetOfAFillTakesItsTwoTufts();
  void insertSampleFromTheFileMenu();
  void badPresetsAreReported();
};

// A drawn tuft saved through the File menu, inserted into a new window's project through the
// File menu: the preset file is the core's preset of that tuft, the insertion the core's
// insertion, one undo step that undoes to the empty project and redoes to the same one.
void PresetsTest::presetOfATuftGoesIntoAnotherProject() {
  auto source = makeWindow();
  const auto [a, b] = drawTwoBackTufts(*source);
  QVERIFY(a != 0 && b != 0);
  source->tools()->select({Selection::Kind::Tuft, b});
  const QString file = temp_.filePath("lock.tuft-preset.json");
  source->setNextPresetFile(file);
  source->action("save-preset")->trigger();
  QVERIFY2(QFileInfo::exists(file), qPrintable(source->lastError()));
  const Project& drawn = source->document()->project();
  const HeadSurface& head = *source->document()->head().surface;
  const Preset saved = loadPreset(file.toStdString());
  QVERIFY(saved == makePreset(drawn, {b}, head, "lock"));
  QCOMPARE(saved.tufts.size(), std::size_t(1));
  QCOMPARE(saved.tufts[0].id, b);
  QCOMPARE(source->document()->undoStack()->count(), 2); // saving is no edit

  auto target = makeWindow();
  Document* document = target->document();
  const Project empty = document->project();
  target->setNextPresetFile(file);
  target->action("insert-preset")->trigger();
  QCOMPARE(target->lastError(), QString());
  const Project inserted = document->project();
  QVERIFY(inserted == tuft::insertPreset(empty, saved, *document->head().surface).project);
  QCOMPARE(inserted.tufts.size(), std::size_t(1));
  QCOMPARE(inserted.tufts[0].id, 1);
  QCOMPARE(inserted.tufts[0].name, drawn.tufts[1].name);
  // The same head: the tuft as drawn, to rounding.
  const double moved = largestPointDistance(inserted.tufts, {drawn.tufts[1]});
  QVERIFY2(moved >= 0 && moved < 1e-12, qPrintable(QString::number(moved)));
  QCOMPARE(target->tools()->selection(), (Selection{Selection::Kind::Tuft, 1}));
  QCOMPARE(target->statusText(), QString("Inserted 1 tuft(s) from lock.tuft-preset.json"));

  QUndoStack* undo = document->undoStack();
  QCOMPARE(undo->count(), 1);
  QCOMPARE(undo->undoText(), QString("Insert preset"));
  target->action("undo")->trigger();
  QVERIFY(document->project() == empty);
  target->action("redo")->trigger();
  QVERIFY(document->project() == inserted);
  QVERIFY(hairIsFresh(*document));
}

// A selected fill saves its two tufts and itself; inserted into the same project, the copies
// get the next ids and the new fill goes between the new tufts.
void PresetsTest::presetOfAFillTakesItsTwoTufts() {
  auto window = makeWindow();
  Document* document = window->document();
  const auto [a, b] = drawTwoBackTufts(*window);
  QVERIFY(a != 0 && b != 0);
  chooseFillEnds(*window->fillPanel(), a, b);
  window->fillPanel()->mWControl()->spinBox()->setValue(12);
  QTest::mouseClick(window->fillPanel()->createButton(), Qt::LeftButton);
  QCOMPARE(document->project().fills.size(), std::size_t(1));
  const Fill made = document->project().fills[0];
  window->tools()->select({Selection::Kind::Fill, made.id});

  const QString file = temp_.filePath("pair.tuft-preset.json");
  window->setNextPresetFile(file);
  window->action("save-preset")->trigger();
  const Preset saved = loadPreset(file.toStdString());
  QCOMPARE(saved.name, std::string("pair"));
  QCOMPARE(saved.tufts.size(), std::size_t(2));
  QCOMPARE(saved.fills.size(), std::size_t(1));
  QCOMPARE(saved.fills[0].mW, 12);

  const Project before = document->project();
  const int steps = document->undoStack()->count();
  window->setNextPresetFile(file);
  window->action("insert-preset")->trigger();
  const Project after = document->project();
  QVERIFY(after == tuft::insertPreset(before, saved, *document->head().surface).project);
  QCOMPARE(after.tufts.size(), std::size_t(4));
  QCOMPARE(after.fills.size(), std::size_t(2));
  const Fill& copy = after.fills[1];
  QCOMPARE(copy.id, made.id + 1);
  QCOMPARE(copy.start, 3);
  QCOMPARE(copy.end, 4);
  QCOMPARE(copy.mW, 12);
  QCOMPARE(copy.name, made.name);
  QCOMPARE(window->tools()->selection(), (Selection{Selection::Kind::Fill, copy.id}));
  QCOMPARE(document->generatedTufts(copy.id).size(), document->generatedTufts(made.id).size());
  QCOMPARE(window->statusText(),
           QString("Inserted 2 tuft(s) and 1 fill(s) from pair.tuft-preset.json"));
  QCOMPARE(document->undoStack()->count(), steps + 1);
  window->action("undo")->trigger();
  QVERIFY(document->project() == before);
  window->action("redo")->trigger();
  QVERIFY(document->project() == after);
}

// File > Insert Sample offers every bundled sample; the anime bob inserted into an empty
// project is the sample's tufts and fills (the same head: to rounding), one undo step.
void PresetsTest::insertSampleFromTheFileMenu() {
  auto window = makeWindow();
  Document* document = window->document();
  QMenu* menu = window->findChild<QMenu*>("insert-sample-menu");
  QVERIFY(menu);
  QCOMPARE(menu->actions().size(), bundledSamples().size());
  QVERIFY(bundledSamples().size() >= 17);
  QCOMPARE(menu->actions().front()->text(), QString("anime-bob-rig"));
  QAction* bob = window->action("insert-sample-anime-bob");
  QVERIFY(bob && menu->actions().contains(bob));

  const Project empty = document->project();
  bob->trigger();
  QCOMPARE(window->lastError(), QString());
  const std::string path = tuft::vtk::dataDirectory() + "/samples/anime-bob.tuft.json";
  const Project sample = loadProject(path);
  const HeadSurface& head = *document->head().surface;
  const Project inserted = document->project();
  QVERIFY(inserted == tuft::insertPreset(empty, presetFromProject(sample, head), head).project);
  QCOMPARE(inserted.tufts.size(), sample.tufts.size());
  QCOMPARE(inserted.fills.size(), sample.fills.size());
  for (std::size_t i = 0; i < sample.fills.size(); ++i) {
    QCOMPARE(inserted.fills[i].start, sample.fills[i].start);
    QCOMPARE(inserted.fills[i].end, sample.fills[i].end);
  }
  const double moved = largestPointDistance(inserted.tufts, sample.tufts);
  QVERIFY2(moved >= 0 && moved < 1e-9, qPrintable(QString::number(moved)));
  QCOMPARE(document->undoStack()->count(), 1);
  QCOMPARE(document->undoStack()->undoText(), QString("Insert sample"));
  window->action("undo")->trigger();
  QVERIFY(document->project() == empty);
  window->action("redo")->trigger();
  QVERIFY(document->project() == inserted);
}

// Nothing selected, a missing file, a project picked for a preset: each said in words, the
// project and its history untouched, no file written.
void PresetsTest::badPresetsAreReported() {
  auto window = makeWindow();
  Document* document = window->document();
  const QString file = temp_.filePath("none.tuft-preset.json");
  window->setNextPresetFile(file);
  window->action("save-preset")->trigger();
  QCOMPARE(window->lastError(), QString("Select a tuft or a fill to save as a preset"));
  QVERIFY(!QFileInfo::exists(file));

  window->setNextPresetFile(file);
  window->action("insert-preset")->trigger();
  QCOMPARE(window->lastError(), file + ": no such file");

  const QString project = temp_.filePath("project.tuft.json");
  QVERIFY(QFile::copy(
      QString::fromStdString(tuft::vtk::dataDirectory() + "/samples/fig9.tuft.json"), project));
  window->setNextPresetFile(project);
  window->action("insert-preset")->trigger();
  QCOMPARE(window->lastError(),
           project + ": format: expected \"tuft-preset\", got \"tuft-project\" (a project file: "
                     "open it, or insert it with Insert Sample)");
  // A cancelled dialog does nothing.
  window->setNextPresetFile("");
  window->action("insert-preset")->trigger();
  QVERIFY(document->project().tufts.empty());
  QCOMPARE(document->undoStack()->count(), 0);
}

std::unique_ptr<QObject> tuft::modeler::testing::makePresetsTest() {
  return std::make_unique<PresetsTest>();
}

#include "test_modeler_presets.moc"
