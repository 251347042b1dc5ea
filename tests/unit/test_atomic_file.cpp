// The atomic writer (tuft/atomic_file.h, docs/reliability.md "The atomic writer").
#include "tuft/atomic_file.h"
#include "tuft/error.h"

#include "files.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using tuft::AtomicFile;
using tuft::IoError;

namespace {

class AtomicFileTest : public ::testing::Test {
protected:
  std::string path(const std::string& name) const { return temp_.file(name); }
  // Every name in `folder` (the test's folder by default), hidden ones included, sorted.
  std::vector<std::string> entries(const fs::path& folder = {}) const {
    return tuft::test::listDir(folder.empty() ? dir_ : folder);
  }
  static std::string contents(const std::string& file) { return tuft::test::readFile(file); }
  static void writePlain(const std::string& file, const std::string& text) {
    tuft::test::writeFile(file, text);
  }
  static unsigned modeOf(const std::string& file) {
    struct stat info {};
    EXPECT_EQ(::stat(file.c_str(), &info), 0) << file;
    return info.st_mode & 07777;
  }
  // The message of the IoError `run` throws, or "" when it throws none.
  template <typename F> static std::string ioErrorOf(F run) {
    try {
      run();
    } catch (const IoError& e) {
      return e.what();
    }
    return "";
  }

  const tuft::test::TempDir temp_{"tuft-atomic"};
  const fs::path dir_ = temp_.path();
};

// Sets the umask for one test and puts the old one back.
struct Umask {
  explicit Umask(mode_t mask) : old(::umask(mask)) {}
  ~Umask() { ::umask(old); }
  mode_t old;
};

} // namespace

TEST_F(AtomicFileTest, WritesTheBytesAndLeavesNothingElse) {
  const std::string file = path("out.txt");
  tuft::writeFileAtomically(file, std::string("first\n"));
  EXPECT_EQ(contents(file), "first\n");
  tuft::writeFileAtomically(file, std::string("second, longer\n"));
  EXPECT_EQ(contents(file), "second, longer\n");
  tuft::writeFileAtomically(file, std::string());
  EXPECT_EQ(fs::file_size(file), 0u); // bytes may be none; a writer's file may not (below)
  EXPECT_EQ(entries(), std::vector<std::string>{"out.txt"});
}

TEST_F(AtomicFileTest, KeepsTheModeOfTheFileItReplaces) {
  const Umask mask(022);
  const std::string file = path("out.txt");
  writePlain(file, "old");
  ASSERT_EQ(::chmod(file.c_str(), 0640), 0);
  tuft::writeFileAtomically(file, std::string("new"));
  EXPECT_EQ(modeOf(file), 0640u);
  // A writer that makes its own file (VTK's, Assimp's) gets the mode too.
  ASSERT_EQ(::chmod(file.c_str(), 0604), 0);
  tuft::writeFileAtomically(file, [](const std::string& temporary) {
    fs::remove(temporary);
    std::ofstream(temporary) << "newer";
  });
  EXPECT_EQ(modeOf(file), 0604u);
  EXPECT_EQ(contents(file), "newer");
}

TEST_F(AtomicFileTest, ANewFileGetsTheModeTheUmaskGives) {
  const Umask mask(027);
  tuft::writeFileAtomically(path("a.txt"), std::string("a"));
  EXPECT_EQ(modeOf(path("a.txt")), 0640u); // 0666 & ~027
  tuft::writeFileAtomically(path("b.txt"), [](const std::string& t) { std::ofstream(t) << "b"; });
  EXPECT_EQ(modeOf(path("b.txt")), 0640u);
}

TEST_F(AtomicFileTest, ASymbolicLinkStaysALinkAndItsTargetIsReplaced) {
  fs::create_directory(dir_ / "links");
  writePlain(path("real.txt"), "old");
  // A relative link in another folder, and a link to that link.
  fs::create_symlink("../real.txt", dir_ / "links" / "first");
  fs::create_symlink("first", dir_ / "links" / "second");
  const std::string second = (dir_ / "links" / "second").string();
  EXPECT_EQ(tuft::resolveOutputPath(second), (dir_ / "links" / ".." / "real.txt").string());

  tuft::writeFileAtomically(second, std::string("new"));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(second)));
  EXPECT_EQ(fs::read_symlink(second), "first");
  EXPECT_EQ(fs::read_symlink(dir_ / "links" / "first"), "../real.txt");
  EXPECT_EQ(contents(path("real.txt")), "new");
  // The temporary file lay beside the target, not beside the link.
  EXPECT_EQ(entries(), (std::vector<std::string>{"links", "real.txt"}));
  EXPECT_EQ(entries(dir_ / "links"), (std::vector<std::string>{"first", "second"}));

  // A link to a file that does not exist yet creates that file.
  fs::create_symlink("made.txt", dir_ / "dangling");
  tuft::writeFileAtomically(path("dangling"), std::string("made"));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(path("dangling"))));
  EXPECT_EQ(contents(path("made.txt")), "made");
}

TEST_F(AtomicFileTest, CheckOutputPathRefusesWhatCannotBeWritten) {
  const auto check = [&](const std::string& p) {
    return ioErrorOf([&] { tuft::checkOutputPath(p); });
  };
  EXPECT_EQ(check(path("fine.txt")), "");
  writePlain(path("existing.txt"), "x");
  EXPECT_EQ(check(path("existing.txt")), "");

  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0644), 0);
  EXPECT_EQ(check(path("fifo")), "cannot write " + path("fifo") + ": not a regular file");
  EXPECT_EQ(check("/dev/null"), "cannot write /dev/null: not a regular file");
  fs::create_symlink("fifo", dir_ / "to-fifo"); // what the link leads to counts
  EXPECT_EQ(check(path("to-fifo")), "cannot write " + path("to-fifo") + ": not a regular file");

  fs::create_directory(dir_ / "folder");
  EXPECT_EQ(check(path("folder")), "cannot write " + path("folder") + ": Is a directory");
  EXPECT_EQ(check(path("none/x.txt")),
            "cannot write " + path("none/x.txt") + ": folder " + path("none") + " does not exist");
  EXPECT_EQ(check(path("existing.txt/x.txt")), "cannot write " + path("existing.txt/x.txt") +
                                                   ": folder " + path("existing.txt") +
                                                   " does not exist");
  EXPECT_EQ(check(""), "cannot write : not a file name");
  EXPECT_EQ(check(path("folder") + "/"), "cannot write " + path("folder") + "/: not a file name");
  fs::create_symlink("loop-b", dir_ / "loop-a");
  fs::create_symlink("loop-a", dir_ / "loop-b");
  EXPECT_EQ(check(path("loop-a")),
            "cannot write " + path("loop-a") + ": Too many levels of symbolic links");
  // Another prefix, for callers with their own wording.
  EXPECT_EQ(ioErrorOf([&] { tuft::checkOutputPath(path("fifo"), "fifo: cannot save"); }),
            "fifo: cannot save: not a regular file");

  // The writer refuses the same, before anything is created.
  EXPECT_EQ(ioErrorOf([&] { tuft::writeFileAtomically(path("fifo"), std::string("x")); }),
            "cannot write " + path("fifo") + ": not a regular file");
  EXPECT_EQ(entries(), (std::vector<std::string>{"existing.txt", "fifo", "folder", "loop-a",
                                                 "loop-b", "to-fifo"}));
}

TEST_F(AtomicFileTest, AFailingWriterLeavesTheOldFileAndNoTemporary) {
  const std::string file = path("out.vtp");
  writePlain(file, "old");
  std::string temporary;
  EXPECT_EQ(ioErrorOf([&] {
              tuft::writeFileAtomically(file, [&](const std::string& t) {
                temporary = t;
                std::ofstream(t) << "partial";
                throw std::runtime_error("disk on fire");
              });
            }),
            "cannot write " + file + ": disk on fire");
  // Hidden, beside the target, named after it, ending in its extension.
  EXPECT_TRUE(std::regex_match(
      temporary, std::regex(std::regex_replace(dir_.string(), std::regex("[.]"), "\\.") +
                            R"(/\.out\.vtp\.tmp-[0-9]+-[0-9]+\.vtp)")))
      << temporary;
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_EQ(contents(file), "old");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.vtp"});

  // A writer that writes nothing.
  EXPECT_EQ(ioErrorOf([&] { tuft::writeFileAtomically(file, [](const std::string&) {}); }),
            "cannot write " + file + ": nothing was written");
  // A writer that removes its file.
  EXPECT_EQ(ioErrorOf([&] {
              tuft::writeFileAtomically(file, [](const std::string& t) { fs::remove(t); });
            }),
            "cannot write " + file + ": nothing was written");
  // A tuft::Error is passed on as it is.
  EXPECT_THROW(
      tuft::writeFileAtomically(file, [](const std::string&) { throw tuft::InvalidInput("bad"); }),
      tuft::InvalidInput);
  EXPECT_EQ(contents(file), "old");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.vtp"});
}

TEST_F(AtomicFileTest, ASizeOtherThanTheWriterClaimsIsRefused) {
  const std::string file = path("out.stl");
  writePlain(file, "old");
  {
    AtomicFile out(file);
    std::ofstream(out.temporaryPath(), std::ios::binary) << "abc";
    EXPECT_EQ(ioErrorOf([&] { out.commit(5); }),
              "cannot write " + file + ": 3 of 5 bytes were written");
  }
  {
    // A writer that overwrote what write() put there.
    AtomicFile out(file);
    out.write("twelve bytes");
    std::ofstream(out.temporaryPath(), std::ios::binary) << "abc";
    EXPECT_EQ(ioErrorOf([&] { out.commit(); }),
              "cannot write " + file + ": 3 of 12 bytes were written");
  }
  {
    AtomicFile out(file);
    std::ofstream(out.temporaryPath(), std::ios::binary) << "abcde";
    out.commit(5);
  }
  EXPECT_EQ(contents(file), "abcde");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.stl"});
}

TEST_F(AtomicFileTest, AnUncommittedFileLeavesTheTargetAsItWas) {
  const std::string file = path("out.txt");
  writePlain(file, "old");
  {
    AtomicFile out(file);
    out.write("never committed");
    EXPECT_EQ(fs::path(out.temporaryPath()).parent_path(), dir_);
    EXPECT_EQ(entries().size(), 2u);
  }
  EXPECT_EQ(contents(file), "old");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.txt"});
}

TEST_F(AtomicFileTest, ATemporaryFolderGoesWithItsContents) {
  std::string folder;
  {
    const tuft::TemporaryFolder work(path("scene.gltf"));
    folder = work.path();
    EXPECT_TRUE(std::regex_match(fs::path(folder).filename().string(),
                                 std::regex(R"(\.scene\.gltf\.tmp-[0-9]+-[0-9]+)")))
        << folder;
    writePlain(folder + "/scene.bin", "data");
    EXPECT_TRUE(fs::is_directory(folder));
  }
  EXPECT_FALSE(fs::exists(folder));
  EXPECT_TRUE(entries().empty());
}

// A full disk: a 64 KiB tmpfs where the system allows mounting one (root, and a container that
// permits mount(2)); elsewhere a file size limit (RLIMIT_FSIZE), whose writes fail with EFBIG
// "File too large" at the same moment a full disk's fail with ENOSPC.
TEST_F(AtomicFileTest, AFullDiskLeavesTheOldFile) {
  const fs::path small = dir_ / "small";
  fs::create_directory(small);
  const bool mounted = ::mount("none", small.c_str(), "tmpfs", 0, "size=64k") == 0;
  const std::string file = (small / "out.txt").string();
  writePlain(file, "old");
  const std::string big(256 * 1024, 'x');
  std::string reason;
  rlimit before{};
  if (mounted) {
    reason = std::strerror(ENOSPC);
  } else {
    reason = std::strerror(EFBIG);
    ::signal(SIGXFSZ, SIG_IGN);
    ::getrlimit(RLIMIT_FSIZE, &before);
    rlimit limit = before;
    limit.rlim_cur = 64 * 1024;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limit), 0);
  }
  std::cout << (mounted ? "a 64 KiB tmpfs" : "RLIMIT_FSIZE of 64 KiB (no tmpfs could be mounted)")
            << "\n";
  const std::string bytesError = ioErrorOf([&] { tuft::writeFileAtomically(file, big); });
  // A writer that does not check its stream: the size it claims shows what is missing.
  const std::string claimError = ioErrorOf([&] {
    AtomicFile out(file);
    std::ofstream(out.temporaryPath(), std::ios::binary) << big;
    out.commit(big.size());
  });
  if (!mounted) ::setrlimit(RLIMIT_FSIZE, &before);
  const std::string old = contents(file);
  const std::vector<std::string> left = entries(small);
  if (mounted) ::umount(small.c_str());

  EXPECT_EQ(bytesError, "cannot write " + file + ": " + reason);
  if (mounted) {
    EXPECT_EQ(claimError, "cannot write " + file + ": " + reason);
  } else {
    // The limit leaves the disk with room: the size is what is reported.
    EXPECT_EQ(claimError, "cannot write " + file + ": 65536 of 262144 bytes were written");
  }
  EXPECT_EQ(old, "old");
  EXPECT_EQ(left, std::vector<std::string>{"out.txt"});
}

TEST_F(AtomicFileTest, ThePrefixStartsEveryMessage) {
  fs::create_directory(dir_ / "x.tuft.json");
  EXPECT_EQ(ioErrorOf([&] {
              tuft::writeFileAtomically(path("x.tuft.json"), std::string("{}"), "x: cannot save");
            }),
            "x: cannot save: Is a directory");
}

TEST_F(AtomicFileTest, ANameOfTheFileSystemsLimitIsWritable) {
  // 255 bytes, the most a name may have: the temporary's name is cut short, never the file's.
  const std::string name = std::string(249, 'n') + "\xC3\xA9.obj"; // "...né.obj"
  ASSERT_EQ(name.size(), 255u);
  std::string temporary;
  tuft::writeFileAtomically(path(name), [&](const std::string& t) {
    temporary = t;
    std::ofstream(t) << "long";
  });
  EXPECT_EQ(contents(path(name)), "long");
  const std::string temporaryName = fs::path(temporary).filename().string();
  EXPECT_EQ(temporaryName.size(), 255u); // "." + the name cut short + ".tmp-<pid>-<n>.obj"
  // Hidden, starting with the target's name (cut at a whole character), ending in .obj.
  EXPECT_TRUE(std::regex_match(temporaryName, std::regex(R"(\.n+\.tmp-[0-9]+-[0-9]+\.obj)")))
      << temporaryName;
  EXPECT_EQ(entries(), std::vector<std::string>{name});
  // The file keeps its name of 255 bytes when it is replaced.
  tuft::writeFileAtomically(path(name), std::string("again"));
  EXPECT_EQ(contents(path(name)), "again");
}

TEST_F(AtomicFileTest, AFileACommandReadsIsNeverReplaced) {
  writePlain(path("project.tuft.json"), "project");
  writePlain(path("head.obj"), "head");
  fs::create_symlink("project.tuft.json", dir_ / "link.tuft.json");
  fs::create_hard_link(dir_ / "head.obj", dir_ / "hard.obj");
  const auto refusal = [&](const std::function<void()>& run) {
    try {
      run();
    } catch (const tuft::RefusedOutput& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  {
    tuft::CommandInputs inputs;
    inputs.add(path("project.tuft.json"), "the project");
    inputs.add(path("head.obj"), "the head");
    inputs.add(path("missing.png"), "the baseline"); // no file: nothing declared
    const std::string project = path("project.tuft.json");
    EXPECT_EQ(refusal([&] { tuft::checkOutputPath(project); }),
              "cannot write " + project + ": it is the project this command reads");
    // Through a link, a hard link and another spelling: the same file.
    EXPECT_EQ(refusal([&] { tuft::writeFileAtomically(path("link.tuft.json"), std::string("x")); }),
              "cannot write " + path("link.tuft.json") +
                  ": it is the project this command reads (" + project + ")");
    EXPECT_EQ(refusal([&] { AtomicFile file(path("hard.obj"), "hard.obj: cannot save"); }),
              "hard.obj: cannot save: it is the head this command reads (" + path("head.obj") +
                  ")");
    const std::string dotted = (dir_ / "." / "head.obj").string();
    EXPECT_EQ(refusal([&] { tuft::TemporaryFolder folder(dotted); }),
              "cannot write " + dotted + ": it is the head this command reads (" +
                  path("head.obj") + ")");
    // Other files are written as ever.
    tuft::writeFileAtomically(path("missing.png"), std::string("png"));
    tuft::writeFileAtomically(path("out.obj"), std::string("out"));
  }
  EXPECT_EQ(contents(path("project.tuft.json")), "project");
  EXPECT_EQ(contents(path("head.obj")), "head");
  EXPECT_EQ(entries(), (std::vector<std::string>{"hard.obj", "head.obj", "link.tuft.json",
                                                 "missing.png", "out.obj", "project.tuft.json"}));
  // Once the command is over, its inputs are files like any other.
  tuft::writeFileAtomically(path("link.tuft.json"), std::string("saved"));
  EXPECT_EQ(contents(path("project.tuft.json")), "saved");
}

TEST_F(AtomicFileTest, AnOutputThatCannotBeOneIsRefusedNotFailed) {
  // What the caller named is wrong (exit status 2 in the CLI), not the system.
  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0644), 0);
  fs::create_directory(dir_ / "folder");
  for (const std::string& output : {path("fifo"), std::string("/dev/null"), path("folder"),
                                    path("folder") + "/", std::string("")}) {
    EXPECT_THROW(tuft::checkOutputPath(output), tuft::RefusedOutput) << output;
  }
  // A folder that is not there is the system's: an IoError that is no refusal.
  try {
    tuft::checkOutputPath(path("none/x.obj"));
    ADD_FAILURE() << "no error";
  } catch (const tuft::RefusedOutput&) {
    ADD_FAILURE() << "refused";
  } catch (const IoError&) {
  }
}
