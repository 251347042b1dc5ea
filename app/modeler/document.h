#pragma once
//! \file document.h
//! The modeler's document: a project, its head with the ray queries, every tuft after the
//! fills ran, and the swept hair as one vtkPolyData. Edits replace the whole project state
//! (so undo can restore it exactly), but only tufts whose geometry changed are swept again:
//! the library's sweep cache (tuft/sweep_cache.h) keys each swept tuft by its geometry and
//! survives renumbering, so editing one tuft in a thousand re-sweeps that tuft and the fills
//! that depend on it, nothing else, and writes only their ranges when the layout is kept.

#include "tuft/hairstyle.h"
#include "tuft/head.h"
#include "tuft/mesh.h"
#include "tuft/project.h"
#include "tuft/sweep_cache.h"

#include <QObject>
#include <QString>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class QUndoStack;

namespace tuft::modeler {

//! A head as loaded, with what the modeler needs of it. Shared between states: undoing a
//! head import does not read the file again.
struct HeadData {
  tuft::HeadReference reference;              //!< as in the project (paths absolute)
  tuft::HeadMesh mesh;                        //!< the head in the modelling frame
  std::unique_ptr<tuft::HeadSurface> surface; //!< ray queries on `mesh`
  vtkSmartPointer<vtkPolyData> polyData;      //!< the head for rendering and picking
};

//! Timings of the last rebuild, in milliseconds.
struct RebuildTiming {
  double expand = 0;    //!< running the fills
  double sweep = 0;     //!< sweeping the tufts not in the cache
  double merge = 0;     //!< merging the tufts into one mesh
  double convert = 0;   //!< converting the mesh to vtkPolyData
  int swept = 0;        //!< tufts swept
  int reused = 0;       //!< tufts taken from the cache
  bool patched = false; //!< merge and convert were an in-place update of the changed tufts' ranges
};

//! Everything a project makes, built off the GUI thread when it takes long.
struct DocumentState {
  tuft::Project project;                //!< head paths absolute
  std::shared_ptr<const HeadData> head; //!< its head
  tuft::Hairstyle hairstyle;            //!< user tufts then generated ones
  tuft::SweepCache sweep;               //!< every hairstyle tuft swept alone (sweep_cache.h)
  tuft::HairMesh mesh;                  //!< the merged hair (see mergeAt)
  RebuildTiming timing;                 //!< how long the build took
  std::vector<std::shared_ptr<const HeadData>> recentHeads; //!< heads kept for undo, newest first
  //! Set by a build against a previous state, the current one: `mesh` is then still to be made
  //! at install, in that state's mesh arrays (its ranges of `changedTufts`, hairstyle indices,
  //! rewritten when timing.patched says the layout is the same; merged anew into its arrays
  //! otherwise, which spares new memory), and the hair polydata updated to it the same way.
  //! Document::install does it.
  const DocumentState* mergeAt = nullptr;
  std::vector<std::size_t> changedTufts; //!< see mergeAt
};

//! The project being edited, and what it makes.
class Document : public QObject {
  Q_OBJECT
public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  //! The project as edited; relative head paths are made absolute on load (against the
  //! project's folder) and relative again on save.
  const tuft::Project& project() const { return state_->project; }
  //! The file the project was read from or saved to; empty for a new project.
  const QString& path() const { return path_; }
  //! The head.
  const HeadData& head() const { return *state_->head; }
  //! User tufts, then every fill's generated tufts.
  const tuft::Hairstyle& hairstyle() const { return state_->hairstyle; }
  //! The swept hair, merged.
  const tuft::HairMesh& mesh() const { return state_->mesh; }
  //! The swept hair as one vtkPolyData with a "Colors" array. The object stays the same for
  //! the life of the document (its content is replaced), so mappers keep following it.
  vtkPolyData* hairPolyData() const { return hairData_; }
  //! Timings of the last rebuild.
  const RebuildTiming& lastTiming() const { return state_->timing; }
  //! The undo history of this document.
  QUndoStack* undoStack() const { return undo_; }

  //! Any tuft of the hairstyle (user or generated) by id; null when there is none.
  const tuft::Tuft* findTuft(std::int32_t id) const;
  //! The fill that generated the tuft `id`; nullopt for user tufts and unknown ids.
  std::optional<std::int32_t> generatingFill(std::int32_t id) const;
  //! The ids of the tufts a fill generated, in order.
  std::vector<std::int32_t> generatedTufts(std::int32_t fillId) const;
  //! The swept mesh of one tuft alone (indices from 0); null for an unknown id.
  const tuft::HairMesh* tuftMesh(std::int32_t id) const;
  //! Whether the undo stack is at the saved state.
  bool isModified() const;

  //! Builds everything a project makes. `projectDir` resolves relative head paths (they are
  //! made absolute in the result). `previous` lends its head and swept tufts when they still
  //! fit. Throws tuft::Error (InvalidInput for a bad project or fill, IoError for a head
  //! that cannot be read). Thread-safe: touches no Document. The hair polydata is made or
  //! updated when the state is installed (adopt, change, setProject).
  static std::unique_ptr<DocumentState> build(const tuft::Project& project,
                                              const std::string& projectDir,
                                              const DocumentState* previous, int threads = 0);
  //! Reads a project file and builds it (see build). Thread-safe.
  static std::unique_ptr<DocumentState> read(const std::string& path, int threads = 0);
  //! An empty project on the builtin head (the mannequin, else the first bundled head).
  static tuft::Project emptyProject();

  //! Replaces the whole document by a built state (after read or build): the undo history
  //! is cleared, the document is unmodified, `path` is its file (empty for none).
  void adopt(std::unique_ptr<DocumentState> state, const QString& path);

  //! Makes `project` the current one without touching the undo history (undo commands and
  //! live previews use this). Throws tuft::Error when it cannot be built; the document is
  //! then unchanged.
  void setProject(const tuft::Project& project);

  //! The undoable edit: builds `after` (throws tuft::Error, the document unchanged, nothing
  //! pushed) and pushes a command from the current project to it. Commands with the same
  //! non-empty `mergeKey` in a row become one undo step (a slider drag).
  void change(const QString& text, const tuft::Project& after, const QString& mergeKey = {});
  //! As change, with a state built already (off the GUI thread, see build).
  void change(const QString& text, std::unique_ptr<DocumentState> built);
  //! The current state (for build's `previous`).
  const DocumentState* state() const { return state_.get(); }
  //! As change, with `before` as the state to return to on undo (after a live drag that
  //! already showed `after` through setProject).
  void change(const QString& text, const tuft::Project& before, const tuft::Project& after);

  //! Writes the project to `path` (head paths relative to its folder) atomically, and
  //! makes it the document's file. Throws tuft::Error; the document is then unchanged.
  void save(const QString& path);
  //! The project as it would be saved to a file in `folder` (head paths relative to it).
  tuft::Project projectForFolder(const std::string& folder) const;

signals:
  //! The project changed: tufts, fills or head; the hair polydata is up to date.
  void projectChanged();
  //! The head changed (a new project or an import).
  void headChanged();
  //! The file name changed (open, save as, new).
  void pathChanged();
  //! Undo or redo could not rebuild a state (a head file vanished, say).
  void failed(const QString& message);

private:
  //! Makes `state` the current one: its mesh merged or patched (mergeAt), the hair polydata
  //! updated to it.
  void install(std::unique_ptr<DocumentState> state);

  std::unique_ptr<DocumentState> state_;
  vtkSmartPointer<vtkPolyData> hairData_;
  QString path_;
  QUndoStack* undo_ = nullptr;
};

//! The folder of a project file ("." for a bare name, empty for an empty path).
std::string projectFolder(const QString& path);

} // namespace tuft::modeler
