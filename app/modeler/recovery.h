#pragma once
//! \file recovery.h
//! Crash recovery: while the modeler runs, the project is written now and then to a
//! recovery file in the application's data folder; a clean exit removes it. Each running
//! modeler holds a lock file beside its recovery file, so a recovery file whose lock nobody
//! holds was left by a modeler that did not exit cleanly, and the next start offers it.

#include "tuft/project.h"

#include <QDateTime>
#include <QLockFile>
#include <QString>

#include <memory>
#include <vector>

namespace tuft::modeler {

//! A recovery file left behind.
struct RecoveryFile {
  QString path;         //!< the recovery project file
  QString originalPath; //!< the project file it was editing (empty: never saved)
  QDateTime written;    //!< when it was last written
};

//! The recovery file of one running modeler.
class Recovery {
public:
  //! Uses `folder` (created if missing); empty: QStandardPaths::AppDataLocation/recovery.
  explicit Recovery(const QString& folder = {});
  ~Recovery();

  //! Writes the project (head paths relative to folder()) and the file it belongs to.
  //! Errors are swallowed: recovery must never get in the way of editing.
  void write(const tuft::Project& project, const QString& originalPath);
  //! Removes this modeler's recovery file (on a clean exit, or after a save).
  void discard();
  //! The folder in use.
  const QString& folder() const { return folder_; }
  //! This modeler's recovery project file.
  QString path() const;

  //! Recovery files of modelers that are no longer running, newest first.
  std::vector<RecoveryFile> orphans() const;
  //! Reads a recovery file. Throws tuft::Error.
  static tuft::Project read(const RecoveryFile& file);
  //! Deletes a recovery file and its companions.
  static void remove(const RecoveryFile& file);

private:
  QString folder_;
  QString session_;
  std::unique_ptr<QLockFile> lock_;
};

} // namespace tuft::modeler
