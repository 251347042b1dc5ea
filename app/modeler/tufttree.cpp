#include "tufttree.h"

#include "document.h"

#include "tuft/groups.h"

#include <QHeaderView>

#include <algorithm>

#include <set>

namespace tuft::modeler {

namespace {

constexpr int kKindRole = Qt::UserRole;
constexpr int kIdRole = Qt::UserRole + 1;

QString fillLabel(const Project& project, const Fill& fill) {
  auto name = [&](std::int32_t id) {
    const Tuft* t = project.findTuft(id);
    return t ? tuftLabel(*t) : QObject::tr("missing %1").arg(id);
  };
  const QString title =
      fill.name.empty() ? QObject::tr("Fill %1").arg(fill.id) : QString::fromStdString(fill.name);
  if (fill.start == fill.end) return QObject::tr("%1: around %2").arg(title, name(fill.start));
  return QObject::tr("%1: %2 to %3").arg(title, name(fill.start), name(fill.end));
}

void labelTuft(QTreeWidgetItem& item, const Tuft& t) {
  item.setText(0, tuftLabel(t));
  QString info = QObject::tr("%1 pts  d %2  p %3").arg(t.points.size()).arg(t.d).arg(t.p);
  if (t.fill) info += QObject::tr(", baked from fill %1").arg(*t.fill);
  if (t.mirrorOf) info += QObject::tr(", twin of %1").arg(*t.mirrorOf);
  item.setText(1, info);
  item.setData(0, kKindRole, TuftTree::kTuftRow);
  item.setData(0, kIdRole, t.id);
  item.setData(0, Qt::DecorationRole, QColor(t.color.r, t.color.g, t.color.b));
}

void labelGroup(QTreeWidgetItem& item, const TuftGroup& group) {
  item.setText(0, QString::fromStdString(groupLabel(group)));
  QString info = QObject::tr("%1 tufts").arg(group.tufts.size());
  if (group.hidden) info += QObject::tr(", hidden");
  if (group.locked) info += QObject::tr(", locked");
  item.setText(1, info);
  item.setData(0, kKindRole, TuftTree::kGroupRow);
  item.setData(0, kIdRole, group.id);
  QFont font = item.font(0);
  font.setBold(true);
  item.setFont(0, font);
  // A hidden group's rows are greyed (they stay selectable, to show or edit them).
  const QBrush text = group.hidden ? QBrush(Qt::gray) : QBrush();
  item.setForeground(0, text);
  item.setForeground(1, text);
}

void labelFill(QTreeWidgetItem& item, const Project& project, const Fill& fill,
               std::size_t generated) {
  item.setText(0, fillLabel(project, fill));
  item.setText(1, QObject::tr("%1 tufts").arg(generated));
  item.setData(0, kKindRole, TuftTree::kFillRow);
  item.setData(0, kIdRole, fill.id);
}

} // namespace

QString tuftLabel(const Tuft& tuft) {
  const QString name = QString::fromStdString(tuft.name);
  return name.isEmpty() ? QObject::tr("Tuft %1").arg(tuft.id)
                        : QObject::tr("%1 (%2)").arg(name).arg(tuft.id);
}

TuftTree::TuftTree(QWidget* parent) : QTreeWidget(parent) {
  setObjectName("tuftTree");
  setColumnCount(2);
  setHeaderLabels({tr("Tuft"), tr("Info")});
  header()->setSectionResizeMode(0, QHeaderView::Stretch);
  header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  header()->setStretchLastSection(false);
  setUniformRowHeights(true);
  setSelectionMode(QAbstractItemView::ExtendedSelection);
  connect(this, &QTreeWidget::itemSelectionChanged, this, &TuftTree::userSelectionChanged);
}

bool TuftTree::rebuild(const Document& document) {
  const Project& project = document.project();
  std::vector<std::pair<int, std::int32_t>> rows;
  rows.reserve(document.hairstyle().tufts.size() + project.fills.size() + project.groups.size());
  std::vector<std::vector<std::int32_t>> generated;
  generated.reserve(project.fills.size());
  for (const TuftGroup& g : project.groups) {
    rows.emplace_back(kGroupRow, g.id);
    for (std::int32_t id : g.tufts) rows.emplace_back(kTuftRow, id);
  }
  for (const Tuft& t : project.tufts)
    if (!groupOf(project, t.id)) rows.emplace_back(kTuftRow, t.id);
  for (const Fill& f : project.fills) {
    rows.emplace_back(kFillRow, f.id);
    generated.push_back(document.generatedTufts(f.id));
    for (std::int32_t id : generated.back()) rows.emplace_back(kGeneratedRow, id);
  }

  auto label = [&](QTreeWidgetItem& item, int kind, std::int32_t id, std::size_t fill) {
    switch (kind) {
    case kGroupRow:
      labelGroup(item, *project.findGroup(id));
      break;
    case kTuftRow:
      labelTuft(item, *project.findTuft(id));
      break;
    case kFillRow:
      labelFill(item, project, project.fills[fill], generated[fill].size());
      break;
    default:
      break;
    }
  };

  if (rows == rows_) {
    // The same rows: new labels only (a slider step renames nothing but the info column).
    std::size_t fill = 0;
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      label(*items_[i], rows_[i].first, rows_[i].second, fill);
      if (rows_[i].first == kFillRow) ++fill;
    }
    repaintRows();
    return false;
  }
  rows_ = std::move(rows);

  std::set<std::int32_t> expanded;
  std::set<std::int32_t> collapsed;
  for (int i = 0; i < topLevelItemCount(); ++i) {
    const QTreeWidgetItem* item = topLevelItem(i);
    const int kind = item->data(0, kKindRole).toInt();
    if (kind == kFillRow && item->isExpanded()) expanded.insert(item->data(0, kIdRole).toInt());
    if (kind == kGroupRow && !item->isExpanded()) collapsed.insert(item->data(0, kIdRole).toInt());
  }
  // Every row is made before any goes into the list, and the list takes them in one insertion:
  // one layout for a list of thousands of generated tufts.
  items_.clear();
  items_.reserve(rows_.size());
  QList<QTreeWidgetItem*> items;
  QTreeWidgetItem* parent = nullptr; // the group or fill whose rows follow
  std::size_t fill = 0;
  for (const auto& [kind, id] : rows_) {
    auto* item = new QTreeWidgetItem;
    items_.push_back(item);
    if (kind == kGeneratedRow) {
      const std::int32_t fillId = project.fills[fill - 1].id;
      item->setText(0, tr("Generated %1").arg(id));
      item->setText(1, tr("fill %1").arg(fillId));
      item->setData(0, kKindRole, kGeneratedRow);
      item->setData(0, kIdRole, id);
      parent->addChild(item);
      continue;
    }
    label(*item, kind, id, fill);
    if (kind == kTuftRow && parent && parent->data(0, kKindRole).toInt() == kGroupRow &&
        groupOf(project, id) && groupOf(project, id)->id == parent->data(0, kIdRole).toInt()) {
      parent->addChild(item);
      continue;
    }
    items.push_back(item);
    parent = (kind == kGroupRow || kind == kFillRow) ? item : nullptr;
    if (kind == kFillRow) ++fill;
  }
  showing_ = true;
  clear();
  addTopLevelItems(items);
  for (QTreeWidgetItem* item : items) {
    const int kind = item->data(0, kKindRole).toInt();
    const std::int32_t id = item->data(0, kIdRole).toInt();
    if (kind == kFillRow && expanded.count(id)) item->setExpanded(true);
    if (kind == kGroupRow && !collapsed.count(id)) item->setExpanded(true);
  }
  showing_ = false;
  repaintRows();
  return true;
}

void TuftTree::repaintRows() {
  // After a change made in response to input through the window system (a Delete key, a
  // click), the view left the rows it no longer had on the screen below the row under the
  // pointer until the next resize (seen with Qt 5.15 on X11, the 3D view's OpenGL widget in the
  // same window; the QTest deleteRepaintsTheList shows it). The list is small: repaint it all.
  viewport()->update();
}

void TuftTree::showSelection(const Selection& s, const std::vector<std::int32_t>& tufts) {
  showing_ = true;
  QTreeWidgetItem* current = currentItem();
  const bool keepCurrent = current && current->isSelected();
  const std::set<std::int32_t> chosen(tufts.begin(), tufts.end());
  clearSelection();
  QTreeWidgetItem* primary = nullptr;
  bool currentSelected = false;
  for (QTreeWidgetItemIterator it(this); *it; ++it) {
    const int kind = (*it)->data(0, kKindRole).toInt();
    const std::int32_t id = (*it)->data(0, kIdRole).toInt();
    bool match = (s.kind == Selection::Kind::Fill && kind == kFillRow && id == s.id) ||
                 (s.kind == Selection::Kind::Tuft && (kind == kTuftRow || kind == kGeneratedRow) &&
                  id == s.id);
    if (match && !primary) primary = *it;
    if (kind == kTuftRow && chosen.count(id)) match = true;
    if (kind == kGroupRow && !chosen.empty() && (*it)->childCount() > 0) {
      bool all = true;
      for (int c = 0; c < (*it)->childCount() && all; ++c)
        all = chosen.count((*it)->child(c)->data(0, kIdRole).toInt()) > 0;
      match = all;
    }
    // An empty group's row the user selected stays selected (it stands for no tuft): Rename
    // and Ungroup apply to it.
    if (kind == kGroupRow && (*it)->childCount() == 0)
      match = *it == current && keepCurrent && chosen.empty() && s.kind == Selection::Kind::None;
    if (match) {
      (*it)->setSelected(true);
      if (*it == current && keepCurrent) currentSelected = true;
    }
  }
  if (currentSelected) {
    // The row the user clicked (a group's) stays the current one.
  } else if (primary) {
    // A tuft of a collapsed group: the group's row is scrolled to (scrolling to the tuft's row,
    // as a new current row also does, would expand the group: a collapsed group stays so).
    QTreeWidgetItem* parent = primary->parent();
    const bool folded =
        parent && parent->data(0, kKindRole).toInt() == kGroupRow && !parent->isExpanded();
    const bool scrolls = hasAutoScroll();
    if (folded) setAutoScroll(false);
    setCurrentItem(primary, 0, QItemSelectionModel::NoUpdate);
    setAutoScroll(scrolls);
    scrollToItem(folded ? parent : primary);
  }
  showing_ = false;
}

std::int32_t TuftTree::currentGroup() const {
  const QTreeWidgetItem* item = currentItem();
  if (!item || !item->isSelected() || item->data(0, kKindRole).toInt() != kGroupRow) return 0;
  return item->data(0, kIdRole).toInt();
}

void TuftTree::userSelectionChanged() {
  if (showing_) return;
  const QList<QTreeWidgetItem*> items = selectedItems();
  if (items.isEmpty()) {
    emit selected({});
    return;
  }
  const auto kindOf = [](const QTreeWidgetItem* item) { return item->data(0, kKindRole).toInt(); };
  const auto idOf = [](const QTreeWidgetItem* item) {
    return static_cast<std::int32_t>(item->data(0, kIdRole).toInt());
  };
  if (items.size() == 1 && kindOf(items.front()) != kGroupRow) {
    const int kind = kindOf(items.front());
    emit selected(
        {kind == kFillRow ? Selection::Kind::Fill : Selection::Kind::Tuft, idOf(items.front())});
    return;
  }
  // Several rows, or a group: the drawn tufts among them (a group's row stands for its tufts).
  std::vector<std::int32_t> tufts;
  auto add = [&](std::int32_t id) {
    if (std::find(tufts.begin(), tufts.end(), id) == tufts.end()) tufts.push_back(id);
  };
  for (const QTreeWidgetItem* item : items) {
    if (kindOf(item) == kTuftRow) add(idOf(item));
    if (kindOf(item) == kGroupRow)
      for (int c = 0; c < item->childCount(); ++c) add(idOf(item->child(c)));
  }
  std::int32_t primary = 0;
  if (const QTreeWidgetItem* current = currentItem(); current && current->isSelected()) {
    if (kindOf(current) == kTuftRow) primary = idOf(current);
    if (kindOf(current) == kGroupRow && current->childCount() > 0)
      primary = idOf(current->child(0));
  }
  emit selectedTufts(tufts, primary);
}

} // namespace tuft::modeler
