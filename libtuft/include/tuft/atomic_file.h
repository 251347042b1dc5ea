#pragma once
//! \file atomic_file.h
//! The one way libtuft and its front ends write a file: atomically, so that whatever happens
//! (a full disk, a failing writer, a crash or a SIGKILL at any moment) the file holds either
//! its old content or the complete new one (docs/reliability.md, "The atomic writer").
//!
//! Before anything is written the target is checked (checkOutputPath): it must be a regular
//! file or absent, and not a file the command reads (CommandInputs). A write goes to a new
//! temporary file in the folder of the file it replaces, named ".<name>.tmp-<pid>-<n><ext>"
//! (hidden, named after its target, <name> shortened so that the whole fits in the 255 bytes
//! of a file name, ending in the target's extension in lower case because some writers, VTK's
//! PLY writer among them, append theirs to any other name; created exclusively, so an
//! existing file or link of that name is never written through). When the data is complete the
//! temporary file gets the mode of the file it replaces (a new file: 0666 less the umask), is
//! flushed to the disk (fsync), renamed over the target, and the folder is flushed too. Writing to
//! a symbolic link replaces the file at the end of its chain of links and keeps the link. On any
//! failure the temporary file is removed, the target is left as it was, and a tuft::IoError
//! "<prefix>: <reason>" is thrown, the prefix being "cannot write <path>" unless the caller gives
//! another one and the reason the system's ("No space left on device", "Permission denied") or one
//! of checkOutputPath's. A process killed before the rename cannot remove its temporary file; that
//! is all it can leave behind.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace tuft {

//! The files a command reads (its project, its head, a baseline picture), declared to the
//! writer: while a CommandInputs lives, no write of this process through this file
//! (checkOutputPath, AtomicFile, writeFileAtomically, TemporaryFolder) replaces one of them,
//! whatever path names it (a symbolic link, a hard link, "./x" for "x": files are told apart
//! by device and inode). A front end makes one per command and adds each input as soon as it
//! knows its path, before it writes anything (docs/reliability.md, "Outputs"). Several may
//! live at once; each removes its files when destroyed. Thread-safe.
class CommandInputs {
public:
  CommandInputs();
  ~CommandInputs();
  CommandInputs(const CommandInputs&) = delete;
  CommandInputs& operator=(const CommandInputs&) = delete;

  //! Declares the file at `path` (through its links) as read, as `role` ("the project", "the
  //! head", "the baseline"), named so in the refusal. A path that names no file yet (a
  //! baseline that does not exist) declares nothing.
  void add(const std::string& path, const std::string& role);

private:
  unsigned id_;
};

//! Refuses cheaply, before any work, what could not be written to `path`. Throws
//! RefusedOutput (an IoError: what was named cannot be an output) "<prefix>: <reason>"
//! (prefix as above) with the reason
//! - "not a file name": empty, or ending in a separator, "." or "..";
//! - "Is a directory": the file that would be replaced is a folder;
//! - "not a regular file": it is a device, a FIFO or a socket;
//! - "it is <role> this command reads[ (<its path>)]": a file a CommandInputs declared;
//! and IoError with the reason
//! - "folder <folder> does not exist" (the folder of the file that would be replaced);
//! - the system's reason when the folder cannot be written ("Permission denied", "Read-only
//!   file system") or the links cannot be followed ("Too many levels of symbolic links").
//! A path that passes can still fail later (the disk fills up), with an IoError.
void checkOutputPath(const std::string& path, const std::string& prefix = "");

//! The file a write to `path` replaces: `path` itself, or, when it is a symbolic link, the
//! file at the end of its chain of links (which need not exist yet). Relative link contents
//! are taken relative to the link's folder. Throws IoError as checkOutputPath.
std::string resolveOutputPath(const std::string& path, const std::string& prefix = "");

//! One atomic write, for writers that need the temporary file's name (VTK's and Assimp's write
//! to a file name) or several steps. The constructor checks the path (checkOutputPath) and
//! creates the empty temporary file; the data goes into it by `write` or by any writer given
//! temporaryPath(); `commit` puts it in place. Destroyed uncommitted (a failure, an
//! exception), it removes the temporary file and leaves the target as it was.
class AtomicFile {
public:
  //! `prefix` starts every error message; empty: "cannot write <path>".
  explicit AtomicFile(const std::string& path, const std::string& prefix = "");
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  //! The path as given.
  const std::string& path() const { return path_; }
  //! The file the commit replaces (resolveOutputPath).
  const std::string& target() const { return target_; }
  //! The temporary file, in target()'s folder.
  const std::string& temporaryPath() const { return temporary_; }
  //! The mode the committed file gets: the replaced file's, or for a new file 0666 less the
  //! umask. setMode changes it (the .bin of a .gltf takes the .gltf's).
  unsigned mode() const { return mode_; }
  void setMode(unsigned mode) { mode_ = mode & 07777; }

  //! Makes `bytes` the whole content of the temporary file (whatever a writer put there
  //! before), written through one descriptor with every short write continued and every
  //! error (ENOSPC: "No space left on device") thrown as IoError. The commit then checks that
  //! the file still has exactly this size.
  void write(std::string_view bytes);

  //! Puts the temporary file in place: checks its size (`expectedSize` when given: the size a
  //! writer says it wrote, e.g. a binary STL's 84 + 50 n; else the size of the last `write`;
  //! else it must not be empty: "nothing was written"), gives it its mode, fsyncs it, renames
  //! it over target() and fsyncs the folder. A size that differs is reported as "No space
  //! left on device" when the file system is full, else as "<n> of <m> bytes were written";
  //! a file of no known size on a file system left full is refused as "No space left on
  //! device" too (a writer that does not check its writes stops exactly there).
  //! Throws IoError; the target is then left as it was.
  void commit(std::optional<std::uintmax_t> expectedSize = std::nullopt);

  //! Throws IoError "<prefix>: <reason>" (for a writer's own checks).
  [[noreturn]] void fail(const std::string& reason) const;
  //! For a file a writer left short or failed to write (VTK's and Assimp's writers lose the
  //! system's error): throws IoError "<prefix>: No space left on device" when the file system
  //! is full, else the system's error that a write of 64 KiB to the temporary file and its
  //! fsync give now ("Input/output error", "Disk quota exceeded"), else "<prefix>: <reason>".
  [[noreturn]] void failShort(const std::string& reason) const;
  //! Whether the file system of the target has no free block left for this process (a writer
  //! that failed there most likely failed for that).
  bool onFullFileSystem() const;

private:
  std::string path_;
  std::string prefix_;
  std::string target_;
  std::string temporary_;
  unsigned mode_ = 0;                     // the mode the committed file gets
  std::optional<std::uintmax_t> written_; // size of the last write()
  bool committed_ = false;
};

//! Writes `bytes` to `path` atomically (AtomicFile::write, then commit).
void writeFileAtomically(const std::string& path, std::string_view bytes,
                         const std::string& prefix = "");

//! Runs `write(temporaryPath)` to produce the file, then commits it (AtomicFile). A file left
//! empty is "nothing was written"; a tuft::Error from `write` is passed on as it is, any
//! other std::exception becomes IoError "<prefix>: <its what()>".
void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& temporaryPath)>& write,
                         const std::string& prefix = "");

//! A new, empty folder beside the file a write to `path` replaces, named like the temporary
//! files (".<name>.tmp-<pid>-<n>"), for writers that produce several files at once (a .gltf
//! and its .bin); removed with what is left in it when destroyed.
class TemporaryFolder {
public:
  explicit TemporaryFolder(const std::string& path, const std::string& prefix = "");
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::string& path() const { return folder_; }

private:
  std::string folder_;
};

} // namespace tuft
