// Injected faults (docs/reliability.md, "Injected faults"): the real `tuft` program run with
// fault_inject.so preloaded, which makes its writes, fsyncs, closes, renames, thread
// creations or large allocations fail on command. For every output format:
//
//   fault_test faults <tuft> <fault_inject.so> <project folder> <work folder> <format>
//
// exports (or bakes, for "tuft.json"; renders, for "png") the project once to make the old
// file, gives it mode 0600, then runs the command again under each fault. Each run must exit
// 1 with one line on stderr naming the file and the reason (the system's: "No space left on
// device", "Input/output error"), print nothing on stdout, and leave the folder exactly as it
// was: the old file byte for byte with its mode, nothing added. Then a run in which no thread
// can be started must succeed and keep the mode 0600.
//
//   fault_test fulldisk <tuft> <project folder> <work folder> <format>...
//
// does the same on a real full file system: a 4 MiB tmpfs mounted in the work folder (root,
// and a system that permits mount(2); else the test is skipped, exit status 77), holding the
// old file and filled up with another.

#include <fcntl.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  if (!ok) {
    ++failures;
    std::cerr << "FAILED: " << what << "\n";
  }
}

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

struct Run {
  int status = -1; // exit status, or 128 + signal
  std::string out, err;
};

// Runs `argv` with `env` added to the environment, stdout and stderr to files, for at most
// 120 s.
Run run(const std::vector<std::string>& argv, const std::vector<std::string>& env,
        const fs::path& scratch) {
  const fs::path outFile = scratch / "stdout.txt", errFile = scratch / "stderr.txt";
  const pid_t child = ::fork();
  if (child == 0) {
    const int out = ::open(outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    for (const std::string& e : env) ::putenv(const_cast<char*>(e.c_str()));
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::alarm(120);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  Run result;
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = readAll(outFile);
  result.err = readAll(errFile);
  return result;
}

// Every entry of a folder: its bytes and mode (a folder's entries as "<dir>").
using Snapshot = std::map<std::string, std::pair<std::string, unsigned>>;

Snapshot snapshot(const fs::path& folder) {
  Snapshot out;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    struct stat info {};
    ::lstat(entry.path().c_str(), &info);
    out[entry.path().filename().string()] = {S_ISREG(info.st_mode) ? readAll(entry.path())
                                                                   : std::string("<not a file>"),
                                             static_cast<unsigned>(info.st_mode & 07777)};
  }
  return out;
}

std::string describe(const Snapshot& before, const Snapshot& after) {
  std::string text;
  for (const auto& [name, entry] : after) {
    const auto old = before.find(name);
    if (old == before.end())
      text += " added " + name + ";";
    else if (old->second.first != entry.first)
      text += " changed " + name + ";";
    else if (old->second.second != entry.second)
      text += " mode of " + name + ";";
  }
  for (const auto& [name, entry] : before)
    if (!after.count(name)) text += " removed " + name + ";";
  return text;
}

std::string regexQuoted(const std::string& text) {
  return std::regex_replace(text, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)");
}

// The command that writes `output` in `folder`, for a format.
std::vector<std::string> command(const std::string& tuft, const fs::path& folder,
                                 const std::string& format, const fs::path& output) {
  const std::string project = (folder / "tiny.tuft.json").string();
  if (format == "tuft.json") return {tuft, "bake", project, "-o", output.string()};
  if (format == "png") return {tuft, "render", project, "-o", output.string(), "--size", "160x160"};
  return {tuft, "--threads", "4", "export", project, "-o", output.string()};
}

// The one line a failed write gives: "tuft: cannot write <path>: <reason>" (a project:
// "tuft: <path>: cannot save: <reason>").
std::regex failureLine(const std::string& format, const fs::path& output,
                       const std::string& reason) {
  std::string path = regexQuoted(output.string());
  // A .gltf's .bin is committed first, under a name of its own.
  if (format == "gltf")
    path = regexQuoted((output.parent_path() / "out.").string()) + "(gltf|[0-9a-f]{16}\\.bin)";
  if (format == "tuft.json") return std::regex("tuft: " + path + ": cannot save: " + reason + "\n");
  return std::regex("tuft: cannot write " + path + ": " + reason + "\n");
}

void prepare(const fs::path& projects, const fs::path& folder) {
  fs::remove_all(folder);
  fs::create_directories(folder);
  fs::copy_file(projects / "tiny.tuft.json", folder / "tiny.tuft.json");
  fs::copy_file(projects / "sphere-head.obj", folder / "sphere-head.obj");
}

struct Fault {
  std::string name;
  std::vector<std::string> env;
  std::string reason; // regex of the message's reason
};

int faults(const std::string& tuft, const std::string& shim, const fs::path& projects,
           const fs::path& work, const std::string& format) {
  const fs::path folder = work / format;
  const fs::path scratch = work / (format + ".runs");
  prepare(projects, folder);
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const fs::path output = folder / ("out." + format);
  const std::vector<std::string> argv = command(tuft, folder, format, output);

  const Run first = run(argv, {}, scratch);
  check(first.status == 0, format + ": the first run exits 0 (" + first.err + ")");
  if (first.status != 0) return 1;
  // A private file: every rewrite must keep its mode (the .bin of a .gltf included).
  for (const fs::directory_entry& entry : fs::directory_iterator(folder))
    if (entry.path().filename().string().rfind("out.", 0) == 0)
      fs::permissions(entry.path(), fs::perms::owner_read | fs::perms::owner_write);
  const Snapshot before = snapshot(folder);

  const std::string preload = "LD_PRELOAD=" + shim;
  // The file faults hit the temporaries only (".<name>.tmp-..."), not the inputs.
  const std::string onTemporaries = "TUFT_FAULT_PATH=.tmp-";
  std::vector<Fault> list = {
      {"a full disk at once", {"TUFT_FAULT_WRITE_AFTER=0"}, "No space left on device"},
      {"a full disk after 3000 bytes", {"TUFT_FAULT_WRITE_AFTER=3000"}, "No space left on device"},
      {"a write error after 3000 bytes",
       {"TUFT_FAULT_WRITE_AFTER=3000", "TUFT_FAULT_ERRNO=EIO"},
       "Input/output error"},
      {"a failing fsync", {"TUFT_FAULT_FSYNC=1", "TUFT_FAULT_ERRNO=EIO"}, "Input/output error"},
      {"a failing close", {"TUFT_FAULT_CLOSE=1", "TUFT_FAULT_ERRNO=EIO"}, "Input/output error"},
      {"a failing rename", {"TUFT_FAULT_RENAME=1", "TUFT_FAULT_ERRNO=EIO"}, "Input/output error"},
  };
  if (format == "gltf") {
    // The .bin is moved out of Assimp's folder (1), committed (2), then the .gltf (3).
    list.push_back({"a failing rename of the .bin",
                    {"TUFT_FAULT_RENAME=2", "TUFT_FAULT_ERRNO=EIO"},
                    "Input/output error"});
    list.push_back({"a failing rename of the .gltf after its .bin",
                    {"TUFT_FAULT_RENAME=3", "TUFT_FAULT_ERRNO=EIO"},
                    "Input/output error"});
  }
  if (format != "png") {
    // Allocations of more than 16 kB fail (reading or sweeping); for Assimp's formats also of more
    // than 100 kB (in the writer: its FBX writer ended the program there).
    list.push_back({"no memory for more than 16 kB", {"TUFT_FAULT_MALLOC_ABOVE=16000"}, ""});
    if (format == "gltf" || format == "glb" || format == "fbx")
      list.push_back({"no memory for more than 100 kB", {"TUFT_FAULT_MALLOC_ABOVE=100000"}, ""});
  }

  for (const Fault& fault : list) {
    std::vector<std::string> env = {preload, onTemporaries};
    env.insert(env.end(), fault.env.begin(), fault.env.end());
    const Run r = run(argv, env, scratch);
    const std::string what = format + ", " + fault.name;
    check(r.status == 1, what + ": exit status 1, not " + std::to_string(r.status));
    check(r.out.empty(), what + ": nothing on stdout, not '" + r.out + "'");
    if (!fault.reason.empty()) {
      check(std::regex_match(r.err, failureLine(format, output, fault.reason)),
            what + ": the message, not '" + r.err + "'");
    } else {
      // Out of memory: one line, naming the project or the output.
      check(std::regex_match(r.err, std::regex("tuft: [^\n]*(tiny\\.tuft\\.json|out\\." +
                                               regexQuoted(format) +
                                               ")[^\n]*(out of memory|writer failed)\n")),
            what + ": one line about the memory, not '" + r.err + "'");
    }
    const Snapshot after = snapshot(folder);
    check(after == before, what + ": the folder is as it was:" + describe(before, after));
  }

  // No thread can be started: the sweep runs on the calling thread and the export succeeds
  // (a private file stays private). Not for png: Mesa's llvmpipe waits forever for a thread
  // that never started (docs/reliability.md).
  if (format != "png") {
    const Run r = run(argv, {preload, "TUFT_FAULT_THREADS=0"}, scratch);
    check(r.status == 0, format + ", no threads: exit status 0, not " + std::to_string(r.status) +
                             " (" + r.err + ")");
    check(r.err.empty(), format + ", no threads: nothing on stderr, not '" + r.err + "'");
    const Snapshot after = snapshot(folder);
    check(after.size() == before.size(),
          format + ", no threads: no file added or removed:" + describe(before, after));
    for (const auto& [name, entry] : after) {
      const auto old = before.find(name);
      check(old != before.end() &&
                (entry.second == old->second.second || name.rfind("out.", 0) != 0),
            format + ", no threads: " + name + " was there and keeps its mode");
    }
  }
  fs::remove_all(scratch);
  if (failures == 0) fs::remove_all(folder);
  std::cout << format << ": " << list.size() + (format != "png") << " runs, " << failures
            << " failures\n";
  return failures == 0 ? 0 : 1;
}

int fullDisk(const std::string& tuft, const fs::path& projects, const fs::path& work,
             const std::vector<std::string>& formats) {
  fs::remove_all(work);
  // The project and its head lie on the small file system too (a baked project must lie in
  // its head's folder or above it).
  const fs::path disk = work / "disk", scratch = work / "runs";
  const fs::path& inputs = disk;
  fs::create_directories(disk);
  fs::create_directories(scratch);
  if (::mount("none", disk.c_str(), "tmpfs", 0, "size=4m") != 0) {
    std::cout << "skipped: no tmpfs can be mounted here (" << std::strerror(errno)
              << "; needs root and a system that permits mount(2))\n";
    return 77;
  }
  fs::copy_file(projects / "tiny.tuft.json", disk / "tiny.tuft.json");
  fs::copy_file(projects / "sphere-head.obj", disk / "sphere-head.obj");
  for (const std::string& format : formats) {
    for (const fs::directory_entry& entry : fs::directory_iterator(disk)) {
      const std::string name = entry.path().filename().string();
      if (name != "tiny.tuft.json" && name != "sphere-head.obj") fs::remove(entry.path());
    }
    const fs::path output = disk / ("out." + format);
    const std::vector<std::string> argv = command(tuft, inputs, format, output);
    const Run first = run(argv, {}, scratch);
    check(first.status == 0, format + ": the first run exits 0 (" + first.err + ")");
    // Fill the rest of the file system.
    {
      const int fd = ::open((disk / "filler").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const std::string block(4096, 'x');
      while (::write(fd, block.data(), block.size()) > 0) {
      }
      ::close(fd);
    }
    const Snapshot before = snapshot(disk);
    const Run r = run(argv, {}, scratch);
    const std::string what = format + " on a full tmpfs";
    check(r.status == 1, what + ": exit status 1, not " + std::to_string(r.status));
    check(std::regex_match(r.err, failureLine(format, output, "No space left on device")),
          what + ": the message, not '" + r.err + "'");
    const Snapshot after = snapshot(disk);
    check(after == before, what + ": the file system is as it was:" + describe(before, after));
  }
  ::umount(disk.c_str());
  if (failures == 0) fs::remove_all(work);
  std::cout << formats.size() << " formats on a full tmpfs, " << failures << " failures\n";
  return failures == 0 ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 6 && args[0] == "faults")
    return faults(args[1], args[2], args[3], args[4], args[5]);
  if (args.size() >= 5 && args[0] == "fulldisk")
    return fullDisk(args[1], args[2], args[3],
                    std::vector<std::string>(args.begin() + 4, args.end()));
  std::cerr << "usage: fault_test faults TUFT SHIM PROJECTS WORK FORMAT\n"
               "       fault_test fulldisk TUFT PROJECTS WORK FORMAT...\n";
  return 2;
}
