#pragma once
//! \file commands.h
//! The undo command of the modeler. Every edit stores the whole project before and after it:
//! a project is small (control points and parameters; the generated tufts and the swept hair
//! are rebuilt from it, mostly from the sweep cache), so a snapshot is cheap, and undo and redo
//! restore each state exactly (Project ==), which a chain of deltas could drift from.

#include "tuft/project.h"

#include <QString>
#include <QUndoCommand>

namespace tuft::modeler {

class Document;

//! One undo step: the project before and after an edit.
class ProjectCommand : public QUndoCommand {
public:
  //! `mergeKey`: a following command with the same non-empty key merges into this one (the
  //! steps of one slider drag become one undo step).
  ProjectCommand(Document* document, const QString& text, tuft::Project before, tuft::Project after,
                 QString mergeKey);

  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

  const tuft::Project& before() const { return before_; }
  const tuft::Project& after() const { return after_; }

private:
  void apply(const tuft::Project& project);

  Document* document_;
  tuft::Project before_;
  tuft::Project after_;
  QString mergeKey_;
};

} // namespace tuft::modeler
