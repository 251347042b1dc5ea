#include "commands.h"

#include "document.h"

#include "tuft/error.h"

#include <utility>

namespace tuft::modeler {

namespace {
// One id for every mergeable command; mergeWith compares the keys.
constexpr int kMergeableId = 0x7475;
} // namespace

ProjectCommand::ProjectCommand(Document* document, const QString& text, tuft::Project before,
                               tuft::Project after, QString mergeKey)
    : document_(document), before_(std::move(before)), after_(std::move(after)),
      mergeKey_(std::move(mergeKey)) {
  setText(text);
}

void ProjectCommand::apply(const tuft::Project& project) {
  // The document already shows `project` when the command is first pushed.
  if (document_->project() == project) return;
  try {
    document_->setProject(project);
  } catch (const tuft::Error& e) {
    // Both states were built once, so only the world outside can fail here (a head file
    // that is gone); the document keeps what it shows.
    emit document_->failed(QString::fromStdString(e.what()));
  }
}

void ProjectCommand::undo() {
  apply(before_);
}

void ProjectCommand::redo() {
  apply(after_);
}

int ProjectCommand::id() const {
  return mergeKey_.isEmpty() ? -1 : kMergeableId;
}

bool ProjectCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const ProjectCommand*>(other);
  if (!next || next->mergeKey_ != mergeKey_ || next->document_ != document_) return false;
  after_ = next->after_;
  return true;
}

} // namespace tuft::modeler
