//! \file mainwindow_presets.cpp
//! Presets (tuft/presets.h, docs/modeler.md "Presets"): File > Save Selection as Preset...,
//! Insert Preset... and the Insert Sample menu of the bundled samples. Each insertion is one
//! undo step made by tuft::insertPreset; the window only picks the tufts and the file.

#include "mainwindow.h"

#include "document.h"

#include "tuft/error.h"
#include "tuft/presets.h"
#include "tuft/vtk/head_io.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>

#include <cstring>

namespace tuft::modeler {

namespace {

constexpr const char* kPresetSuffix = ".tuft-preset.json";

// "pair" for ".../pair.tuft-preset.json", the base name of other files.
QString presetName(const QString& path) {
  QString name = QFileInfo(path).fileName();
  if (!name.endsWith(kPresetSuffix)) return QFileInfo(path).completeBaseName();
  name.chop(static_cast<int>(std::strlen(kPresetSuffix)));
  return name;
}

QString insertedText(const PresetInsertion& made, const QString& what) {
  const int tufts = static_cast<int>(made.tufts.size());
  const int fills = static_cast<int>(made.fills.size());
  return fills ? QObject::tr("Inserted %1 tuft(s) and %2 fill(s) from %3")
                     .arg(tufts)
                     .arg(fills)
                     .arg(what)
               : QObject::tr("Inserted %1 tuft(s) from %2").arg(tufts).arg(what);
}

} // namespace

QStringList bundledSamples() {
  const QDir folder(QString::fromStdString(vtk::dataDirectory() + "/samples"));
  QStringList paths;
  for (const QString& name : folder.entryList({"*.tuft.json"}, QDir::Files, QDir::Name))
    paths << folder.absoluteFilePath(name);
  return paths;
}

void MainWindow::buildPresets() {
  auto add = [this](const QString& name, const QString& text, const std::function<void()>& run) {
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    connect(a, &QAction::triggered, this, [run] { run(); });
    actions_.push_back(a);
    return a;
  };
  QAction* save = add("save-preset", tr("Save Selection as &Preset..."), [this] {
    const QString path = presetFileName(true);
    if (!path.isEmpty()) saveSelectionAsPreset(path);
  });
  save->setStatusTip(tr("Save the selected tuft, or the selected fill with its two tufts, as a "
                        "preset file"));
  QAction* insert = add("insert-preset", tr("Insert Pr&eset..."), [this] {
    const QString path = presetFileName(false);
    if (!path.isEmpty()) insertPresetFile(path);
  });
  insert->setStatusTip(tr("Insert the tufts and fills of a preset file, fitted to this head"));

  // In the File menu, after Save As.
  QMenu* file = menuBar()->actions().isEmpty() ? nullptr : menuBar()->actions().first()->menu();
  if (!file) return;
  QAction* before = action("import-head");
  auto* samples = new QMenu(tr("Insert Sa&mple"), this);
  samples->setObjectName("insert-sample-menu");
  for (const QString& path : bundledSamples()) {
    QString name = QFileInfo(path).fileName();
    name.chop(int(std::strlen(".tuft.json")));
    QAction* a = add("insert-sample-" + name, name, [this, path] { insertSample(path); });
    a->setStatusTip(tr("Insert every tuft and fill of the sample %1").arg(name));
    samples->addAction(a);
  }
  file->insertAction(before, save);
  file->insertAction(before, insert);
  file->insertMenu(before, samples);
  file->insertSeparator(before);
}

QString MainWindow::presetFileName(bool save) {
  if (!nextPresetFile_.isNull()) {
    const QString path = nextPresetFile_;
    nextPresetFile_ = QString();
    return path;
  }
  const QString filter = tr("Tuft presets (*.tuft-preset.json);;All files (*)");
  const QString folder =
      document_->path().isEmpty() ? QString() : QFileInfo(document_->path()).absolutePath();
  if (!save) return QFileDialog::getOpenFileName(this, tr("Insert preset"), folder, filter);
  QString path = QFileDialog::getSaveFileName(
      this, tr("Save selection as preset"),
      QDir(folder).filePath(QString("preset") + kPresetSuffix), filter);
  if (!path.isEmpty() && !QFileInfo(path).fileName().contains('.')) path += kPresetSuffix;
  return path;
}

std::vector<std::int32_t> MainWindow::presetSelection() const {
  const Selection s = tools_->selection();
  const Project& project = document_->project();
  // Several selected tufts go with every fill between two of them (makePreset).
  if (tools_->selectedTufts().size() > 1) return tools_->selectedTufts();
  if (s.kind == Selection::Kind::Tuft && project.findTuft(s.id)) return {s.id};
  if (s.kind == Selection::Kind::Fill)
    if (const Fill* fill = project.findFill(s.id)) return {fill->start, fill->end};
  return {};
}

bool MainWindow::saveSelectionAsPreset(const QString& path) {
  const QString title = tr("Save preset");
  const std::vector<std::int32_t> ids = presetSelection();
  if (ids.empty()) {
    const Selection s = tools_->selection();
    reportError(title, s.kind == Selection::Kind::Tuft
                           ? tr("Generated tufts belong to their fill: select the fill to save "
                                "it with its two tufts")
                           : tr("Select a tuft or a fill to save as a preset"));
    return false;
  }
  try {
    const Preset preset = makePreset(document_->project(), ids, *document_->head().surface,
                                     presetName(path).toStdString());
    savePreset(preset, path.toStdString());
    showStatus(tr("Saved %1 tuft(s) and %2 fill(s) as %3")
                   .arg(preset.tufts.size())
                   .arg(preset.fills.size())
                   .arg(QFileInfo(path).fileName()));
    return true;
  } catch (const tuft::Error& e) {
    reportError(title, QString::fromStdString(e.what()));
    return false;
  }
}

bool MainWindow::insertPreset(const Preset& preset, const QString& text, const QString& what) {
  PresetInsertion made;
  if (!applyChange(text, [&] {
        made = tuft::insertPreset(document_->project(), preset, *document_->head().surface);
        return made.project;
      }))
    return false;
  if (!made.fills.empty())
    tools_->select({Selection::Kind::Fill, made.fills.front()});
  else if (!made.tufts.empty())
    tools_->select({Selection::Kind::Tuft, made.tufts.front()});
  showStatus(insertedText(made, what));
  return true;
}

bool MainWindow::insertPresetFile(const QString& path) {
  try {
    return insertPreset(loadPreset(path.toStdString()), tr("Insert preset"),
                        QFileInfo(path).fileName());
  } catch (const tuft::Error& e) {
    reportError(tr("Insert preset"), QString::fromStdString(e.what()));
    return false;
  }
}

bool MainWindow::insertSample(const QString& path) {
  try {
    // The sample on its own head, measured there, fitted to this one.
    const Project sample = loadProject(path.toStdString());
    const HeadSurface head(vtk::loadHead(sample.head, projectFolder(path)));
    return insertPreset(presetFromProject(sample, head), tr("Insert sample"),
                        QFileInfo(path).fileName());
  } catch (const tuft::Error& e) {
    reportError(tr("Insert sample"), QString::fromStdString(e.what()));
    return false;
  }
}

} // namespace tuft::modeler
