//! \file mainwindow_fill.cpp
//! The main window and the fill panel's choices: the 3D view's preview of the span while the
//! ends and the direction are chosen (fillpreview.h), the panel's note on it, and the guard
//! that keeps a Start and End made the same tuft on the way to other ends from making a fill
//! once around the head (docs/modeler.md, "Fills").

#include "mainwindow.h"

#include "document.h"
#include "fillpreview.h"
#include "hairview.h"
#include "panels.h"

#include "tuft/fill_span.h"
#include "tuft/head.h"

#include <glm/geometric.hpp>

namespace tuft::modeler {

bool MainWindow::unconfirmedFullCircle(const Fill& current, const Fill& values) const {
  return values.start == values.end && current.start != current.end && !fullCircleConfirmed_;
}

void MainWindow::confirmFullCircle() {
  fullCircleConfirmed_ = true;
  editSelectedFill(QString());
  fullCircleConfirmed_ = false;
  updateFillPreview();
}

void MainWindow::updateFillPreview() {
  const Project& project = document_->project();
  const Fill values = fillPanel_->values();
  const Tuft* start = project.findTuft(values.start);
  const Tuft* end = project.findTuft(values.end);
  const HeadData& head = document_->head();
  if (!choosingFill_ || !start || !end || !head.surface) {
    if (fillPreview_->shown()) view_->scheduleRender();
    fillPreview_->hide();
    fillPanel_->setNote({}, false);
    fillPanel_->offerFullCircle(false);
    return;
  }
  const std::int32_t selected = selectedFillId();
  const Fill* current = selected ? project.findFill(selected) : nullptr;
  Fill fill = values;
  fill.id = current ? current->id : project.nextFillId();
  const FillSpanPreview preview =
      previewFillSpan(fill, *start, *end, *head.surface, project.settings);
  const Bounds bounds = headBounds(head.mesh);
  fillPreview_->show(preview, head.surface->center(), glm::length(bounds.max - bounds.min));
  view_->scheduleRender();

  // The note: why the fill would be refused, then a face crossing, then a full circle, else
  // what the fill makes.
  const bool pending = current && unconfirmedFullCircle(*current, values);
  fillPanel_->offerFullCircle(pending);
  QString note;
  bool warning = true;
  if (!preview.refused.empty()) {
    note = panelFillMessage(QString::fromStdString(preview.refused));
  } else if (preview.face.any()) {
    note = faceCrossingText(preview.face);
  } else {
    warning = false;
    const int around = preview.span.count, all = int(preview.roots.size());
    note = (around == 1 ? tr("The fill makes 1 tuft around the head")
                        : tr("The fill makes %1 tufts around the head").arg(around)) +
           (values.start == values.end ? tr(", once round") : QString()) +
           tr(" (%1 in all).").arg(all);
  }
  if (pending) {
    note += "\n" + tr("Start and End are the same tuft: the fill is not changed until you "
                      "press Go once around (or choose another End tuft).");
    warning = true;
  } else if (!current && values.start == values.end) {
    note += "\n" + tr("Start and End are the same tuft: New fill goes once around the head.");
  }
  fillPanel_->setNote(note, warning);
}

} // namespace tuft::modeler
