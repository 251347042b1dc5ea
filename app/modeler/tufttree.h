#pragma once
//! \file tufttree.h
//! The "Tufts and fills" list: every group with its tufts as children (tuft/groups.h), the drawn
//! tufts in no group, then every fill with the tufts it generates as its children. It is a view
//! of the document: rebuilt from it after every change and every undo, never edited row by row.
//! Several rows are selected with Ctrl- and Shift-click; a group's row selects its tufts.

#include "tools.h"

#include <QTreeWidget>

#include <cstdint>
#include <utility>
#include <vector>

namespace tuft::modeler {

class Document;

//! The list of tufts and fills.
class TuftTree : public QTreeWidget {
  Q_OBJECT
public:
  //! What a row shows (Qt::UserRole of column 0); its id is under Qt::UserRole + 1.
  enum RowKind { kTuftRow = 0, kFillRow = 1, kGeneratedRow = 2, kGroupRow = 3 };

  explicit TuftTree(QWidget* parent = nullptr);

  //! Shows the document's groups, tufts and fills. When the rows are the same (kind and id) as
  //! before, the rows are relabelled in place, keeping scrolling and expansion (a slider
  //! drag); otherwise the list is made anew, fills that were expanded staying expanded and
  //! groups that were collapsed staying collapsed, with no row selected (showSelection selects
  //! them). Returns whether it was made anew.
  bool rebuild(const Document& document);
  //! Selects the rows of `selection` and of the user tufts `tufts` (with the row of each group
  //! whose tufts are all among them), without emitting selected; the primary one's row is the
  //! current one unless the current row is among the selected ones.
  void showSelection(const Selection& selection, const std::vector<std::int32_t>& tufts = {});
  //! The group whose row is the current one and selected; 0 for none.
  std::int32_t currentGroup() const;
  //! The rows as (kind, id), in order, children after their fill.
  const std::vector<std::pair<int, std::int32_t>>& rows() const { return rows_; }

signals:
  //! The user selected a row (Kind::None: the selection was cleared).
  void selected(const Selection& selection);
  //! The user selected several rows, or a group's row: the user tufts among them (a group's
  //! tufts for its row), `primary` the one of the current row (else the first).
  void selectedTufts(const std::vector<std::int32_t>& tufts, std::int32_t primary);

private:
  void userSelectionChanged();
  void repaintRows();

  std::vector<std::pair<int, std::int32_t>> rows_;
  std::vector<QTreeWidgetItem*> items_; //!< the item of each of rows_
  bool showing_ = false;                //!< set while the list itself changes the selection
};

//! "name (id)", or "Tuft id" for a tuft without a name.
QString tuftLabel(const tuft::Tuft& tuft);

} // namespace tuft::modeler
