//! \file kill_test.cpp
//! Kills a process with SIGKILL at random moments while it writes a file, many times, and
//! checks after every kill that the file on disk is whole (docs/reliability.md, "No work
//! lost"). Two modes:
//!
//!   kill_test save <save_victim> <folder> <kills>
//!     save_victim saves two large projects in turn to <folder>/victim.tuft.json. After each
//!     kill the file must be, byte for byte, one of the two projects' text (and load as it).
//!
//!   kill_test export <tuft> <head> <folder> <kills> <extension>
//!     `tuft export` writes a large hairstyle (kExportTufts tufts of victim project A on the
//!     head mesh <head>) to <folder>/out<extension>. After each kill the target must be absent
//!     (when it was absent before) or byte for byte the complete export.
//!     With the extension .gltf, the runs export two hairstyles in turn over each other's
//!     files, and after each kill out.gltf must be absent (when it was before) or one of the two
//!     complete exports, and the .bin it names must be there and hold that export's buffer
//!     (the pair is never mixed: scene_export.h).
//!
//! A SIGKILL leaves no chance to remove a temporary file. Such leftovers are allowed only
//! under the writer's recognisable name (".<target name>.tmp-<pid>-<n><ext>", tuft/atomic_file.h),
//! never under the target's; they are counted and removed. So is a .bin that no .gltf names
//! (a kill between the renames of a glTF pair). The kill moments are random but reproducible:
//! $TUFT_KILL_SEED (default 1) seeds them. The test fails, too, when the kills never landed
//! inside a write, since it would then have shown nothing.

#include "victim_projects.h"

#include "tuft/error.h"
#include "tuft/project.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

[[noreturn]] void fail(const std::string& message) {
  std::cerr << "kill_test: " << message << "\n";
  std::exit(1);
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::mt19937_64 randomEngine() {
  const char* seed = std::getenv("TUFT_KILL_SEED");
  const unsigned long value = seed && *seed ? std::strtoul(seed, nullptr, 10) : 1;
  std::cout << "seed " << value << " (TUFT_KILL_SEED)\n";
  return std::mt19937_64(value);
}

// A running child whose stdout may be read through a pipe.
struct Child {
  pid_t pid = -1;
  int output = -1; // read end of its stdout, or -1
};

// Starts `argv` with stdin from /dev/null, stderr to /dev/null unless `keepStderr`, and
// stdout to a pipe (`pipeStdout`) or /dev/null.
Child spawn(const std::vector<std::string>& argv, bool pipeStdout, bool keepStderr) {
  int fds[2] = {-1, -1};
  if (pipeStdout && ::pipe(fds) != 0) fail(std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  if (pipeStdout) {
    posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
  } else {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  }
  if (!keepStderr) posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  Child child;
  const int error = ::posix_spawn(&child.pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) fail("cannot start " + argv[0] + ": " + std::strerror(error));
  if (pipeStdout) {
    ::close(fds[1]);
    child.output = fds[0];
  }
  return child;
}

// Waits for the child; returns its wait status.
int reap(Child& child) {
  int status = 0;
  while (::waitpid(child.pid, &status, 0) < 0) {
    if (errno != EINTR) fail(std::string("waitpid: ") + std::strerror(errno));
  }
  if (child.output >= 0) ::close(child.output);
  child = Child{};
  return status;
}

// Reads the child's stdout up to the first newline; false at end of file.
bool readLine(const Child& child, std::string& line) {
  line.clear();
  char c = 0;
  for (;;) {
    const ssize_t got = ::read(child.output, &c, 1);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    if (c == '\n') return true;
    line += c;
  }
}

void sleepMicroseconds(long us) {
  std::this_thread::sleep_for(std::chrono::microseconds(us));
}

// The names in `folder` other than `keep`; each must match `temporary` (a leftover of a
// killed write), which is then removed. Returns how many there were.
int removeLeftovers(const fs::path& folder, const std::vector<std::string>& keep,
                    const std::regex& temporary, int kill) {
  int count = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (std::find(keep.begin(), keep.end(), name) != keep.end()) continue;
    if (!std::regex_match(name, temporary))
      fail("kill " + std::to_string(kill) + ": an unexpected file was left: " + name);
    fs::remove_all(entry.path()); // a writer's temporary folder too
    ++count;
  }
  return count;
}

std::string escapeForRegex(const std::string& text) {
  static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
  return std::regex_replace(text, special, R"(\$&)");
}

void resetFolder(const fs::path& folder) {
  fs::remove_all(folder);
  fs::create_directories(folder);
}

// --- save ------------------------------------------------------------------------------------

int runSave(const std::string& victim, const fs::path& folder, int kills) {
  resetFolder(folder);
  const fs::path path = folder / "victim.tuft.json";
  const tuft::Project projects[2] = {tuft::reliability::victimProject(0),
                                     tuft::reliability::victimProject(1)};
  const std::string texts[2] = {tuft::serializeProject(projects[0]),
                                tuft::serializeProject(projects[1])};
  // One save here, to size the delays to this machine.
  const Clock::time_point before = Clock::now();
  tuft::saveProject(projects[0], path.string());
  const long saveUs =
      std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - before).count();
  std::cout << "one save of " << texts[0].size() << " bytes takes " << saveUs / 1000.0 << " ms\n";

  std::mt19937_64 random = randomEngine();
  std::uniform_int_distribution<long> delay(0, 3 * saveUs);
  const std::regex temporary("\\." + escapeForRegex(path.filename().string()) +
                             "\\.tmp-[0-9]+-[0-9]+\\.json");
  int found[2] = {0, 0}, leftovers = 0;
  for (int kill = 0; kill < kills; ++kill) {
    Child child = spawn({victim, path.string()}, true, true);
    std::string line;
    if (!readLine(child, line) || line != "ready")
      fail("kill " + std::to_string(kill) + ": save_victim did not start (" + line + ")");
    sleepMicroseconds(delay(random));
    ::kill(child.pid, SIGKILL);
    const int status = reap(child);
    if (!WIFSIGNALED(status) || WTERMSIG(status) != SIGKILL)
      fail("kill " + std::to_string(kill) + ": save_victim ended before it was killed");

    const std::string text = readFile(path);
    const int which = text == texts[0] ? 0 : text == texts[1] ? 1 : -1;
    if (which < 0)
      fail("kill " + std::to_string(kill) + ": " + path.string() + " is neither project (" +
           std::to_string(text.size()) + " bytes)");
    try {
      if (!(tuft::loadProject(path.string()) == projects[which]))
        fail("kill " + std::to_string(kill) + ": the file does not load as the project it holds");
    } catch (const tuft::Error& e) {
      fail("kill " + std::to_string(kill) + ": the file does not load: " + e.what());
    }
    ++found[which];
    leftovers += removeLeftovers(folder, {path.filename().string()}, temporary, kill) > 0;
  }
  std::cout << kills << " kills: the file was always whole (project A " << found[0]
            << " times, project B " << found[1] << " times); " << leftovers
            << " kills left a temporary file, removed\n";
  if (found[0] == 0 || found[1] == 0 || leftovers == 0)
    fail("the kills never landed inside a write or after a finished one; the test showed nothing");
  fs::remove_all(folder);
  return 0;
}

// --- export ----------------------------------------------------------------------------------

// Tufts of the exported hairstyle: about 2 MB as .vtp, 18 MB as .obj.
constexpr std::size_t kExportTufts = 30;

int runExport(const std::string& tuftProgram, const fs::path& head, const fs::path& folder,
              int kills, const std::string& extension) {
  resetFolder(folder);
  // The project and its head, side by side in the folder.
  fs::copy_file(head, folder / head.filename());
  tuft::Project project = tuft::reliability::victimProject(0);
  project.tufts.resize(kExportTufts);
  project.head.builtin.clear();
  project.head.path = head.filename().string();
  const fs::path projectPath = folder / "large.tuft.json";
  tuft::saveProject(project, projectPath.string());
  const fs::path target = folder / ("out" + extension);
  const fs::path reference = folder / ("reference" + extension);
  const std::vector<std::string> keep = {head.filename().string(), projectPath.filename().string(),
                                         target.filename().string(), reference.filename().string()};

  const Clock::time_point before = Clock::now();
  Child first =
      spawn({tuftProgram, "export", projectPath.string(), "-o", reference.string()}, false, true);
  const int firstStatus = reap(first);
  const long runUs =
      std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - before).count();
  if (!WIFEXITED(firstStatus) || WEXITSTATUS(firstStatus) != 0) fail("the reference export failed");
  const std::string complete = readFile(reference);
  std::cout << "one export of " << complete.size() << " bytes takes " << runUs / 1000.0 << " ms\n";

  std::mt19937_64 random = randomEngine();
  std::uniform_int_distribution<long> delay(0, runUs * 6 / 5);
  const std::regex temporary("\\." + escapeForRegex(target.filename().string()) +
                             "\\.tmp-[0-9]+-[0-9]+" + escapeForRegex(extension));
  int absent = 0, whole = 0, finished = 0, leftovers = 0;
  for (int kill = 0; kill < kills; ++kill) {
    // Every other run replaces a complete file rather than creating one.
    const bool existed = kill % 2 == 1;
    fs::remove(target);
    if (existed) fs::copy_file(reference, target);
    Child child =
        spawn({tuftProgram, "export", projectPath.string(), "-o", target.string()}, false, false);
    sleepMicroseconds(delay(random));
    ::kill(child.pid, SIGKILL);
    const int status = reap(child);
    if (WIFEXITED(status)) {
      if (WEXITSTATUS(status) != 0) fail("kill " + std::to_string(kill) + ": the export failed");
      ++finished;
    }
    std::error_code error;
    if (!fs::exists(target, error)) {
      if (existed) fail("kill " + std::to_string(kill) + ": the complete file was removed");
      ++absent;
    } else if (readFile(target) != complete) {
      fail("kill " + std::to_string(kill) + ": " + target.string() + " is incomplete (" +
           std::to_string(fs::file_size(target)) + " of " + std::to_string(complete.size()) +
           " bytes)");
    } else {
      ++whole;
    }
    leftovers += removeLeftovers(folder, keep, temporary, kill) > 0;
  }
  std::cout << kills << " kills of `tuft export` to " << extension << ": the target was absent "
            << absent << " times and complete " << whole << " times (" << finished
            << " runs finished first); " << leftovers << " kills left a temporary file, removed\n";
  if (leftovers == 0)
    fail("no kill landed inside the writing of the file; the test showed nothing");
  fs::remove_all(folder);
  return 0;
}

// --- export of a .gltf and its .bin -------------------------------------------------------------

// The .bin a .gltf names (its one buffer's uri), or "" when it names none.
std::string bufferName(const std::string& gltf) {
  static const std::regex uri(R"re("uri": "([^"]*)")re");
  std::smatch match;
  return std::regex_search(gltf, match, uri) ? match[1].str() : std::string();
}

int runExportGltf(const std::string& tuftProgram, const fs::path& head, const fs::path& folder,
                  int kills) {
  resetFolder(folder);
  fs::copy_file(head, folder / head.filename());
  const fs::path target = folder / "out.gltf";
  // Two hairstyles whose buffers differ, each exported once beside a copy of the head under
  // the name the runs use, so that the .gltf names the .bin exactly as theirs will.
  std::string gltf[2], bin[2], binName[2];
  fs::path projectPath[2];
  long runUs = 0;
  for (int which = 0; which < 2; ++which) {
    tuft::Project project = tuft::reliability::victimProject(which);
    project.tufts.resize(kExportTufts);
    project.head.builtin.clear();
    project.head.path = head.filename().string();
    projectPath[which] = folder / (which == 0 ? "a.tuft.json" : "b.tuft.json");
    tuft::saveProject(project, projectPath[which].string());
    const fs::path reference = folder / (which == 0 ? "reference-a" : "reference-b");
    fs::create_directory(reference);
    const Clock::time_point before = Clock::now();
    Child child = spawn({tuftProgram, "export", projectPath[which].string(), "-o",
                         (reference / target.filename()).string()},
                        false, true);
    const int status = reap(child);
    runUs = std::max<long>(
        runUs,
        std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - before).count());
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) fail("a reference export failed");
    gltf[which] = readFile(reference / target.filename());
    binName[which] = bufferName(gltf[which]);
    if (binName[which].empty()) fail("the reference .gltf names no .bin");
    bin[which] = readFile(reference / binName[which]);
  }
  if (binName[0] == binName[1]) fail("the two hairstyles have one buffer name");
  std::cout << "one export of " << gltf[0].size() << " + " << bin[0].size() << " bytes takes "
            << runUs / 1000.0 << " ms\n";

  std::mt19937_64 random = randomEngine();
  std::uniform_int_distribution<long> delay(0, runUs * 6 / 5);
  const std::regex temporary(
      R"(\.out(\.gltf|\.[0-9a-f]{16}\.bin)\.tmp-[0-9]+-[0-9]+(\.gltf|\.bin)?)");
  const std::regex unnamedBin(R"(out\.[0-9a-f]{16}\.bin)");
  int absent = 0, found[2] = {0, 0}, finished = 0, leftovers = 0, unnamed = 0;
  bool present = false;
  for (int kill = 0; kill < kills; ++kill) {
    // Each run replaces what the last one left: the other hairstyle's pair, mostly.
    const int which = kill % 2;
    Child child = spawn({tuftProgram, "export", projectPath[which].string(), "-o", target.string()},
                        false, false);
    // Every fifth run (A and B in turn) is left to finish, so that each hairstyle's pair is
    // replaced by the other's however slow a loaded machine makes the runs against the
    // reference time the delays are drawn from.
    if (kill % 5 != 4) {
      sleepMicroseconds(delay(random));
      ::kill(child.pid, SIGKILL);
    }
    const int status = reap(child);
    if (WIFEXITED(status)) {
      if (WEXITSTATUS(status) != 0) fail("kill " + std::to_string(kill) + ": the export failed");
      ++finished;
    }
    const std::string at = "kill " + std::to_string(kill) + ": ";
    std::error_code error;
    std::vector<std::string> keep = {head.filename().string(), "a.tuft.json", "b.tuft.json",
                                     "reference-a", "reference-b"};
    if (!fs::exists(target, error)) {
      if (present) fail(at + "the complete .gltf was removed");
      ++absent;
    } else {
      const std::string text = readFile(target);
      const int is = text == gltf[0] ? 0 : text == gltf[1] ? 1 : -1;
      if (is < 0)
        fail(at + target.string() + " is neither export (" + std::to_string(text.size()) +
             " bytes)");
      if (readFile(folder / binName[is]) != bin[is])
        fail(at + "the .gltf names " + binName[is] + ", which does not hold its buffer (" +
             (fs::exists(folder / binName[is], error) ? "other bytes" : "missing") + ")");
      ++found[is];
      present = true;
      keep.push_back(target.filename().string());
      keep.push_back(binName[is]);
    }
    // A .bin nothing names: the kill fell between the renames of a pair.
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
      const std::string name = entry.path().filename().string();
      if (std::find(keep.begin(), keep.end(), name) == keep.end() &&
          std::regex_match(name, unnamedBin)) {
        fs::remove(entry.path());
        ++unnamed;
      }
    }
    leftovers += removeLeftovers(folder, keep, temporary, kill) > 0;
  }
  std::cout << kills << " kills of `tuft export` to .gltf: out.gltf was absent " << absent
            << " times, hairstyle A " << found[0] << " times and B " << found[1]
            << " times, always with its own .bin (" << finished
            << " runs finished, every fifth one left to); " << leftovers
            << " kills left a temporary file, " << unnamed << " a .bin no .gltf named; removed\n";
  if (leftovers == 0)
    fail("no kill landed inside the writing of the files; the test showed nothing");
  if (found[0] == 0 || found[1] == 0) fail("the pair was never replaced by the other hairstyle's");
  fs::remove_all(folder);
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.size() == 4 && args[0] == "save") return runSave(args[1], args[2], std::stoi(args[3]));
    if (args.size() == 6 && args[0] == "export" && args[5] == ".gltf")
      return runExportGltf(args[1], args[2], args[3], std::stoi(args[4]));
    if (args.size() == 6 && args[0] == "export")
      return runExport(args[1], args[2], args[3], std::stoi(args[4]), args[5]);
  } catch (const std::exception& e) {
    fail(e.what());
  }
  std::cerr << "usage: kill_test save <save_victim> <folder> <kills>\n"
               "       kill_test export <tuft> <head> <folder> <kills> <extension>\n";
  return 2;
}
