//! Modeler QTests: groups of tufts (docs/modeler.md, "Many tufts at once"; tuft/groups.h)
//! driven through the window: Group Selection (Ctrl+G), Hide (Ctrl+H), Lock (Ctrl+L), Show All,
//! Rename and Ungroup from the Group menu, and clicks in the view and the list. Every step's
//! project is checked exactly against the core's function, with its undo and redo; the view's
//! shown hair, picking, the tuft panel, the list's rows and saving and opening follow.

#include "modeler_support.h"

#include "panels.h"
#include "tools.h"
#include "transform_panel.h"
#include "tufttree.h"

#include "tuft/groups.h"
#include "tuft/selection_edits.h"
#include "tuft/vtk/polydata.h"

#include <QAction>
#include <QApplication>
#include <QByteArray>
#include <QColor>
#include <QFile>
#include <QLineEdit>
#include <QMenu>
#include <QMouseEvent>
#include <QSpinBox>
#include <QStringList>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <functional>

using namespace tuft;
using namespace tuft::modeler;
using namespace tuft::modeler::testing;

namespace {

// The list row of kind `kind` and id `id`.
QTreeWidgetItem* findRow(QTreeWidget* tree, int kind, std::int32_t id) {
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
    if ((*it)->data(0, Qt::UserRole).toInt() == kind &&
        (*it)->data(0, Qt::UserRole + 1).toInt() == id)
      return *it;
  return nullptr;
}

// A left click on a row of the list, as a user makes it.
void clickRow(QTreeWidget* tree, QTreeWidgetItem* row,
              Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QTest::mouseClick(tree->viewport(), Qt::LeftButton, modifiers,
                    tree->visualItemRect(row).center());
}

// The ids of the children of a row.
std::vector<std::int32_t> childIds(const QTreeWidgetItem* row) {
  std::vector<std::int32_t> ids;
  for (int c = 0; c < row->childCount(); ++c)
    ids.push_back(row->child(c)->data(0, Qt::UserRole + 1).toInt());
  return ids;
}

std::set<int> without(std::set<int> ids, const std::vector<std::int32_t>& gone) {
  for (const std::int32_t id : gone) ids.erase(id);
  return ids;
}

// The list row a user tuft must have.
TreeRow tuftRowOf(MainWindow& window, std::int32_t id) {
  return {TuftTree::kTuftRow, id, tuftLabel(*window.document()->project().findTuft(id))};
}

// The rows as text, for failure messages.
QString rowsText(const std::vector<TreeRow>& rows) {
  QStringList lines;
  for (const TreeRow& r : rows) lines << QString("%1 %2 '%3'").arg(r.kind).arg(r.id).arg(r.label);
  return lines.join("; ");
}

// Whether `shown` is `hair` without the cells of tuft `hidden`: the same points, and every
// other cell in order with the same point ids and the same value of every cell array.
bool sameCellsWithout(vtkPolyData* hair, vtkPolyData* shown, std::int32_t hidden) {
  if (shown->GetPoints() != hair->GetPoints()) return false;
  vtkDataArray* ids = hair->GetCellData()->GetArray(tuft::vtk::arrays::kTuftId);
  vtkIdType next = 0;
  vtkNew<vtkIdList> a;
  vtkNew<vtkIdList> b;
  for (vtkIdType cell = 0; cell < hair->GetNumberOfCells(); ++cell) {
    if (static_cast<std::int32_t>(ids->GetTuple1(cell)) == hidden) continue;
    if (next >= shown->GetNumberOfCells()) return false;
    hair->GetCellPoints(cell, a);
    shown->GetCellPoints(next, b);
    if (a->GetNumberOfIds() != b->GetNumberOfIds()) return false;
    for (vtkIdType k = 0; k < a->GetNumberOfIds(); ++k)
      if (a->GetId(k) != b->GetId(k)) return false;
    for (int array = 0; array < hair->GetCellData()->GetNumberOfArrays(); ++array) {
      vtkDataArray* from = hair->GetCellData()->GetArray(array);
      vtkDataArray* to = shown->GetCellData()->GetArray(from->GetName());
      if (!to || to->GetNumberOfComponents() != from->GetNumberOfComponents()) return false;
      for (int c = 0; c < from->GetNumberOfComponents(); ++c)
        if (from->GetComponent(cell, c) != to->GetComponent(next, c)) return false;
    }
    ++next;
  }
  return next == shown->GetNumberOfCells();
}

QByteArray fileBytes(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.readAll();
}

} // namespace

class GroupsTest : public ModelerTest {
  Q_OBJECT

private slots:
  void groupSelectionMakesAGroupRow();
  void hiddenGroupLeftOutOfViewNotExport();
  void lockedGroupNotPickedNorEdited();
  void renameUngroupAndGroupRowSelects();
  void groupsSurviveSaveAndOpen();
  void collapsedGroupStaysCollapsed();
  void lockedTwinIsNotEditedThroughSymmetry();
};

void GroupsTest::groupSelectionMakesAGroupRow() {
  auto window = makeWindow();
  const std::vector<std::int32_t> ids = drawThree(*window);
  QVERIFY(ids[0] && ids[1] && ids[2]);
  window->action("select")->trigger();
  HairView* view = window->view();
  ToolController* tools = window->tools();
  click(view, tuftPoint(*window, ids[0]));
  click(view, tuftPoint(*window, ids[1]), Qt::ControlModifier);
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({ids[0], ids[1]}));
  // An empty name cancels: no step.
  const int steps = window->document()->undoStack()->count();
  window->setNextGroupName("");
  QVERIFY(pressKey(window.get(), Qt::Key_G, Qt::ControlModifier));
  QCOMPARE(window->document()->undoStack()->count(), steps);
  QVERIFY(window->document()->project().groups.empty());
  // Ctrl+G with a name groups the two.
  oneStep(
      *window, "group two",
      [&] {
        window->setNextGroupName("Fringe");
        QVERIFY(pressKey(window.get(), Qt::Key_G, Qt::ControlModifier));
      },
      [&](const Project& before) {
        return createGroup(before, "Fringe", {ids[0], ids[1]}).project;
      });
  QVERIFY2(window->statusText().contains("2 tufts grouped in Fringe"),
           qPrintable(window->statusText()));
  // The document's project is replaced at each step: read it afresh.
  auto project = [&]() -> const Project& { return window->document()->project(); };
  QCOMPARE(project().groups.size(), std::size_t(1));
  const std::int32_t fringe = project().groups.front().id;
  QTreeWidget* tree = window->tuftTree();
  QTreeWidgetItem* row = findRow(tree, TuftTree::kGroupRow, fringe);
  QVERIFY(row);
  QVERIFY(!row->parent());
  QCOMPARE(row->text(0), QString("Fringe"));
  QCOMPARE(row->text(1), QString("2 tufts"));
  QVERIFY(row->font(0).bold());
  QVERIFY(row->isExpanded());
  QCOMPARE(childIds(row), std::vector<std::int32_t>({ids[0], ids[1]}));
  const std::vector<TreeRow> grouped = {{TuftTree::kGroupRow, fringe, "Fringe"},
                                        tuftRowOf(*window, ids[0]),
                                        tuftRowOf(*window, ids[1]),
                                        tuftRowOf(*window, ids[2])};
  QVERIFY2(treeRows(tree) == grouped, qPrintable(rowsText(treeRows(tree))));
  QVERIFY(!findRow(tree, TuftTree::kTuftRow, ids[2])->parent());

  // Ctrl+G on a grouped tuft and an ungrouped one moves the grouped one into the new group.
  click(view, tuftPoint(*window, ids[1]));
  click(view, tuftPoint(*window, ids[2]), Qt::ControlModifier);
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({ids[1], ids[2]}));
  oneStep(
      *window, "group a grouped tuft again",
      [&] {
        window->setNextGroupName("Side");
        QVERIFY(pressKey(window.get(), Qt::Key_G, Qt::ControlModifier));
      },
      [&](const Project& before) {
        return createGroup(before, "Side", {ids[1], ids[2]}).project;
      });
  QCOMPARE(project().groups.size(), std::size_t(2));
  QCOMPARE(project().groups[0].tufts, std::vector<std::int32_t>({ids[0]}));
  const std::int32_t side = project().groups[1].id;
  QCOMPARE(project().groups[1].tufts, std::vector<std::int32_t>({ids[1], ids[2]}));
  row = findRow(tree, TuftTree::kGroupRow, fringe);
  QCOMPARE(row->text(1), QString("1 tufts"));
  QCOMPARE(childIds(row), std::vector<std::int32_t>({ids[0]}));
  QTreeWidgetItem* sideRow = findRow(tree, TuftTree::kGroupRow, side);
  QVERIFY(sideRow && !sideRow->parent());
  QCOMPARE(sideRow->text(0), QString("Side"));
  QCOMPARE(sideRow->text(1), QString("2 tufts"));
  QCOMPARE(childIds(sideRow), std::vector<std::int32_t>({ids[1], ids[2]}));
  QCOMPARE(static_cast<int>(treeRows(tree).size()), 5);
  // Undo gives the old rows back.
  window->document()->undoStack()->undo();
  QVERIFY2(treeRows(tree) == grouped, qPrintable(rowsText(treeRows(tree))));
  window->document()->undoStack()->redo();
  QCOMPARE(childIds(findRow(tree, TuftTree::kGroupRow, side)),
           std::vector<std::int32_t>({ids[1], ids[2]}));
  // The last tuft of Fringe moved out: Fringe stays, empty, and the rows after it are not its.
  tools->selectTufts({ids[0]}, ids[0]);
  oneStep(
      *window, "empty a group",
      [&] {
        window->setNextGroupName("Solo");
        window->action("group-selection")->trigger();
      },
      [&](const Project& before) { return createGroup(before, "Solo", {ids[0]}).project; });
  QCOMPARE(project().groups.size(), std::size_t(3));
  QVERIFY(project().groups[0].tufts.empty());
  row = findRow(tree, TuftTree::kGroupRow, fringe);
  QCOMPARE(row->text(1), QString("0 tufts"));
  QCOMPARE(row->childCount(), 0);
  QCOMPARE(childIds(findRow(tree, TuftTree::kGroupRow, side)),
           std::vector<std::int32_t>({ids[1], ids[2]}));
  QCOMPARE(childIds(findRow(tree, TuftTree::kGroupRow, project().groups[2].id)),
           std::vector<std::int32_t>({ids[0]}));
  QCOMPARE(tree->topLevelItemCount(), 3);
  // The empty group's row is selected by a click, and Ungroup removes the group.
  clickRow(tree, findRow(tree, TuftTree::kGroupRow, fringe));
  QVERIFY(findRow(tree, TuftTree::kGroupRow, fringe)->isSelected());
  QCOMPARE(window->selectedGroupId(), fringe);
  QVERIFY(tools->selectedTufts().empty());
  // A tuft picked in the view then takes the row's place.
  click(view, tuftPoint(*window, ids[1]));
  QVERIFY(!findRow(tree, TuftTree::kGroupRow, fringe)->isSelected());
  QCOMPARE(window->selectedGroupId(), side);
  clickRow(tree, findRow(tree, TuftTree::kGroupRow, fringe));
  QCOMPARE(window->selectedGroupId(), fringe);
  oneStep(
      *window, "ungroup the empty group", [&] { window->action("ungroup")->trigger(); },
      [&](const Project& before) { return ungroup(before, fringe); });
  QVERIFY(!findRow(tree, TuftTree::kGroupRow, fringe));
  QCOMPARE(tree->topLevelItemCount(), 2);
}

void GroupsTest::hiddenGroupLeftOutOfViewNotExport() {
  auto window = makeWindow();
  const std::vector<std::int32_t> ids = drawThree(*window);
  QVERIFY(ids[0] && ids[1] && ids[2]);
  const std::int32_t a = ids[0];
  const std::int32_t b = ids[1];
  const std::int32_t c = ids[2];
  // A fill from a to b, its generated tufts.
  chooseFillEnds(*window->fillPanel(), a, b);
  window->action("new-fill")->trigger();
  QCOMPARE(window->document()->project().fills.size(), std::size_t(1));
  const std::int32_t fillId = window->document()->project().fills.front().id;
  const std::vector<std::int32_t> generated = window->document()->generatedTufts(fillId);
  QVERIFY(!generated.empty());
  Document* document = window->document();
  HairView* view = window->view();
  ToolController* tools = window->tools();
  const std::set<int> all = cellTuftIds(document->hairPolyData());
  std::set<int> expectedAll = {a, b, c};
  expectedAll.insert(generated.begin(), generated.end());
  QVERIFY(all == expectedAll);
  QVERIFY(cellTuftIds(view->shownHair()) == all);
  const QString exportBefore = temp_.filePath("groups-before.vtp");
  QVERIFY2(window->exportHair(exportBefore), qPrintable(window->lastError()));
  const QByteArray bytesBefore = fileBytes(exportBefore);
  QVERIFY(!bytesBefore.isEmpty());

  // Groups {a} and {b}.
  window->action("select")->trigger();
  tools->select({Selection::Kind::Tuft, a});
  window->setNextGroupName("Right");
  QVERIFY(window->groupSelection());
  tools->select({Selection::Kind::Tuft, b});
  window->setNextGroupName("Left");
  QVERIFY(window->groupSelection());
  const std::int32_t right = document->project().groups[0].id;
  const std::int32_t left = document->project().groups[1].id;
  // Before hiding, a click at a's point picks it.
  QTest::keyClick(view, Qt::Key_Escape);
  click(view, tuftPoint(*window, a));
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({a}));

  // Ctrl+H hides a's group (the group of the selected tuft): a is left out of the view, the
  // fill's tufts stay (b is shown).
  oneStep(
      *window, "hide right",
      [&] { QVERIFY(pressKey(window.get(), Qt::Key_H, Qt::ControlModifier)); },
      [&](const Project& before) { return setGroupHidden(before, right, true); });
  QVERIFY2(window->statusText().contains("Right hidden"), qPrintable(window->statusText()));
  // The Group menu then offers to show it, and Ctrl+H again shows it; a third time hides it.
  QMenu* menu = window->findChild<QMenu*>("groupMenu");
  QVERIFY(menu);
  emit menu->aboutToShow();
  QCOMPARE(window->action("hide-group")->text(), QString("S&how Group"));
  QCOMPARE(window->action("lock-group")->text(), QString("&Lock Group"));
  oneStep(
      *window, "show right again",
      [&] { QVERIFY(pressKey(window.get(), Qt::Key_H, Qt::ControlModifier)); },
      [&](const Project& before) { return setGroupHidden(before, right, false); });
  QVERIFY(cellTuftIds(view->shownHair()) == all);
  emit menu->aboutToShow();
  QCOMPARE(window->action("hide-group")->text(), QString("&Hide Group"));
  oneStep(
      *window, "hide right again",
      [&] { QVERIFY(pressKey(window.get(), Qt::Key_H, Qt::ControlModifier)); },
      [&](const Project& before) { return setGroupHidden(before, right, true); });
  QVERIFY(cellTuftIds(view->shownHair()) == without(all, {a}));
  QVERIFY(cellTuftIds(document->hairPolyData()) == all);
  QVERIFY(sameCellsWithout(document->hairPolyData(), view->shownHair(), a));
  QCOMPARE(findRow(window->tuftTree(), TuftTree::kGroupRow, right)->text(1),
           QString("1 tufts, hidden"));
  QCOMPARE(findRow(window->tuftTree(), TuftTree::kGroupRow, right)->foreground(0).color(),
           QColor(Qt::gray));
  // Select All leaves the hidden tuft out.
  window->action("select-all")->trigger();
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({b, c}));
  // A click where a is does not pick it.
  QTest::keyClick(view, Qt::Key_Escape);
  QVERIFY(tools->selectedTufts().empty());
  click(view, tuftPoint(*window, a));
  QVERIFY(tools->selectedTufts().empty());
  QVERIFY(tools->selection().kind != Selection::Kind::Tuft || tools->selection().id != a);
  // Nor does a box round it and the middle one: that one alone.
  QRect box;
  for (const std::int32_t id : {a, c})
    for (const Vec3& p : document->project().findTuft(id)->points)
      box |= QRect(screenPoint(view, p), QSize(1, 1));
  box.adjust(-4, -4, 4, 4);
  drag(view, box.topLeft(), box.bottomRight(), 8, Qt::ControlModifier);
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({c}));
  QTest::keyClick(view, Qt::Key_Escape);

  // The left group hidden from its row in the list: both ends of the fill hidden, its tufts
  // too.
  clickRow(window->tuftTree(), findRow(window->tuftTree(), TuftTree::kGroupRow, left));
  QCOMPARE(window->selectedGroupId(), left);
  oneStep(
      *window, "hide left",
      [&] { QVERIFY(pressKey(window.get(), Qt::Key_H, Qt::ControlModifier)); },
      [&](const Project& before) { return setGroupHidden(before, left, true); });
  std::vector<std::int32_t> gone = generated;
  gone.push_back(a);
  gone.push_back(b);
  QVERIFY(cellTuftIds(view->shownHair()) == without(all, gone));
  QVERIFY(cellTuftIds(view->shownHair()) == std::set<int>({c}));
  // The document's hair and the export keep every tuft.
  QVERIFY(cellTuftIds(document->hairPolyData()) == all);
  const QString exportHidden = temp_.filePath("groups-hidden.vtp");
  QVERIFY2(window->exportHair(exportHidden), qPrintable(window->lastError()));
  QVERIFY(fileBytes(exportHidden) == bytesBefore);
  // Undo shows the left group again, with the fill's tufts.
  document->undoStack()->undo();
  QVERIFY(cellTuftIds(view->shownHair()) == without(all, {a}));
  document->undoStack()->redo();
  QVERIFY(cellTuftIds(view->shownHair()) == std::set<int>({c}));

  // Show All brings them all back in one step.
  oneStep(
      *window, "show all",
      [&] { QVERIFY(pressKey(window.get(), Qt::Key_H, Qt::ControlModifier | Qt::ShiftModifier)); },
      [&](const Project& before) {
        return setGroupHidden(setGroupHidden(before, right, false), left, false);
      });
  QVERIFY2(window->statusText().contains("2 group(s) shown again"),
           qPrintable(window->statusText()));
  QVERIFY(cellTuftIds(view->shownHair()) == all);
  QTest::keyClick(view, Qt::Key_Escape);
  click(view, tuftPoint(*window, a));
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({a}));
  // Nothing hidden: Show All is no step.
  const int steps = document->undoStack()->count();
  window->action("show-all-groups")->trigger();
  QCOMPARE(document->undoStack()->count(), steps);
  QVERIFY2(window->statusText().contains("No group is hidden"), qPrintable(window->statusText()));
}

void GroupsTest::lockedGroupNotPickedNorEdited() {
  auto window = makeWindow();
  const std::vector<std::int32_t> ids = drawThree(*window);
  QVERIFY(ids[0] && ids[1] && ids[2]);
  const std::int32_t a = ids[0];
  const std::int32_t b = ids[1];
  Document* document = window->document();
  HairView* view = window->view();
  ToolController* tools = window->tools();
  TuftPanel* panel = window->tuftPanel();
  window->action("select")->trigger();
  click(view, tuftPoint(*window, a));
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({a}));
  window->setNextGroupName("Fixed");
  QVERIFY(pressKey(window.get(), Qt::Key_G, Qt::ControlModifier));
  const std::int32_t fixed = document->project().groups.front().id;
  QVERIFY(panel->dControl()->spinBox()->isEnabled());
  oneStep(
      *window, "lock", [&] { QVERIFY(pressKey(window.get(), Qt::Key_L, Qt::ControlModifier)); },
      [&](const Project& before) { return setGroupLocked(before, fixed, true); });
  QVERIFY2(window->statusText().contains("Fixed locked"), qPrintable(window->statusText()));
  QCOMPARE(findRow(window->tuftTree(), TuftTree::kGroupRow, fixed)->text(1),
           QString("1 tufts, locked"));
  const Project locked = document->project();
  const int steps = document->undoStack()->count();
  // Select All (Ctrl+A) leaves the locked tuft out.
  QVERIFY(pressKey(window.get(), Qt::Key_A, Qt::ControlModifier));
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({b, ids[2]}));

  // A click on the locked tuft selects nothing and says why.
  QTest::keyClick(view, Qt::Key_Escape);
  click(view, tuftPoint(*window, a));
  QVERIFY(tools->selectedTufts().empty());
  QCOMPARE(tools->selection().kind, Selection::Kind::None);
  QVERIFY2(window->statusText().contains(QString("Tuft %1 is in the locked group Fixed").arg(a)),
           qPrintable(window->statusText()));
  // Neither does a box round it and the middle one: that one alone.
  const std::int32_t c = ids[2];
  QRect box;
  for (const std::int32_t id : {a, c})
    for (const Vec3& p : document->project().findTuft(id)->points)
      box |= QRect(screenPoint(view, p), QSize(1, 1));
  box.adjust(-4, -4, 4, 4);
  for (const Vec3& p : document->project().findTuft(b)->points)
    QVERIFY2(!box.contains(screenPoint(view, p)), "the left tuft must be outside the box");
  drag(view, box.topLeft(), box.bottomRight(), 8, Qt::ControlModifier);
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({c}));

  // Selected in the list, its panel is read-only and Transform off.
  clickRow(window->tuftTree(), findRow(window->tuftTree(), TuftTree::kTuftRow, a));
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({a}));
  QCOMPARE(tools->selection().id, a);
  QVERIFY(!panel->dControl()->spinBox()->isEnabled());
  QVERIFY(!panel->nameEdit()->isEnabled());
  QVERIFY(!window->transformPanel()->isEnabled());
  // Delete and Transform are refused, with a message.
  window->action("delete")->trigger();
  QVERIFY2(window->lastError().contains("locked"), qPrintable(window->lastError()));
  QVERIFY(document->project() == locked);
  QCOMPARE(document->undoStack()->count(), steps);
  // Group Selection too: the tuft stays in its locked group.
  QVERIFY(!window->groupSelection("Elsewhere"));
  QVERIFY2(window->lastError().contains(QString("Tuft %1 is in the locked group Fixed").arg(a)),
           qPrintable(window->lastError()));
  QVERIFY(document->project() == locked);
  SelectionTransform moved;
  moved.offset = {0.5, 0.0, 0.0};
  QVERIFY(!window->transformSelection(moved));
  QVERIFY2(window->lastError().contains(QString("Tuft %1 is in the locked group Fixed").arg(a)),
           qPrintable(window->lastError()));
  QVERIFY(document->project() == locked);
  QCOMPARE(document->undoStack()->count(), steps);
  // With b: Delete of the two refused as well.
  clickRow(window->tuftTree(), findRow(window->tuftTree(), TuftTree::kTuftRow, b),
           Qt::ControlModifier);
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({a, b}));
  QVERIFY(!window->transformPanel()->isEnabled());
  window->action("delete")->trigger();
  QVERIFY2(window->lastError().contains(QString("Tuft %1 is in the locked group Fixed").arg(a)),
           qPrintable(window->lastError()));
  QVERIFY(document->project() == locked);
  QCOMPARE(document->undoStack()->count(), steps);

  // Unlocked (Ctrl+L again on the selected tuft's group), it is editable.
  clickRow(window->tuftTree(), findRow(window->tuftTree(), TuftTree::kTuftRow, a));
  oneStep(
      *window, "unlock", [&] { QVERIFY(pressKey(window.get(), Qt::Key_L, Qt::ControlModifier)); },
      [&](const Project& before) { return setGroupLocked(before, fixed, false); });
  QVERIFY(panel->dControl()->spinBox()->isEnabled());
  QVERIFY(window->transformPanel()->isEnabled());
  oneStep(
      *window, "d of the unlocked tuft", [&] { panel->dControl()->spinBox()->setValue(64); },
      [&](const Project& before) { return editTufts(before, {a}, [](Tuft& t) { t.d = 64; }); });
  QTest::keyClick(view, Qt::Key_Escape);
  click(view, tuftPoint(*window, a));
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({a}));
}

void GroupsTest::renameUngroupAndGroupRowSelects() {
  auto window = makeWindow();
  const std::vector<std::int32_t> ids = drawThree(*window);
  QVERIFY(ids[0] && ids[1] && ids[2]);
  Document* document = window->document();
  ToolController* tools = window->tools();
  QTreeWidget* tree = window->tuftTree();
  tools->selectTufts({ids[2], ids[0]}, ids[2]);
  window->setNextGroupName("Crown");
  window->action("group-selection")->trigger();
  const std::int32_t crown = document->project().groups.front().id;
  QCOMPARE(document->project().groups.front().tufts, std::vector<std::int32_t>({ids[2], ids[0]}));
  // A click on the group's row selects its tufts.
  tools->select({});
  QVERIFY(tools->selectedTufts().empty());
  clickRow(tree, findRow(tree, TuftTree::kGroupRow, crown));
  QCOMPARE(tools->selectedTufts(), std::vector<std::int32_t>({ids[2], ids[0]}));
  QCOMPARE(window->selectedGroupId(), crown);
  QVERIFY(findRow(tree, TuftTree::kGroupRow, crown)->isSelected());
  // Rename from the menu, then an empty name (the default "Group <id>").
  oneStep(
      *window, "rename",
      [&] {
        window->setNextGroupName("Top of the head");
        window->action("rename-group")->trigger();
      },
      [&](const Project& before) { return renameGroup(before, crown, "Top of the head"); });
  QCOMPARE(findRow(tree, TuftTree::kGroupRow, crown)->text(0), QString("Top of the head"));
  // An empty name cancels the rename.
  const int steps = document->undoStack()->count();
  window->setNextGroupName("");
  window->action("rename-group")->trigger();
  QCOMPARE(document->undoStack()->count(), steps);
  // Ungroup: the tufts stay, in no group; the rows are the plain tufts again.
  clickRow(tree, findRow(tree, TuftTree::kGroupRow, crown));
  QCOMPARE(window->selectedGroupId(), crown);
  oneStep(
      *window, "ungroup",
      [&] { QVERIFY(pressKey(window.get(), Qt::Key_G, Qt::ControlModifier | Qt::ShiftModifier)); },
      [&](const Project& before) { return ungroup(before, crown); });
  QVERIFY2(window->statusText().contains("Top of the head dissolved"),
           qPrintable(window->statusText()));
  QVERIFY(document->project().groups.empty());
  QCOMPARE(document->project().tufts.size(), std::size_t(3));
  QVERIFY(!findRow(tree, TuftTree::kGroupRow, crown));
  const std::vector<TreeRow> plain = {tuftRowOf(*window, ids[0]), tuftRowOf(*window, ids[1]),
                                      tuftRowOf(*window, ids[2])};
  QVERIFY2(treeRows(tree) == plain, qPrintable(rowsText(treeRows(tree))));
  for (const std::int32_t id : ids) QVERIFY(!findRow(tree, TuftTree::kTuftRow, id)->parent());
  // No group left: Ungroup says so.
  tools->select({Selection::Kind::Tuft, ids[0]});
  QVERIFY(!window->ungroupSelected());
  QVERIFY2(window->lastError().contains("Select a group"), qPrintable(window->lastError()));
  QCOMPARE(document->undoStack()->count(), steps + 1);
}

void GroupsTest::groupsSurviveSaveAndOpen() {
  auto window = makeWindow();
  const std::vector<std::int32_t> ids = drawThree(*window);
  QVERIFY(ids[0] && ids[1] && ids[2]);
  Document* document = window->document();
  ToolController* tools = window->tools();
  tools->selectTufts({ids[0]}, ids[0]);
  window->setNextGroupName("Hidden one");
  QVERIFY(window->groupSelection());
  QVERIFY(window->setSelectedGroupHidden(true));
  tools->selectTufts({ids[1], ids[2]}, ids[1]);
  window->setNextGroupName("Locked two");
  QVERIFY(window->groupSelection());
  QVERIFY(window->setSelectedGroupLocked(true));
  const Project saved = document->project();
  QCOMPARE(saved.groups.size(), std::size_t(2));
  QVERIFY(saved.groups[0].hidden && !saved.groups[0].locked);
  QVERIFY(!saved.groups[1].hidden && saved.groups[1].locked);
  const std::vector<TreeRow> rows = treeRows(window->tuftTree());
  QCOMPARE(static_cast<int>(rows.size()), 5);
  const QString path = temp_.filePath("groups.tuft.json");
  QVERIFY2(window->saveProjectAs(path), qPrintable(window->lastError()));

  auto reopened = makeWindow();
  QVERIFY2(reopened->openProject(path), qPrintable(reopened->lastError()));
  QApplication::processEvents();
  QVERIFY(reopened->document()->project() == saved);
  QVERIFY(treeRows(reopened->tuftTree()) == rows);
  QCOMPARE(findRow(reopened->tuftTree(), TuftTree::kGroupRow, saved.groups[0].id)->text(1),
           QString("1 tufts, hidden"));
  QCOMPARE(findRow(reopened->tuftTree(), TuftTree::kGroupRow, saved.groups[1].id)->text(1),
           QString("2 tufts, locked"));
  // The hidden tuft is still left out of the view, kept in the document's hair.
  QVERIFY(cellTuftIds(reopened->view()->shownHair()) == std::set<int>({ids[1], ids[2]}));
  QVERIFY(cellTuftIds(reopened->document()->hairPolyData()) ==
          std::set<int>({ids[0], ids[1], ids[2]}));
  // The locked ones are not picked.
  reopened->action("select")->trigger();
  click(reopened->view(), tuftPoint(*reopened, ids[1]));
  QVERIFY(reopened->tools()->selectedTufts().empty());
  QVERIFY2(reopened->statusText().contains("locked group Locked two"),
           qPrintable(reopened->statusText()));
}

void GroupsTest::collapsedGroupStaysCollapsed() {
  auto window = makeWindow();
  const std::vector<std::int32_t> ids = drawThree(*window);
  QVERIFY(ids[0] && ids[1] && ids[2]);
  Document* document = window->document();
  QTreeWidget* tree = window->tuftTree();
  window->tools()->selectTufts({ids[0], ids[1]}, ids[0]);
  window->setNextGroupName("Folded");
  QVERIFY(window->groupSelection());
  window->tools()->selectTufts({ids[2]}, ids[2]);
  window->setNextGroupName("Open");
  QVERIFY(window->groupSelection());
  const std::int32_t folded = document->project().groups[0].id;
  const std::int32_t open = document->project().groups[1].id;
  QTreeWidgetItem* row = findRow(tree, TuftTree::kGroupRow, folded);
  QVERIFY(row->isExpanded());
  // Collapsed by a click on its branch arrow, left of the row's text.
  const QRect rect = tree->visualItemRect(row);
  QTest::mouseClick(tree->viewport(), Qt::LeftButton, Qt::NoModifier,
                    QPoint(rect.left() - tree->indentation() / 2, rect.center().y()));
  row = findRow(tree, TuftTree::kGroupRow, folded);
  QVERIFY(!row->isExpanded());
  // Another tuft drawn: the list is built anew, the group stays collapsed, the other open.
  const std::size_t before = treeRows(tree).size();
  const std::int32_t d = drawTuft(*window, {0.3, -0.5, 0.8}, {{0, -40}, {10, -80}});
  QVERIFY(d);
  QCOMPARE(treeRows(tree).size(), before + 1);
  row = findRow(tree, TuftTree::kGroupRow, folded);
  QVERIFY(row);
  QVERIFY(!row->isExpanded());
  QCOMPARE(childIds(row), std::vector<std::int32_t>({ids[0], ids[1]}));
  QVERIFY(findRow(tree, TuftTree::kGroupRow, open)->isExpanded());
  // Undo and redo of the drawing build it anew too.
  document->undoStack()->undo();
  QCOMPARE(treeRows(tree).size(), before);
  QVERIFY(!findRow(tree, TuftTree::kGroupRow, folded)->isExpanded());
  document->undoStack()->redo();
  QVERIFY(!findRow(tree, TuftTree::kGroupRow, folded)->isExpanded());
  QVERIFY(findRow(tree, TuftTree::kGroupRow, open)->isExpanded());
  // With one of its tufts selected (a click in the view) it stays collapsed too, and so it
  // does when the list is built anew with that tuft still selected (the undo of the drawing).
  window->action("select")->trigger();
  click(window->view(), tuftPoint(*window, ids[0]));
  QCOMPARE(window->tools()->selectedTufts(), std::vector<std::int32_t>({ids[0]}));
  QVERIFY(findRow(tree, TuftTree::kTuftRow, ids[0])->isSelected());
  QVERIFY(!findRow(tree, TuftTree::kGroupRow, folded)->isExpanded());
  document->undoStack()->undo();
  QCOMPARE(treeRows(tree).size(), before);
  QCOMPARE(window->tools()->selectedTufts(), std::vector<std::int32_t>({ids[0]}));
  QVERIFY(findRow(tree, TuftTree::kTuftRow, ids[0])->isSelected());
  QVERIFY(!findRow(tree, TuftTree::kGroupRow, folded)->isExpanded());
  // The group's row is scrolled to instead of its hidden child.
  QCOMPARE(tree->currentItem(), findRow(tree, TuftTree::kTuftRow, ids[0]));
}

void GroupsTest::lockedTwinIsNotEditedThroughSymmetry() {
  auto window = makeWindow();
  const std::vector<std::int32_t> ids = drawThree(*window);
  QVERIFY(ids[0] && ids[1] && ids[2]);
  Document* document = window->document();
  // Tufts 1 and 2 linked as twins, tuft 2 alone in a locked group, Symmetry on.
  window->tools()->selectTufts({ids[0], ids[1]}, ids[0]);
  window->action("link-twins")->trigger();
  window->tools()->select({Selection::Kind::Tuft, ids[1]});
  window->setNextGroupName("Right");
  QVERIFY(window->groupSelection());
  QVERIFY(window->setSelectedGroupLocked(true));
  window->action("symmetry")->trigger();
  QVERIFY(window->tools()->symmetry());
  const Project before = document->project();
  const int steps = document->undoStack()->count();
  // A panel edit, a transform and Delete of tuft 1 would change its locked twin: refused.
  window->tools()->select({Selection::Kind::Tuft, ids[0]});
  window->tuftPanel()->dControl()->spinBox()->setValue(77);
  QVERIFY2(window->lastError().contains("is in the locked group Right"),
           qPrintable(window->lastError()));
  QCOMPARE(window->tuftPanel()->dControl()->value(), 50);
  SelectionTransform turn;
  turn.turnDegrees = 15;
  QVERIFY(!window->transformSelection(turn));
  QVERIFY(!window->deleteSelection());
  // A handle drag is refused at the press; the status says why.
  const QPoint handle = screenPoint(window->view(), before.findTuft(ids[0])->points[1]);
  drag(window->view(), handle, handle + QPoint(20, 0));
  QVERIFY2(window->statusText().contains("the twin of tuft"), qPrintable(window->statusText()));
  QVERIFY(document->project() == before);
  QCOMPARE(document->undoStack()->count(), steps);
  // With Symmetry off the edit touches tuft 1 alone.
  window->action("symmetry")->trigger();
  window->tuftPanel()->dControl()->spinBox()->setValue(77);
  QVERIFY(document->project() == editTuft(before, ids[0], [](Tuft& t) { t.d = 77; }));
}

std::unique_ptr<QObject> tuft::modeler::testing::makeGroupsTest() {
  return std::make_unique<GroupsTest>();
}

#include "test_modeler_groups.moc"
