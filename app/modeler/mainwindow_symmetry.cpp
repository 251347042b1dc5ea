//! \file mainwindow_symmetry.cpp
//! Live symmetry (docs/modeler.md, "Symmetry"): the Symmetry toggle, which makes every edit of
//! a tuft reach its mirror twin in the same undo step (tuft/symmetry.h), and Unlink Twin.

#include "mainwindow.h"

#include "document.h"

#include "tuft/error.h"
#include "tuft/symmetry.h"

#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QToolBar>

namespace tuft::modeler {

void MainWindow::buildSymmetry() {
  auto* symmetry = new QAction(tr("S&ymmetry"), this);
  symmetry->setObjectName("symmetry");
  symmetry->setCheckable(true);
  symmetry->setShortcut(QKeySequence("Ctrl+M"));
  symmetry->setStatusTip(tr("Draw, move, delete and edit a tuft and its mirror twin together"));
  connect(symmetry, &QAction::toggled, this, [this](bool on) {
    tools_->setSymmetry(on);
    showStatus(on ? tr("Symmetry on: a tuft and its mirror twin are edited together")
                  : tr("Symmetry off: edits touch only the tuft"));
  });
  actions_.push_back(symmetry);
  auto* unlink = new QAction(tr("&Unlink Twin"), this);
  unlink->setObjectName("unlink-twin");
  unlink->setStatusTip(tr("The selected tuft and its twin are edited apart from now on"));
  connect(unlink, &QAction::triggered, this, [this] { unlinkSelectedTwin(); });
  actions_.push_back(unlink);

  // Next to Mirror in the Edit menu, and on the tool bar after the tools.
  for (QAction* menuAction : menuBar()->actions()) {
    QMenu* menu = menuAction->menu();
    if (!menu || !menu->actions().contains(action("mirror"))) continue;
    const QList<QAction*> items = menu->actions();
    const int after = items.indexOf(action("mirror")) + 1;
    QAction* before = after < items.size() ? items[after] : nullptr;
    menu->insertAction(before, symmetry);
    menu->insertAction(before, unlink);
  }
  if (auto* bar = findChild<QToolBar*>("toolbar")) {
    const QList<QAction*> items = bar->actions();
    const int draw = items.indexOf(action("draw"));
    bar->insertAction(draw >= 0 && draw + 1 < items.size() ? items[draw + 1] : nullptr, symmetry);
  }
}

Project MainWindow::withTwinFollowing(const Project& edited, std::int32_t id) const {
  if (!tools_->symmetry()) return edited;
  refuseLockedTwins({id});
  return propagateToTwin(edited, id, *document_->head().surface);
}

bool MainWindow::unlinkSelectedTwin() {
  const Selection s = tools_->selection();
  const Project& project = document_->project();
  if (s.kind != Selection::Kind::Tuft || !project.findTuft(s.id)) {
    reportError(tr("Unlink Twin"), tr("Select a drawn tuft first"));
    return false;
  }
  const std::int32_t twin = twinOf(project, s.id);
  if (!twin) {
    reportError(tr("Unlink Twin"), tr("Tuft %1 has no twin").arg(s.id));
    return false;
  }
  if (!applyChange(tr("Unlink twin"), [&] { return unlinkTwin(project, s.id); })) return false;
  showStatus(tr("Tuft %1 and tuft %2 are no longer twins").arg(s.id).arg(twin));
  return true;
}

} // namespace tuft::modeler
