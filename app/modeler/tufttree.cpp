#include "tufttree.h"

#include "document.h"

#include <QHeaderView>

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
  setSelectionMode(QAbstractItemView::SingleSelection);
  connect(this, &QTreeWidget::itemSelectionChanged, this, &TuftTree::userSelectionChanged);
}

bool TuftTree::rebuild(const Document& document) {
  const Project& project = document.project();
  std::vector<std::pair<int, std::int32_t>> rows;
  rows.reserve(document.hairstyle().tufts.size() + project.fills.size());
  std::vector<std::vector<std::int32_t>> generated;
  generated.reserve(project.fills.size());
  for (const Tuft& t : project.tufts) rows.emplace_back(kTuftRow, t.id);
  for (const Fill& f : project.fills) {
    rows.emplace_back(kFillRow, f.id);
    generated.push_back(document.generatedTufts(f.id));
    for (std::int32_t id : generated.back()) rows.emplace_back(kGeneratedRow, id);
  }

  if (rows == rows_) {
    // The same rows: new labels only (a slider step renames nothing but the info column).
    int top = 0;
    for (const Tuft& t : project.tufts) labelTuft(*topLevelItem(top++), t);
    for (std::size_t f = 0; f < project.fills.size(); ++f)
      labelFill(*topLevelItem(top++), project, project.fills[f], generated[f].size());
    repaintRows();
    return false;
  }
  rows_ = std::move(rows);

  std::set<std::int32_t> expanded;
  for (int i = 0; i < topLevelItemCount(); ++i) {
    const QTreeWidgetItem* item = topLevelItem(i);
    if (item->data(0, kKindRole).toInt() == kFillRow && item->isExpanded())
      expanded.insert(item->data(0, kIdRole).toInt());
  }
  // Every row is made before any goes into the list, and the list takes them in one insertion:
  // one layout for a list of thousands of generated tufts.
  QList<QTreeWidgetItem*> items;
  items.reserve(static_cast<int>(project.tufts.size() + project.fills.size()));
  for (const Tuft& t : project.tufts) {
    auto* item = new QTreeWidgetItem;
    labelTuft(*item, t);
    items.push_back(item);
  }
  for (std::size_t f = 0; f < project.fills.size(); ++f) {
    const Fill& fill = project.fills[f];
    auto* item = new QTreeWidgetItem;
    labelFill(*item, project, fill, generated[f].size());
    QList<QTreeWidgetItem*> children;
    children.reserve(static_cast<int>(generated[f].size()));
    for (std::int32_t id : generated[f]) {
      auto* child = new QTreeWidgetItem;
      child->setText(0, tr("Generated %1").arg(id));
      child->setText(1, tr("fill %1").arg(fill.id));
      child->setData(0, kKindRole, kGeneratedRow);
      child->setData(0, kIdRole, id);
      children.push_back(child);
    }
    item->addChildren(children);
    items.push_back(item);
  }
  showing_ = true;
  clear();
  addTopLevelItems(items);
  for (QTreeWidgetItem* item : items)
    if (expanded.count(item->data(0, kIdRole).toInt()) &&
        item->data(0, kKindRole).toInt() == kFillRow)
      item->setExpanded(true);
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

void TuftTree::showSelection(const Selection& s) {
  showing_ = true;
  clearSelection();
  for (QTreeWidgetItemIterator it(this); *it; ++it) {
    const int kind = (*it)->data(0, kKindRole).toInt();
    const std::int32_t id = (*it)->data(0, kIdRole).toInt();
    const bool match = (s.kind == Selection::Kind::Fill && kind == kFillRow && id == s.id) ||
                       (s.kind == Selection::Kind::Tuft && kind != kFillRow && id == s.id);
    if (match) {
      (*it)->setSelected(true);
      setCurrentItem(*it);
      scrollToItem(*it);
      break;
    }
  }
  showing_ = false;
}

void TuftTree::userSelectionChanged() {
  if (showing_) return;
  const QList<QTreeWidgetItem*> items = selectedItems();
  if (items.isEmpty()) {
    emit selected({});
    return;
  }
  const int kind = items.front()->data(0, kKindRole).toInt();
  const std::int32_t id = items.front()->data(0, kIdRole).toInt();
  emit selected({kind == kFillRow ? Selection::Kind::Fill : Selection::Kind::Tuft, id});
}

} // namespace tuft::modeler
