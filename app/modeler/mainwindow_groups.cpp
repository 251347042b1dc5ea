//! \file mainwindow_groups.cpp
//! Many tufts at once (docs/modeler.md, "Many tufts at once"): the Transform panel's edit,
//! groups (tuft/groups.h: Group Selection, Ungroup, Rename, Hide, Lock, in the Group menu and
//! the list's context menu), Select All and Link as Twins. Each edit is one undo step made by a
//! function of the core; the window only says what was selected.

#include "mainwindow.h"

#include "document.h"
#include "transform_panel.h"
#include "tufttree.h"

#include "tuft/error.h"
#include "tuft/groups.h"
#include "tuft/selection_edits.h"
#include "tuft/symmetry.h"

#include <QAction>
#include <QInputDialog>
#include <QMenu>
#include <QMenuBar>

#include <algorithm>

namespace tuft::modeler {

namespace {

QString groupTitle(const TuftGroup& group) {
  return QString::fromStdString(groupLabel(group));
}

} // namespace

void MainWindow::buildGroups() {
  auto add = [this](const char* name, const QString& text, const QKeySequence& key,
                    const QString& tip, auto slot) {
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    a->setShortcut(key);
    a->setStatusTip(tip);
    connect(a, &QAction::triggered, this, slot);
    actions_.push_back(a);
    return a;
  };
  QAction* selectAll =
      add("select-all", tr("Select &All Tufts"), QKeySequence::SelectAll,
          tr("Select every drawn tuft that is neither hidden nor locked"), [this] {
            std::vector<std::int32_t> ids;
            const Project& project = document_->project();
            for (const Tuft& t : project.tufts)
              if (!isTuftHidden(project, t.id) && !isTuftLocked(project, t.id)) ids.push_back(t.id);
            tools_->selectTufts(ids);
            showStatus(tr("%1 tufts selected").arg(tools_->selectedTufts().size()));
          });
  QAction* link = add("link-twins", tr("&Link as Twins"), QKeySequence(),
                      tr("The two selected tufts become mirror twins (Symmetry edits both)"),
                      [this] { linkSelectedTwins(); });
  QAction* group =
      add("group-selection", tr("&Group Selection..."), QKeySequence("Ctrl+G"),
          tr("Put the selected tufts in a new named group"), [this] { groupSelection(); });
  QAction* ungroupAction =
      add("ungroup", tr("&Ungroup"), QKeySequence("Ctrl+Shift+G"),
          tr("Dissolve the selected group; its tufts stay"), [this] { ungroupSelected(); });
  QAction* rename = add("rename-group", tr("&Rename Group..."), QKeySequence(),
                        tr("Rename the selected group"), [this] {
                          const std::int32_t id = selectedGroupId();
                          const TuftGroup* g = id ? document_->project().findGroup(id) : nullptr;
                          renameSelectedGroup(g ? groupTitle(*g) : QString());
                        });
  QAction* hide = add("hide-group", tr("&Hide Group"), QKeySequence("Ctrl+H"),
                      tr("Hide the selected group in the view, or show it again"), [this] {
                        const std::int32_t id = selectedGroupId();
                        const TuftGroup* g = id ? document_->project().findGroup(id) : nullptr;
                        setSelectedGroupHidden(!(g && g->hidden));
                      });
  QAction* lock =
      add("lock-group", tr("&Lock Group"), QKeySequence("Ctrl+L"),
          tr("Lock the selected group against edits in the view, or unlock it"), [this] {
            const std::int32_t id = selectedGroupId();
            const TuftGroup* g = id ? document_->project().findGroup(id) : nullptr;
            setSelectedGroupLocked(!(g && g->locked));
          });
  QAction* showAll = add("show-all-groups", tr("&Show All Groups"), QKeySequence("Ctrl+Shift+H"),
                         tr("Show every hidden group again"), [this] { showAllGroups(); });

  // Select All and Link as Twins in the Edit menu; the group actions in a menu of their own.
  for (QAction* menuAction : menuBar()->actions()) {
    QMenu* menu = menuAction->menu();
    if (!menu) continue;
    if (menu->actions().contains(action("select-none")))
      menu->insertAction(action("select-none"), selectAll);
    if (menu->actions().contains(action("unlink-twin"))) {
      const QList<QAction*> items = menu->actions();
      const int after = items.indexOf(action("unlink-twin")) + 1;
      menu->insertAction(after < items.size() ? items[after] : nullptr, link);
    }
  }
  QMenu* groups = new QMenu(tr("&Group"), this);
  groups->setObjectName("groupMenu");
  for (QAction* a : {group, ungroupAction, rename}) groups->addAction(a);
  groups->addSeparator();
  for (QAction* a : {hide, lock, showAll}) groups->addAction(a);
  // After the Edit menu.
  const QList<QAction*> bar = menuBar()->actions();
  QAction* before = bar.size() > 2 ? bar[2] : nullptr;
  menuBar()->insertMenu(before, groups);

  // The list's context menu: what applies to the rows under the pointer.
  tree_->setContextMenuPolicy(Qt::CustomContextMenu);
  connect(tree_, &QWidget::customContextMenuRequested, this, [this, groups](const QPoint& at) {
    QMenu menu;
    menu.addAction(action("group-selection"));
    menu.addAction(action("ungroup"));
    menu.addAction(action("rename-group"));
    menu.addSeparator();
    menu.addAction(action("hide-group"));
    menu.addAction(action("lock-group"));
    menu.addAction(action("show-all-groups"));
    menu.addSeparator();
    menu.addAction(action("link-twins"));
    menu.addAction(action("delete"));
    menu.exec(tree_->viewport()->mapToGlobal(at));
  });
  // The hide and lock entries say what they will do for the selected group.
  auto relabel = [this, hide, lock] {
    const std::int32_t id = selectedGroupId();
    const TuftGroup* g = id ? document_->project().findGroup(id) : nullptr;
    hide->setText(g && g->hidden ? tr("S&how Group") : tr("&Hide Group"));
    lock->setText(g && g->locked ? tr("Un&lock Group") : tr("&Lock Group"));
  };
  connect(groups, &QMenu::aboutToShow, this, relabel);
  connect(tree_, &QWidget::customContextMenuRequested, this, relabel);
}

std::vector<std::int32_t> MainWindow::editableSelection(const QString& title) {
  const Project& project = document_->project();
  const std::vector<std::int32_t>& ids = tools_->selectedTufts();
  if (ids.empty()) {
    reportError(title, tr("Select one or more drawn tufts first (Ctrl-click or Ctrl+drag in the "
                          "view, Ctrl- or Shift-click in the list)"));
    return {};
  }
  for (const std::int32_t id : ids)
    if (isTuftLocked(project, id)) {
      reportError(title, tr("Tuft %1 is in the locked group %2: unlock the group first")
                             .arg(id)
                             .arg(groupTitle(*groupOf(project, id))));
      return {};
    }
  return ids;
}

std::vector<std::int32_t> MainWindow::oneOfEachTwin(const std::vector<std::int32_t>& ids) const {
  return tools_->symmetry() ? tuft::oneOfEachTwin(document_->project(), ids) : ids;
}

void MainWindow::refuseLockedTwins(const std::vector<std::int32_t>& ids) const {
  if (!tools_->symmetry()) return;
  const Project& project = document_->project();
  for (const std::int32_t id : ids) {
    const std::int32_t twin = twinOf(project, id);
    if (twin && isTuftLocked(project, twin))
      throw InvalidInput("tuft " + std::to_string(twin) + ", the twin of tuft " +
                         std::to_string(id) + ", is in the locked group " +
                         groupLabel(*groupOf(project, twin)) +
                         ": unlock the group or turn Symmetry off");
  }
}

Project MainWindow::withTwinsFollowing(const Project& edited,
                                       const std::vector<std::int32_t>& ids) const {
  if (!tools_->symmetry()) return edited;
  refuseLockedTwins(ids);
  Project result = edited;
  for (const std::int32_t id : ids)
    result = propagateToTwin(result, id, *document_->head().surface);
  return result;
}

bool MainWindow::transformSelection(const SelectionTransform& transform) {
  const QString title = tr("Transform");
  const std::vector<std::int32_t> selected = editableSelection(title);
  if (selected.empty()) return false;
  if (transform.isIdentity()) return true;
  const std::vector<std::int32_t> ids = oneOfEachTwin(selected);
  const QString text =
      selected.size() > 1 ? tr("Transform %1 tufts").arg(selected.size()) : tr("Transform tuft");
  if (!applyChange(text, [&] {
        return withTwinsFollowing(
            transformTufts(document_->project(), ids, transform, *document_->head().surface), ids);
      }))
    return false;
  showStatus(selected.size() > 1 ? tr("%1 tufts transformed").arg(selected.size())
                                 : tr("Tuft %1 transformed").arg(selected.front()));
  return true;
}

QString MainWindow::groupName(const QString& title, const QString& current) {
  if (!nextGroupName_.isNull()) {
    const QString name = nextGroupName_;
    nextGroupName_ = QString();
    return name.isEmpty() ? QString() : name;
  }
  if (!options_.interactive) return current.isEmpty() ? QString("") : current;
  bool ok = false;
  const QString name =
      QInputDialog::getText(this, title, tr("Name of the group:"), QLineEdit::Normal, current, &ok);
  return ok ? (name.isNull() ? QString("") : name) : QString();
}

bool MainWindow::groupSelection(const QString& name) {
  const QString title = tr("Group Selection");
  const std::vector<std::int32_t> ids = editableSelection(title);
  if (ids.empty()) return false;
  QString chosen = name;
  if (chosen.isEmpty()) {
    chosen = groupName(title, tr("Group %1").arg(document_->project().nextGroupId()));
    if (chosen.isNull()) return false; // cancelled
  }
  EditResult made;
  if (!applyChange(tr("Group %1 tufts").arg(ids.size()), [&] {
        made = createGroup(document_->project(), chosen.toStdString(), ids);
        return made.project;
      }))
    return false;
  const TuftGroup* g = document_->project().findGroup(made.id);
  showStatus(tr("%1 tufts grouped in %2").arg(ids.size()).arg(g ? groupTitle(*g) : QString()));
  return true;
}

std::int32_t MainWindow::selectedGroupId() const {
  if (const std::int32_t current = tree_->currentGroup()) return current;
  const Selection& s = tools_->selection();
  if (s.kind != Selection::Kind::Tuft) return 0;
  const TuftGroup* g = groupOf(document_->project(), s.id);
  return g ? g->id : 0;
}

namespace {

// The message for a group action without a group.
QString noGroup() {
  return QObject::tr("Select a group in the list, or a tuft of one, first");
}

} // namespace

bool MainWindow::ungroupSelected() {
  const std::int32_t id = selectedGroupId();
  if (!id) {
    reportError(tr("Ungroup"), noGroup());
    return false;
  }
  const QString name = groupTitle(*document_->project().findGroup(id));
  if (!applyChange(tr("Ungroup"), [&] { return ungroup(document_->project(), id); })) return false;
  showStatus(tr("%1 dissolved; its tufts stay").arg(name));
  return true;
}

bool MainWindow::renameSelectedGroup(const QString& current) {
  const std::int32_t id = selectedGroupId();
  if (!id) {
    reportError(tr("Rename Group"), noGroup());
    return false;
  }
  const QString name = groupName(tr("Rename Group"), current);
  if (name.isNull()) return false;
  return applyChange(tr("Rename group"),
                     [&] { return renameGroup(document_->project(), id, name.toStdString()); });
}

bool MainWindow::setSelectedGroupHidden(bool hidden) {
  const std::int32_t id = selectedGroupId();
  if (!id) {
    reportError(hidden ? tr("Hide Group") : tr("Show Group"), noGroup());
    return false;
  }
  const QString name = groupTitle(*document_->project().findGroup(id));
  if (!applyChange(hidden ? tr("Hide group") : tr("Show group"),
                   [&] { return setGroupHidden(document_->project(), id, hidden); }))
    return false;
  showStatus(hidden ? tr("%1 hidden: its tufts are not drawn nor picked (they are still saved "
                         "and exported); Ctrl+H shows it again")
                          .arg(name)
                    : tr("%1 shown").arg(name));
  return true;
}

bool MainWindow::setSelectedGroupLocked(bool locked) {
  const std::int32_t id = selectedGroupId();
  if (!id) {
    reportError(locked ? tr("Lock Group") : tr("Unlock Group"), noGroup());
    return false;
  }
  const QString name = groupTitle(*document_->project().findGroup(id));
  if (!applyChange(locked ? tr("Lock group") : tr("Unlock group"),
                   [&] { return setGroupLocked(document_->project(), id, locked); }))
    return false;
  showStatus(locked ? tr("%1 locked: its tufts cannot be picked, moved or edited").arg(name)
                    : tr("%1 unlocked").arg(name));
  return true;
}

bool MainWindow::showAllGroups() {
  std::vector<std::int32_t> hidden;
  for (const TuftGroup& g : document_->project().groups)
    if (g.hidden) hidden.push_back(g.id);
  const auto count = static_cast<int>(hidden.size());
  if (!count) {
    showStatus(tr("No group is hidden"));
    return true;
  }
  if (!applyChange(tr("Show all groups"), [&] {
        Project shown = document_->project();
        for (const std::int32_t id : hidden) shown = setGroupHidden(shown, id, false);
        return shown;
      }))
    return false;
  showStatus(tr("%1 group(s) shown again").arg(count));
  return true;
}

bool MainWindow::linkSelectedTwins() {
  const QString title = tr("Link as Twins");
  const std::vector<std::int32_t>& ids = tools_->selectedTufts();
  if (ids.size() != 2) {
    reportError(title, tr("Select exactly two drawn tufts to link (Ctrl-click the second)"));
    return false;
  }
  if (!applyChange(tr("Link twins"),
                   [&] { return linkTwins(document_->project(), ids[0], ids[1]); }))
    return false;
  showStatus(tr("Tufts %1 and %2 are twins: with Symmetry on, an edit of one makes the other its "
                "mirror image")
                 .arg(ids[0])
                 .arg(ids[1]));
  return true;
}

} // namespace tuft::modeler
