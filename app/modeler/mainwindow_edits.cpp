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
#include "tuft/groups.h"
#include "tuft/keep_outside.h"
#include "tuft/selection_edits.h"
#include "tuft/symmetry.h"

#include <QLabel>

#include <algorithm>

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
                                  const std::function<void(Tuft&)>& edit, bool allSelected) {
  const Selection s = tools_->selection();
  const Project& project = document_->project();
  if (s.kind != Selection::Kind::Tuft || !project.findTuft(s.id)) return;
  std::vector<std::int32_t> ids{s.id};
  if (allSelected && tools_->selectedTufts().size() > 1)
    ids = oneOfEachTwin(tools_->selectedTufts());
  for (const std::int32_t id : ids)
    if (isTuftLocked(project, id)) {
      reportError(text, tr("Tuft %1 is in a locked group: unlock the group to edit it").arg(id));
      updatePanels();
      return;
    }
  // The steps of one slider drag (or one spin box edit) are one undo step.
  const QString key = property.isEmpty()
                          ? QString()
                          : QString("tuft:%1:%2:%3").arg(s.id).arg(property).arg(editSession_);
  if (ids.size() == 1) {
    applyChange(
        text, [&] { return withTwinFollowing(editTuft(project, s.id, edit), s.id); }, key);
    return;
  }
  applyChange(
      text, [&] { return withTwinsFollowing(editTufts(project, ids, edit), ids); }, key);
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
  // With Symmetry on, the fill between the twins of its ends (New Fill made it) takes the same
  // values, mirrored; it keeps its own id and name. Ends moved to tufts without twins leave it.
  const std::int32_t mirror = tools_->symmetry() ? mirrorFillOf(document_->project(), id) : 0;
  applyChange(
      tr("Change fill"),
      [&] {
        Project changed = updateFill(document_->project(), edited);
        if (!mirror || !twinOf(changed, edited.start) || !twinOf(changed, edited.end))
          return changed;
        Fill twin = mirroredFill(changed, edited);
        const Fill* own = changed.findFill(mirror);
        twin.id = own->id;
        twin.name = own->name;
        return updateFill(changed, twin);
      },
      key);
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
  // With Symmetry on, a fill between two tufts that have twins gets its mirror image between
  // the twins in the same step: the same densities the other way round the head (a mirror
  // turns counter-clockwise into clockwise), unless the twins are its own two ends the other
  // way about (the mirrored fill would be itself).
  const bool mirrored = tools_->symmetry() && hasMirrorFill(project, fill);
  EditResult made;
  std::int32_t mirrorId = 0;
  if (!applyChange(tr("New fill"), [&] {
        made = addFill(project, fill);
        if (!mirrored) return made.project;
        Fill twin = mirroredFill(made.project, fill);
        twin.id = 0; // the next free one
        const EditResult second = addFill(made.project, twin);
        mirrorId = second.id;
        return second.project;
      }))
    return false;
  tools_->select({Selection::Kind::Fill, made.id});
  if (mirrorId)
    showStatus(tr("Fill %1 made %2 tufts, and its mirror image fill %3 between the twins")
                   .arg(made.id)
                   .arg(document_->generatedTufts(made.id).size())
                   .arg(mirrorId));
  else
    showStatus(
        tr("Fill %1 made %2 tufts").arg(made.id).arg(document_->generatedTufts(made.id).size()));
  return true;
}

bool MainWindow::deleteSelection() {
  const Selection s = tools_->selection();
  const Project& project = document_->project();
  if (s.kind == Selection::Kind::Fill && project.findFill(s.id)) {
    // With Symmetry on, the fill between the twins goes too.
    const std::int32_t mirror = tools_->symmetry() ? mirrorFillOf(project, s.id) : 0;
    if (!applyChange(tr("Delete fill"), [&] {
          const Project without = deleteFill(project, s.id);
          return mirror ? deleteFill(without, mirror) : without;
        }))
      return false;
    tools_->select({});
    showStatus(mirror ? tr("Fill %1 and its mirror image fill %2 deleted").arg(s.id).arg(mirror)
                      : tr("Fill %1 deleted").arg(s.id));
    return true;
  }
  if (tools_->selectedTufts().size() > 1) {
    const std::vector<std::int32_t> ids = editableSelection(tr("Delete"));
    if (ids.empty()) return false;
    // With symmetry on, the twins go with them.
    std::vector<std::int32_t> all = ids;
    if (tools_->symmetry())
      for (const std::int32_t id : ids)
        if (const std::int32_t twin = twinOf(project, id);
            twin && std::find(all.begin(), all.end(), twin) == all.end())
          all.push_back(twin);
    EditResult deleted;
    if (!applyChange(tr("Delete %1 tufts").arg(all.size()), [&] {
          refuseLockedTwins(ids);
          deleted = deleteTufts(project, all);
          return deleted.project;
        }))
      return false;
    tools_->select({});
    const auto removedFills = static_cast<int>(deleted.removedFills.size());
    showStatus(removedFills ? tr("%1 tufts deleted, with the %2 fill(s) that used them")
                                  .arg(all.size())
                                  .arg(removedFills)
                            : tr("%1 tufts deleted").arg(all.size()));
    return true;
  }
  if (s.kind != Selection::Kind::Tuft || !project.findTuft(s.id)) {
    reportError(tr("Delete"),
                s.kind == Selection::Kind::Tuft
                    ? tr("Generated tufts belong to their fill: delete or bake the fill")
                    : tr("Select a tuft or a fill to delete"));
    return false;
  }
  if (isTuftLocked(project, s.id)) {
    reportError(tr("Delete"),
                tr("Tuft %1 is in a locked group: unlock the group to delete it").arg(s.id));
    return false;
  }
  EditResult deleted;
  // With symmetry on, its twin goes in the same step (mainwindow_symmetry.cpp).
  const std::int32_t twin = tools_->symmetry() ? twinOf(project, s.id) : 0;
  if (!applyChange(tr("Delete tuft"), [&] {
        refuseLockedTwins({s.id});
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
  // Every selected tuft; with Symmetry on, a duplicate of a tuft with a twin gets its own twin
  // (the mirror image of the duplicate), so that the pair stays symmetric. Mirror makes twins
  // of its own: a mirrored copy is not mirrored again.
  const std::vector<std::int32_t> ids = tools_->selectedTufts().size() > 1
                                            ? tools_->selectedTufts()
                                            : std::vector<std::int32_t>{s.id};
  const bool twins = tools_->symmetry() && edit == &duplicateTuft;
  const std::vector<std::int32_t> sources = twins ? oneOfEachTwin(ids) : ids;
  std::vector<std::int32_t> made;
  const HeadSurface& head = *document_->head().surface;
  if (!applyChange(sources.size() > 1 ? tr("%1 (%2 tufts)").arg(text).arg(sources.size()) : text,
                   [&] {
                     made.clear();
                     Project project = document_->project();
                     for (const std::int32_t id : sources) {
                       EditResult one = edit(project, id, head);
                       made.push_back(one.id);
                       project = std::move(one.project);
                       if (twins && twinOf(project, id)) {
                         EditResult twin = addTwin(project, one.id, head);
                         made.push_back(twin.id);
                         project = std::move(twin.project);
                       }
                     }
                     return project;
                   }))
    return false;
  if (made.size() == 1)
    tools_->select({Selection::Kind::Tuft, made.front()});
  else
    tools_->selectTufts(made, made.front());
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
