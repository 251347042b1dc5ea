#include "tuft/atomic_file.h"

#include "tuft/error.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <vector>

namespace tuft {

namespace fs = std::filesystem;

namespace {

// The most links followed, as the kernel's own limit (MAXSYMLINKS) on Linux.
constexpr int kMaxLinks = 40;

std::string systemReason(int error) {
  return std::strerror(error);
}

std::string prefixFor(const std::string& path, const std::string& prefix) {
  return prefix.empty() ? "cannot write " + path : prefix;
}

[[noreturn]] void failWith(const std::string& prefix, const std::string& reason) {
  throw IoError(prefix + ": " + reason);
}

// What was named as the output cannot be one: the caller's mistake, not the system's.
[[noreturn]] void refuseWith(const std::string& prefix, const std::string& reason) {
  throw RefusedOutput(prefix + ": " + reason);
}

// --- The files the commands of this process read (CommandInputs) ---------------------------

struct DeclaredInput {
  unsigned owner; // the CommandInputs that declared it
  dev_t device;
  ino_t inode;
  std::string role; // "the project"
  std::string path; // as given
};

std::mutex& inputsMutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<DeclaredInput>& declaredInputs() {
  static std::vector<DeclaredInput> inputs;
  return inputs;
}

// Refuses `target` (resolved, existing, described by `info`) when a command reads it.
void refuseInput(const std::string& path, const struct stat& info, const std::string& prefix) {
  const std::lock_guard<std::mutex> lock(inputsMutex());
  for (const DeclaredInput& input : declaredInputs()) {
    if (input.device != info.st_dev || input.inode != info.st_ino) continue;
    refuseWith(prefix, "it is " + input.role + " this command reads" +
                           (input.path == path ? std::string() : " (" + input.path + ")"));
  }
}

std::string folderOf(const std::string& file) {
  const fs::path folder = fs::path(file).parent_path();
  return folder.empty() ? std::string(".") : folder.string();
}

bool isFileName(const std::string& path) {
  if (path.empty() || path.back() == '/') return false;
  const std::string name = fs::path(path).filename().string();
  return !name.empty() && name != "." && name != "..";
}

// Follows `path`'s chain of symbolic links to the file a rename over it must replace.
std::string resolve(const std::string& path, const std::string& prefix) {
  if (!isFileName(path)) refuseWith(prefix, "not a file name");
  std::string current = path;
  for (int links = 0;; ++links) {
    struct stat info {};
    if (::lstat(current.c_str(), &info) != 0) {
      // A missing file (or folder: checked next) is a new file.
      if (errno == ENOENT || errno == ENOTDIR) return current;
      failWith(prefix, systemReason(errno));
    }
    if (!S_ISLNK(info.st_mode)) return current;
    if (links == kMaxLinks) failWith(prefix, systemReason(ELOOP));
    std::vector<char> buffer(PATH_MAX + 1);
    const ssize_t length = ::readlink(current.c_str(), buffer.data(), buffer.size() - 1);
    if (length < 0) failWith(prefix, systemReason(errno));
    const fs::path link(std::string(buffer.data(), static_cast<std::size_t>(length)));
    current =
        link.is_absolute() ? link.string() : (fs::path(current).parent_path() / link).string();
    if (!isFileName(current)) refuseWith(prefix, systemReason(EISDIR));
  }
}

// checkOutputPath's checks on the resolved target; returns the target.
std::string check(const std::string& path, const std::string& prefix) {
  const std::string target = resolve(path, prefix);
  const std::string folder = folderOf(target);
  struct stat info {};
  if (::stat(folder.c_str(), &info) != 0) {
    if (errno == ENOENT || errno == ENOTDIR)
      failWith(prefix, "folder " + folder + " does not exist");
    failWith(prefix, systemReason(errno));
  }
  if (!S_ISDIR(info.st_mode)) failWith(prefix, "folder " + folder + " does not exist");
  if (::stat(target.c_str(), &info) == 0) {
    if (S_ISDIR(info.st_mode)) refuseWith(prefix, systemReason(EISDIR));
    // A FIFO would block the writer, a device would take the data and never be replaced.
    if (!S_ISREG(info.st_mode)) refuseWith(prefix, "not a regular file");
    // `bake P -o P`, `export -o` the head, `render -o B --baseline B`: the rename would
    // replace what the command reads (or has read, and compares with).
    refuseInput(path, info, prefix);
  }
  // The temporary file is created in the folder and renamed there.
  if (::access(folder.c_str(), W_OK | X_OK) != 0) failWith(prefix, systemReason(errno));
  return target;
}

std::string lowerExtension(const std::string& file) {
  std::string extension = fs::path(file).extension().string();
  for (char& c : extension)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return extension;
}

// The longest file name (NAME_MAX on Linux's file systems).
constexpr std::size_t kMaxFileName = 255;

// ".<name>.tmp-<pid>-<n><suffix>" beside `target`: unique per process and call, so that two
// writes of one file (two threads, two programs) never share a temporary. <name> is cut short
// (at a whole UTF-8 character) when the whole would not fit in a file name: a target of 255
// bytes is still writable.
std::string temporaryName(const std::string& target, const std::string& suffix) {
  static std::atomic<unsigned> counter{0};
  const fs::path file(target);
  std::string name = file.filename().string();
  const std::string tail =
      ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + suffix;
  const std::size_t room = kMaxFileName - std::min(kMaxFileName - 1, tail.size() + 1);
  if (name.size() > room) {
    std::size_t cut = room;
    while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) --cut;
    name.resize(cut);
  }
  return (file.parent_path() / ("." + name + tail)).string();
}

bool writeAll(int fd, std::string_view bytes, int& error) {
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      error = errno;
      return false;
    }
    if (written == 0) { // no progress and no error: the file system is full
      error = ENOSPC;
      return false;
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  return true;
}

// Whether the file system holding `folder` has no block left for this process.
bool fileSystemFull(const std::string& folder) {
  struct statvfs info {};
  if (::statvfs(folder.c_str(), &info) != 0) return false;
  return (::geteuid() == 0 ? info.f_bfree : info.f_bavail) == 0;
}

// Makes the folder's entries (a rename, a removal) durable. A failure loses nothing that was
// asked for (the rename is done), so it is not reported.
void syncFolder(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

// The error a write of 64 KiB at the end of `file`, and its fsync, give now; 0 when both work.
int probeWrite(const std::string& file) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_APPEND | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return errno;
  const std::string block(64 * 1024, '\0');
  int error = 0;
  if (!writeAll(fd, block, error)) {
    ::close(fd);
    return error;
  }
  if (::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  return error;
}

} // namespace

CommandInputs::CommandInputs() {
  static std::atomic<unsigned> counter{0};
  id_ = ++counter;
}

CommandInputs::~CommandInputs() {
  const std::lock_guard<std::mutex> lock(inputsMutex());
  std::vector<DeclaredInput>& inputs = declaredInputs();
  inputs.erase(std::remove_if(inputs.begin(), inputs.end(),
                              [&](const DeclaredInput& input) { return input.owner == id_; }),
               inputs.end());
}

void CommandInputs::add(const std::string& path, const std::string& role) {
  struct stat info {};
  if (path.empty() || ::stat(path.c_str(), &info) != 0) return;
  const std::lock_guard<std::mutex> lock(inputsMutex());
  declaredInputs().push_back({id_, info.st_dev, info.st_ino, role, path});
}

void checkOutputPath(const std::string& path, const std::string& prefix) {
  (void)check(path, prefixFor(path, prefix));
}

std::string resolveOutputPath(const std::string& path, const std::string& prefix) {
  return resolve(path, prefixFor(path, prefix));
}

// ---------------------------------------------------------------------------------------------

AtomicFile::AtomicFile(const std::string& path, const std::string& prefix)
    : path_(path), prefix_(prefixFor(path, prefix)) {
  target_ = check(path_, prefix_);
  const std::string extension = lowerExtension(target_);
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temporary_ = temporaryName(target_, extension);
    // O_EXCL: never write through an existing file or link of that name. 0666: the kernel
    // applies the umask, which gives the mode of a new file.
    fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) {
      const int error = errno;
      temporary_.clear();
      fail(systemReason(error));
    }
  }
  if (fd < 0) {
    temporary_.clear();
    fail(systemReason(EEXIST));
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0) {
    const int error = errno;
    ::close(fd);
    ::unlink(temporary_.c_str()); // no destructor runs for a constructor that throws
    temporary_.clear();
    fail(systemReason(error));
  }
  mode_ = info.st_mode & 07777;
  ::close(fd);
  // Keep the permissions of the file being replaced.
  if (::stat(target_.c_str(), &info) == 0 && S_ISREG(info.st_mode)) mode_ = info.st_mode & 07777;
}

AtomicFile::~AtomicFile() {
  if (!committed_ && !temporary_.empty()) ::unlink(temporary_.c_str());
}

void AtomicFile::fail(const std::string& reason) const {
  failWith(prefix_, reason);
}

bool AtomicFile::onFullFileSystem() const {
  return fileSystemFull(folderOf(target_));
}

void AtomicFile::failShort(const std::string& reason) const {
  if (onFullFileSystem()) fail(systemReason(ENOSPC));
  // The writer's own report ("nothing was written", "Failed to write scene data!") hides why;
  // the file system tells it again (the temporary is removed after this anyway).
  const int error = temporary_.empty() ? 0 : probeWrite(temporary_);
  fail(error != 0 ? systemReason(error) : reason);
}

void AtomicFile::write(std::string_view bytes) {
  // O_NOFOLLOW: the temporary may have been replaced by a writer, never by a link we follow.
  const int fd = ::open(temporary_.c_str(), O_WRONLY | O_TRUNC | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) fail(systemReason(errno));
  int error = 0;
  if (!writeAll(fd, bytes, error)) {
    ::close(fd);
    fail(systemReason(error));
  }
  // Network file systems may report a failed write only here.
  if (::close(fd) != 0) fail(systemReason(errno));
  written_ = bytes.size();
}

void AtomicFile::commit(std::optional<std::uintmax_t> expectedSize) {
  if (committed_) return;
  const int fd = ::open(temporary_.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) fail(errno == ENOENT ? std::string("nothing was written") : systemReason(errno));
  const auto failClosing = [&](const std::string& reason) {
    ::close(fd);
    fail(reason);
  };
  struct stat info {};
  if (::fstat(fd, &info) != 0) failClosing(systemReason(errno));
  if (!S_ISREG(info.st_mode)) failClosing("not a regular file");
  const auto size = static_cast<std::uintmax_t>(info.st_size);
  const std::optional<std::uintmax_t> expected = expectedSize ? expectedSize : written_;
  // A writer that does not check its writes (a FILE* or an ofstream) stops short on a full
  // disk: say so when that is what happened.
  if (expected && size != *expected) {
    ::close(fd);
    const std::string reason =
        std::to_string(size) + " of " + std::to_string(*expected) + " bytes were written";
    if (size < *expected) failShort(reason);
    fail(reason);
  }
  if (!expected && size == 0) {
    ::close(fd);
    failShort("nothing was written");
  }
  // A file whose size nobody claims, ending where the file system did.
  if (!expected && onFullFileSystem()) {
    ::close(fd);
    fail(systemReason(ENOSPC));
  }
  if (::fchmod(fd, static_cast<mode_t>(mode_)) != 0) failClosing(systemReason(errno));
  // fsync before rename: after a crash the name holds either the old or the new complete
  // file, never one whose data did not reach the disk.
  if (::fsync(fd) != 0) failClosing(systemReason(errno));
  if (::close(fd) != 0) fail(systemReason(errno));
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) fail(systemReason(errno));
  committed_ = true;
  syncFolder(folderOf(target_));
}

void writeFileAtomically(const std::string& path, std::string_view bytes,
                         const std::string& prefix) {
  AtomicFile file(path, prefix);
  file.write(bytes);
  file.commit();
}

void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string&)>& write,
                         const std::string& prefix) {
  AtomicFile file(path, prefix);
  try {
    write(file.temporaryPath());
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    file.fail(e.what());
  }
  file.commit();
}

// ---------------------------------------------------------------------------------------------

TemporaryFolder::TemporaryFolder(const std::string& path, const std::string& prefix) {
  const std::string shown = prefixFor(path, prefix);
  const std::string target = check(path, shown);
  for (int attempt = 0; attempt < 100 && folder_.empty(); ++attempt) {
    const std::string name = temporaryName(target, "");
    if (::mkdir(name.c_str(), 0700) == 0) {
      folder_ = name;
    } else if (errno != EEXIST) {
      failWith(shown, systemReason(errno));
    }
  }
  if (folder_.empty()) failWith(shown, systemReason(EEXIST));
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code error;
  fs::remove_all(folder_, error);
}

} // namespace tuft
