//! \file mainwindow_edits.cpp
//! The main window's edits of the selection. Each is one undo step made by a function of
//! tuft/edits.h; the window only says what was selected and shows what came out.

#include "mainwindow.h"

#include "document.h"
#include "fillpreview.h"
#include "panels.h"
#include "progress.h"

#include "tuft/edits.h"
#include "tuft/error.h"
#include "tuft/keep_outside.h"
#include "tuft/symmetry.h"

#include <QLabel>

namespace tuft::modeler {

bool MainWindow::applyChange(const QString& text, const std::function<Project()>& edit,
                             const QString& mergeKey) {
  try {
    const Project after = edit();
    if (after == document_->project()) return true;
    document_->change(text, after, mergeKey);
    return true;
  } catch (const tuft::Error& e) {
    reportError(text, QString::fromStdString(e.what()));
    // The panels show the refused value: put the document's back.
    updatePanels();
    return false;
  }
}

void MainWindow::editSelectedTuft(const QString& text, const QString& property,
                                  const std::function<void(Tuft&)>& edit) {
  const Selection s = tools_->selection();
  if (s.kind != Selection::Kind::Tuft || !document_->project().findTuft(s.id)) return;
  // The steps of one slider drag (or one spin box edit) are one undo step.
  const QString key = property.isEmpty()
                          ? QString()
                          : QString("tuft:%1:%2:%3").arg(s.id).arg(property).arg(editSession_);
  applyChange(
      text, [&] { return withTwinFollowing(editTuft(document_->project(), s.id, edit), s.id); },
      key);
}

void MainWindow::editSelectedFill(const QString& control) {
  const std::int32_t id = selectedFillId();
  const Fill* current = id ? document_->project().findFill(id) : nullptr;
  if (!current) return;
  const Fill values = fillPanel_->values();
  Fill edited = *current;
  edited.start = values.start;
  edited.end = values.end;
  edited.mW = values.mW;
  edited.mU = values.mU;
  edited.mD = values.mD;
  edited.random = values.random;
  edited.seed = values.seed;
  edited.resample = values.resample;
  edited.followScalp = values.followScalp;
  edited.direction = values.direction;
  // The margin box rounds to its decimals: the fill's own margin stays unless it was edited.
  if (control == "outsideMargin" ||
      values.keepOutside.has_value() != current->keepOutside.has_value())
    edited.keepOutside = values.keepOutside;
  // Start and End made the same tuft on the way to other ends: the ends wait for the next
  // choice or for Go once around (mainwindow_fill.cpp), the other values are edited.
  if (unconfirmedFullCircle(*current, values)) {
    edited.start = current->start;
    edited.end = current->end;
  }
  if (const QString refused = fillRefusal(document_->project(), *document_->head().surface, edited);
      !refused.isEmpty()) {
    reportError(tr("Change fill"), refused);
    updatePanels(); // the panel shows the refused value: put the fill's back
    return;
  }
  // Only the steps of one slider drag or spin box edit merge into one undo step; a tick or a
  // choice is a step of its own.
  const QString key = control.isEmpty()
                          ? QString()
                          : QString("fill:%1:%2:%3").arg(id).arg(control).arg(editSession_);
  applyChange(
      tr("Change fill"), [&] { return updateFill(document_->project(), edited); }, key);
}

bool MainWindow::createFill(const Fill& values) {
  const Project& project = document_->project();
  if (!project.findTuft(values.start) || !project.findTuft(values.end)) {
    reportError(tr("New fill"), tr("Choose a start and an end tuft for the fill first"));
    return false;
  }
  // Refused in the panel's words (Start, End, Resample), not the file format's.
  if (const QString refused = fillRefusal(project, *document_->head().surface, values);
      !refused.isEmpty()) {
    reportError(tr("New fill"), refused);
    return false;
  }
  // New fills keep their tufts outside the head (docs/modeler.md).
  Fill fill = values;
  if (!fill.keepOutside) fill.keepOutside = kDefaultOutsideMargin;
  EditResult made;
  if (!applyChange(tr("New fill"), [&] {
        made = addFill(project, fill);
        return made.project;
      }))
    return false;
  tools_->select({Selection::Kind::Fill, made.id});
  showStatus(
      tr("Fill %1 made %2 tufts").arg(made.id).arg(document_->generatedTufts(made.id).size()));
  return true;
}

bool MainWindow::deleteSelection() {
  const Selection s = tools_->selection();
  const Project& project = document_->project();
  if (s.kind == Selection::Kind::Fill && project.findFill(s.id)) {
    if (!applyChange(tr("Delete fill"), [&] { return deleteFill(project, s.id); })) return false;
    tools_->select({});
    showStatus(tr("Fill %1 deleted").arg(s.id));
    return true;
  }
  if (s.kind != Selection::Kind::Tuft || !project.findTuft(s.id)) {
    reportError(tr("Delete"),
                s.kind == Selection::Kind::Tuft
                    ? tr("Generated tufts belong to their fill: delete or bake the fill")
                    : tr("Select a tuft or a fill to delete"));
    return false;
  }
  EditResult deleted;
  // With symmetry on, its twin goes in the same step (mainwindow_symmetry.cpp).
  const std::int32_t twin = tools_->symmetry() ? twinOf(project, s.id) : 0;
  if (!applyChange(tr("Delete tuft"), [&] {
        deleted = twin ? deleteWithTwin(project, s.id) : deleteTuft(project, s.id);
        return deleted.project;
      }))
    return false;
  tools_->select({});
  const auto removedFills = static_cast<int>(deleted.removedFills.size());
  if (twin)
    showStatus(removedFills ? tr("Tuft %1 and its twin %2 deleted, with the %3 fill(s) that used "
                                 "them")
                                  .arg(s.id)
                                  .arg(twin)
                                  .arg(removedFills)
                            : tr("Tuft %1 and its twin %2 deleted").arg(s.id).arg(twin));
  else
    showStatus(
        removedFills
            ? tr("Tuft %1 deleted, with the %2 fill(s) that used it").arg(s.id).arg(removedFills)
            : tr("Tuft %1 deleted").arg(s.id));
  return true;
}

bool MainWindow::duplicateSelection() {
  return addDerivedTuft(tr("Duplicate"), tr("Duplicate tuft"), duplicateTuft);
}

bool MainWindow::mirrorSelection() {
  return addDerivedTuft(tr("Mirror"), tr("Mirror tuft"), mirrorTuft);
}

bool MainWindow::addDerivedTuft(const QString& title, const QString& text,
                                EditResult (*edit)(const Project&, std::int32_t,
                                                   const HeadSurface&)) {
  const Selection s = tools_->selection();
  if (s.kind != Selection::Kind::Tuft || !document_->project().findTuft(s.id)) {
    reportError(title, tr("Select a drawn tuft first"));
    return false;
  }
  EditResult made;
  if (!applyChange(text, [&] {
        made = edit(document_->project(), s.id, *document_->head().surface);
        return made.project;
      }))
    return false;
  tools_->select({Selection::Kind::Tuft, made.id});
  return true;
}

bool MainWindow::bakeSelectedFill() {
  const std::int32_t id = selectedFillId();
  if (id == 0) {
    reportError(tr("Bake"), tr("Select a fill to bake"));
    return false;
  }
  return bakeWithProgress(tr("Bake fill"), [this, id] {
    return bakeFill(document_->project(), id, *document_->head().surface);
  });
}

bool MainWindow::bakeAllFills() {
  if (document_->project().fills.empty()) {
    reportError(tr("Bake"), tr("The hairstyle has no fills to bake"));
    return false;
  }
  return bakeWithProgress(tr("Bake all fills"), [this] {
    return tuft::bakeAllFills(document_->project(), *document_->head().surface);
  });
}

bool MainWindow::bakeWithProgress(const QString& text, const std::function<Project()>& bake) {
  std::unique_ptr<DocumentState> built;
  try {
    runWithProgress(this, tr("Baking..."), [&] {
      built = Document::build(bake(), projectFolder(document_->path()), document_->state());
    });
  } catch (const tuft::Error& e) {
    reportError(text, QString::fromStdString(e.what()));
    return false;
  }
  document_->change(text, std::move(built));
  tools_->select({});
  return true;
}

} // namespace tuft::modeler
