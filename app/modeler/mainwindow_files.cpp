//! \file mainwindow_files.cpp
//! The main window's project files: new, open, save, a head import, hair export, screenshots,
//! the recovery file, and the question before unsaved changes are dropped.

#include "mainwindow.h"

#include "commands.h"
#include "document.h"
#include "hairview.h"
#include "progress.h"
#include "recovery.h"

#include "tuft/atomic_file.h"
#include "tuft/error.h"
#include "tuft/vtk/head_io.h"
#include "tuft/vtk/render.h"
#include "tuft/vtk/scene_export.h"
#include "tuft/vtk/scene_rig.h"
#include "tuft/vtk/writers.h"

#include <QCloseEvent>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QStatusBar>
#include <QUndoStack>

#include <map>
#include <optional>

namespace tuft::modeler {

namespace {

// Declares the files the document reads to the one output layer (tuft/atomic_file.h), so that
// no export or save replaces one of them, whatever link or spelling names it
// (docs/reliability.md, "Outputs"): the head's own file (absolute in memory, see document.h)
// or a bundled head's mesh and its description, and with `project` the project file too
// (Save replaces that one on purpose; an export or a screenshot must not). Baking keeps the
// head, so a baked project reads the same files. The heads of the undo history are the
// document's too: those still loaded (recentHeads) are what an undo shows, and a step's head
// that is no longer loaded is read again when it is undone or redone, so replacing one would
// leave the history pointing at hair or a picture.
void declareInputs(CommandInputs& inputs, const Document& document, bool project) {
  // The head's path is absolute in memory, in the history too; the current head is declared
  // first, so that a refusal over it names it "the head".
  vtk::declareHeadFiles(inputs, document.project().head, std::string());
  const auto declareHistoryHead = [&inputs](const HeadReference& head) {
    if (head.path.empty())
      vtk::declareHeadFiles(inputs, head, std::string()); // a bundled head's files
    else
      inputs.add(head.path, "a head of the undo history");
  };
  for (const auto& head : document.state()->recentHeads) declareHistoryHead(head->reference);
  const QUndoStack* undo = document.undoStack();
  for (int i = 0; i < undo->count(); ++i)
    if (const auto* step = dynamic_cast<const ProjectCommand*>(undo->command(i))) {
      declareHistoryHead(step->before().head);
      declareHistoryHead(step->after().head);
    }
  if (project && !document.path().isEmpty())
    inputs.add(document.path().toStdString(), "the project");
}

// A failed write in the window's words: the writer's reason, and for a refused output (a file
// the document reads, a folder, a device) that nothing was written, so nothing is lost.
QString writeFailure(const tuft::Error& e) {
  const QString reason = QString::fromStdString(e.what());
  if (!dynamic_cast<const RefusedOutput*>(&e)) return reason;
  return QObject::tr("%1. Nothing was written and nothing was replaced: choose another file "
                     "name.")
      .arg(reason);
}

// What a rigged export writes (docs/rig.md, "Export"; docs/modeler.md, "Export"): a project
// whose settings have a rig is exported with its joints and skins into .gltf, .glb and .fbx,
// as `tuft export` does; one whose settings have spring-bone parameters (the Swing dock sets
// them) gets the VRMC_springBone extension too, and so the rig, into .gltf and .glb, as
// `tuft export --spring-bones` writes it. Nothing otherwise: the plain export.
struct RigExport {
  bool springBones = false;
};

std::optional<RigExport> rigExportFor(const Project& project, const std::string& path) {
  const std::optional<vtk::SceneFormat> format = vtk::sceneFormatFor(path);
  if (!format) return std::nullopt;
  const bool springBones = project.settings.spring.has_value() && *format != vtk::SceneFormat::Fbx;
  if (!project.settings.rig && !springBones) return std::nullopt;
  return RigExport{springBones};
}

// The file options of `tuft export` (app/cli/commands.cpp, runExport) without --with-head: the
// project's name, each tuft's name as its glTF/FBX node name, and the rig.
vtk::HairFileOptions rigExportOptions(const Project& project, const Hairstyle& hairstyle,
                                      const HairMesh& mesh, const vtk::SceneRig& rig) {
  vtk::HairFileOptions file;
  file.projectName = project.name;
  file.rig = &rig;
  std::map<std::int32_t, std::string> names;
  for (const Tuft& tuft : hairstyle.tufts) names[tuft.id] = tuft.name;
  for (const TuftRange& range : mesh.tufts) file.tuftNames.push_back(names[range.tuftId]);
  return file;
}

} // namespace

bool isBundledSample(const QString& path) {
  const QString samples =
      QDir(QString::fromStdString(vtk::dataDirectory() + "/samples")).canonicalPath();
  const QString file = QFileInfo(path).canonicalFilePath();
  return !samples.isEmpty() && !file.isEmpty() && file.startsWith(samples + "/");
}

QString notAProjectFile(const QString& path) {
  QFile file(path);
  // An unreadable or missing file: the reader's own message names it.
  if (!file.open(QIODevice::ReadOnly)) return {};
  const QByteArray head = file.read(512);
  const QString name = QFileInfo(path).fileName();
  if (const auto foreign = tuft::recogniseForeignFile(head.toStdString())) {
    // The head formats are read by File > Import Head.
    const QString what = QString::fromStdString(foreign->what);
    return QObject::tr("%1 is %2, not a tuft project (a .tuft.json file)")
        .arg(name, foreign->mesh ? QObject::tr("%1 (import it with File > Import Head)").arg(what)
                                 : what);
  }
  // A project is one JSON object: its first character that is not white space is "{".
  const QByteArray text = head.trimmed();
  if (head.isEmpty()) return QObject::tr("%1 is empty, not a tuft project").arg(name);
  if (!text.isEmpty() && text.front() != '{') {
    const bool binary = head.contains('\0');
    return QObject::tr("%1 is not a tuft project (a .tuft.json file): it is %2")
        .arg(name, binary ? QObject::tr("a binary file")
                          : QObject::tr("text that is not a JSON object (it does not start "
                                        "with \"{\")"));
  }
  return {};
}

bool MainWindow::newProject() {
  std::unique_ptr<DocumentState> built;
  try {
    runWithProgress(this, tr("Loading the head..."), [&] {
      built = Document::build(Document::emptyProject(), "", document_->state());
    });
  } catch (const tuft::Error& e) {
    reportError(tr("New project"), QString::fromStdString(e.what()));
    return false;
  }
  tools_->setTool(Tool::Select);
  tools_->select({});
  document_->adopt(std::move(built), QString());
  view_->resetView();
  view_->scheduleRender();
  return true;
}

bool MainWindow::openProject(const QString& path) {
  // A picture, a head mesh or another file that is no project would only get the JSON
  // parser's complaint about its first byte: say what it is instead.
  const QString notProject = notAProjectFile(path);
  if (!notProject.isEmpty()) {
    reportError(tr("Open"), notProject);
    return false;
  }
  std::unique_ptr<DocumentState> built;
  try {
    runWithProgress(this, tr("Opening %1...").arg(QFileInfo(path).fileName()),
                    [&] { built = Document::read(path.toStdString()); });
  } catch (const tuft::Error& e) {
    reportError(tr("Open"), QString::fromStdString(e.what()));
    return false;
  }
  tools_->setTool(Tool::Select);
  tools_->select({});
  // A bundled sample opens as an untitled copy: Save asks where to put it, so that the
  // sample itself is never overwritten.
  const bool sample = isBundledSample(path);
  document_->adopt(std::move(built), sample ? QString() : QFileInfo(path).absoluteFilePath());
  view_->resetView();
  view_->scheduleRender();
  showStatus(sample ? tr("Opened the sample %1 as an untitled copy: Save asks where to keep it")
                          .arg(QFileInfo(path).fileName())
                    : tr("Opened %1").arg(path));
  return true;
}

bool MainWindow::saveProjectAs(const QString& path) {
  QString target = path;
  if (!target.endsWith(".json", Qt::CaseInsensitive)) target += ".tuft.json";
  try {
    CommandInputs inputs;
    declareInputs(inputs, *document_, false);
    document_->save(QFileInfo(target).absoluteFilePath());
  } catch (const tuft::Error& e) {
    reportError(tr("Save"), writeFailure(e));
    return false;
  }
  if (recovery_) recovery_->discard();
  recoveryDirty_ = false;
  showStatus(tr("Saved %1").arg(target));
  return true;
}

bool MainWindow::save() {
  if (document_->path().isEmpty()) {
    saveAsDialog();
    return !document_->isModified();
  }
  return saveProjectAs(document_->path());
}

bool MainWindow::importHead(const QString& path, const QString& up, const QString& front) {
  Project project = document_->project();
  HeadReference head;
  head.builtin.clear();
  head.path = QFileInfo(path).absoluteFilePath().toStdString();
  head.up = up.toStdString();
  head.front = front.toStdString();
  project.head = head;
  std::unique_ptr<DocumentState> built;
  try {
    runWithProgress(this, tr("Importing %1...").arg(QFileInfo(path).fileName()), [&] {
      built = Document::build(project, projectFolder(document_->path()), document_->state());
    });
  } catch (const tuft::Error& e) {
    reportError(tr("Import head"), QString::fromStdString(e.what()));
    return false;
  }
  document_->change(tr("Import head"), std::move(built));
  view_->resetView();
  view_->scheduleRender();
  return true;
}

bool MainWindow::exportHair(const QString& path) {
  std::vector<std::string> written;
  const std::optional<RigExport> rig = rigExportFor(document_->project(), path.toStdString());
  try {
    CommandInputs inputs;
    declareInputs(inputs, *document_, true);
    runWithProgress(this, tr("Exporting %1...").arg(QFileInfo(path).fileName()), [&] {
      if (!rig) {
        written = vtk::writeHair(document_->mesh(), path.toStdString(), document_->project().name);
        return;
      }
      // Rigged, as `tuft export` writes it (docs/rig.md, "Export"): the same options.
      const HeadData& head = document_->head();
      const vtk::SceneRig sceneRig =
          vtk::buildSceneRig(document_->project(), document_->hairstyle(), document_->mesh(),
                             head.mesh, head.surface.get(), rig->springBones);
      const vtk::HairFileOptions options = rigExportOptions(
          document_->project(), document_->hairstyle(), document_->mesh(), sceneRig);
      written = vtk::writeHair(document_->mesh(), path.toStdString(), options);
    });
  } catch (const tuft::Error& e) {
    reportError(tr("Export hair"), writeFailure(e));
    return false;
  }
  QStringList names;
  for (const std::string& file : written)
    names << QFileInfo(QString::fromStdString(file)).fileName();
  QString status = tr("Exported %1").arg(names.join(tr(" and ")));
  if (rig) status += rig->springBones ? tr(", rigged with spring bones") : tr(", rigged");
  showStatus(status);
  return true;
}

bool MainWindow::saveScreenshot(const QString& path) {
  try {
    CommandInputs inputs;
    declareInputs(inputs, *document_, true);
    vtk::writePng(view_->capture(), path.toStdString());
  } catch (const tuft::Error& e) {
    reportError(tr("Screenshot"), writeFailure(e));
    return false;
  }
  showStatus(tr("Saved %1").arg(path));
  return true;
}

void MainWindow::offerRecovery() {
  if (!recovery_) return;
  const std::vector<RecoveryFile> orphans = recovery_->orphans();
  if (orphans.empty()) return;
  const RecoveryFile& file = orphans.front();
  const QString what = file.originalPath.isEmpty() ? tr("an unsaved project")
                                                   : QFileInfo(file.originalPath).fileName();
  const bool recover =
      !options_.interactive ||
      QMessageBox::question(this, tr("Recover unsaved changes"),
                            tr("The modeler did not exit cleanly. Recover the unsaved changes to "
                               "%1 from %2?")
                                .arg(what, file.written.toString(Qt::TextDate)),
                            QMessageBox::Yes | QMessageBox::No,
                            QMessageBox::Yes) == QMessageBox::Yes;
  if (!recover) {
    Recovery::remove(file);
    return;
  }
  try {
    const Project recovered = Recovery::read(file);
    const std::string recoveredFolder = projectFolder(file.path);
    // The saved file (when there is one) is the state before: undo goes back to it.
    std::unique_ptr<DocumentState> base;
    if (!file.originalPath.isEmpty() && QFileInfo::exists(file.originalPath))
      base = Document::read(file.originalPath.toStdString());
    else
      base = Document::build(Document::emptyProject(), "", nullptr);
    document_->adopt(std::move(base), file.originalPath);
    document_->change(tr("Recover unsaved changes"),
                      Document::build(recovered, recoveredFolder, document_->state()));
  } catch (const tuft::Error& e) {
    reportError(tr("Recover"), QString::fromStdString(e.what()));
    return;
  }
  Recovery::remove(file);
  view_->resetView();
  view_->scheduleRender();
  showStatus(tr("Recovered the unsaved changes; save them to keep them"));
}

void MainWindow::writeRecovery() {
  if (!recovery_ || !recoveryDirty_) return;
  recoveryDirty_ = false;
  if (!document_->isModified()) {
    recovery_->discard();
    return;
  }
  // Head paths relative to the recovery folder: the file must load like any project file.
  recovery_->write(document_->projectForFolder(recovery_->folder().toStdString()),
                   document_->path());
}

bool MainWindow::maybeDiscard() {
  if (!document_->isModified()) return true;
  if (!options_.interactive) return true;
  // Cancel is the default: an Enter pressed by habit neither overwrites a file nor loses work.
  const auto answer = QMessageBox::question(
      this, tr("Unsaved changes"), tr("The hairstyle has unsaved changes. Save them first?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return save();
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeDiscard()) {
    event->ignore();
    return;
  }
  if (recovery_) recovery_->discard();
  event->accept();
}

} // namespace tuft::modeler
