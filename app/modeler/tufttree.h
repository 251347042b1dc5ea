#pragma once
//! \file tufttree.h
//! The "Tufts and fills" list: every drawn tuft, then every fill with the tufts it generates
//! as its children. It is a view of the document: rebuilt from it after every change and every
//! undo, never edited row by row.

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
  enum RowKind { kTuftRow = 0, kFillRow = 1, kGeneratedRow = 2 };

  explicit TuftTree(QWidget* parent = nullptr);

  //! Shows the document's tufts and fills. When the rows are the same (kind and id) as
  //! before, the rows are relabelled in place, keeping scrolling and expansion (a slider
  //! drag); otherwise the list is made anew, fills that were expanded staying expanded, with
  //! no row selected (showSelection selects one). Returns whether it was made anew.
  bool rebuild(const Document& document);
  //! Selects the row of `selection` (none for Kind::None), without emitting selected.
  void showSelection(const Selection& selection);
  //! The rows as (kind, id), in order, children after their fill.
  const std::vector<std::pair<int, std::int32_t>>& rows() const { return rows_; }

signals:
  //! The user selected a row (Kind::None: the selection was cleared).
  void selected(const Selection& selection);

private:
  void userSelectionChanged();
  void repaintRows();

  std::vector<std::pair<int, std::int32_t>> rows_;
  bool showing_ = false; //!< set while the list itself changes the selection
};

//! "name (id)", or "Tuft id" for a tuft without a name.
QString tuftLabel(const tuft::Tuft& tuft);

} // namespace tuft::modeler
