//! \file mainwindow_files.cpp
//! The main window's project files: new, open, save, a head import, hair export, screenshots,
//! the recovery file, and the question before unsaved changes are dropped.

#include "mainwindow.h"

#include "document.h"
#include "hairview.h"
#include "progress.h"
#include "recovery.h"

#include "tuft/error.h"
#include "tuft/vtk/render.h"
#include "tuft/vtk/writers.h"

#include <QCloseEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QStatusBar>

namespace tuft::modeler {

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
  document_->adopt(std::move(built), QFileInfo(path).absoluteFilePath());
  view_->resetView();
  view_->scheduleRender();
  statusLabel_->setText(tr("Opened %1").arg(path));
  return true;
}

bool MainWindow::saveProjectAs(const QString& path) {
  QString target = path;
  if (!target.endsWith(".json", Qt::CaseInsensitive)) target += ".tuft.json";
  try {
    document_->save(QFileInfo(target).absoluteFilePath());
  } catch (const tuft::Error& e) {
    reportError(tr("Save"), QString::fromStdString(e.what()));
    return false;
  }
  if (recovery_) recovery_->discard();
  recoveryDirty_ = false;
  statusBar()->showMessage(tr("Saved %1").arg(target), 5000);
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
  try {
    runWithProgress(this, tr("Exporting %1...").arg(QFileInfo(path).fileName()), [&] {
      written = vtk::writeHair(document_->mesh(), path.toStdString(), document_->project().name);
    });
  } catch (const tuft::Error& e) {
    reportError(tr("Export hair"), QString::fromStdString(e.what()));
    return false;
  }
  QStringList names;
  for (const std::string& file : written)
    names << QFileInfo(QString::fromStdString(file)).fileName();
  statusBar()->showMessage(tr("Exported %1").arg(names.join(tr(" and "))), 5000);
  return true;
}

bool MainWindow::saveScreenshot(const QString& path) {
  try {
    vtk::writePng(view_->capture(), path.toStdString());
  } catch (const tuft::Error& e) {
    reportError(tr("Screenshot"), QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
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
  statusLabel_->setText(tr("Recovered the unsaved changes; save them to keep them"));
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
  const auto answer = QMessageBox::question(
      this, tr("Unsaved changes"), tr("The hairstyle has unsaved changes. Save them first?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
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
