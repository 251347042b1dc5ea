// The project file on disk (docs/project-format.md, docs/reliability.md): loading names the
// file and what is wrong with it, saving is atomic and leaves the old file when it fails.
#include "tuft/error.h"
#include "tuft/project.h"

#include "files.h"
#include "projects.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace tuft;
using namespace tuft::test;
namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Files

std::string loadError(const std::string& path) {
  try {
    loadProject(path);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

TEST(ProjectFiles, LoadMissingFileOrFolder) {
  TempDir dir;
  const std::string missing = dir.file("none.tuft.json");
  EXPECT_EQ(loadError(missing), missing + ": no such file");
  EXPECT_EQ(loadError(dir.file("none/x.tuft.json")),
            dir.file("none/x.tuft.json") + ": no such file");
  EXPECT_EQ(loadError(dir.path().string()), dir.path().string() + ": is a directory");
  const std::string fifo = dir.file("pipe.tuft.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(loadError(fifo), fifo + ": not a regular file");
}

TEST(ProjectFiles, LoadUnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
  TempDir dir;
  const std::string path = dir.file("locked.tuft.json");
  writeFile(path, serializeProject(validProject()));
  fs::permissions(path, fs::perms::none);
  EXPECT_EQ(loadError(path), path + ": cannot read: Permission denied");
}

TEST(ProjectFiles, LoadReportsContentProblemsWithThePath) {
  TempDir dir;
  const std::string path = dir.file("bad.tuft.json");
  writeFile(path, "");
  EXPECT_EQ(loadError(path), path + ": top level: the file is empty");
  Json json = validJson();
  json["tufts"][3]["d"] = 0;
  writeFile(path, json.dump(2));
  EXPECT_EQ(loadError(path), path + ": tufts[3].d: 0 is outside 1..100");
}

TEST(ProjectFiles, LoadResolvesTheHeadNextToTheFile) {
  TempDir dir;
  fs::create_directories(dir.path() / "p" / "heads");
  Project project = validProject();
  project.head.builtin.clear();
  project.head.path = "heads/x.obj";
  const std::string path = (dir.path() / "p" / "x.tuft.json").string();
  saveProject(project, path);
  EXPECT_EQ(loadError(path), path + ": head.path: no such file 'heads/x.obj'");
  writeFile((dir.path() / "p" / "heads" / "x.obj").string(), "v 0 0 0\n");
  EXPECT_TRUE(loadProject(path) == project);
  // A relative file name resolves against the current folder.
  const fs::path previous = fs::current_path();
  fs::current_path(dir.path() / "p");
  const std::string error = loadError("x.tuft.json");
  fs::current_path(previous);
  EXPECT_EQ(error, "no error");
}

TEST(ProjectFiles, SaveReplacesTheOldFile) {
  TempDir dir;
  const std::string path = dir.file("x.tuft.json");
  writeFile(path, "old content");
  const Project project = validProject();
  saveProject(project, path);
  EXPECT_EQ(readFile(path), serializeProject(project));
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"x.tuft.json"});
}

TEST(ProjectFiles, SaveKeepsThePermissions) {
  TempDir dir;
  const std::string path = dir.file("x.tuft.json");
  writeFile(path, "old");
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  saveProject(validProject(), path);
  EXPECT_EQ(fs::status(path).permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST(ProjectFiles, SaveThroughASymlinkWritesTheTarget) {
  TempDir dir;
  const std::string target = dir.file("real.tuft.json");
  const std::string link = dir.file("link.tuft.json");
  writeFile(target, "old");
  fs::create_symlink(target, link);
  saveProject(validProject(), link);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(readFile(target), serializeProject(validProject()));
  EXPECT_EQ(listDir(dir.path()), (std::vector<std::string>{"link.tuft.json", "real.tuft.json"}));
}

TEST(ProjectFiles, SaveOverADirectoryFails) {
  TempDir dir;
  const std::string path = dir.file("x.tuft.json");
  fs::create_directory(path);
  writeFile(dir.file("x.tuft.json/inside"), "keep");
  try {
    saveProject(validProject(), path);
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot save: Is a directory");
  }
  EXPECT_TRUE(fs::is_directory(path));
  EXPECT_EQ(readFile(dir.file("x.tuft.json/inside")), "keep");
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"x.tuft.json"});
}

TEST(ProjectFiles, SaveIntoAReadOnlyFolderLeavesTheOldFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into folders whatever their permissions";
  TempDir dir;
  const std::string path = dir.file("x.tuft.json");
  const std::string old = "{\"old\": true}\n";
  writeFile(path, old);
  fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
  try {
    saveProject(validProject(), path);
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot save: Permission denied");
  }
  fs::permissions(dir.path(), fs::perms::owner_all);
  EXPECT_EQ(readFile(path), old);
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"x.tuft.json"});
}

TEST(ProjectFiles, SaveFailureBeforeWritingLeavesTheOldFile) {
  // A file size limit of 4 bytes (RLIMIT_FSIZE, its signal ignored): the save fails while it
  // writes, after everything was prepared, as a full disk would. (A name too long for the
  // temporary beside it did this once; such names are writable now.)
  TempDir dir;
  const std::string path = dir.file("x.tuft.json");
  const std::string old = "{\"old\": true}\n";
  writeFile(path, old);
  ASSERT_EQ(readFile(path), old);
  struct rlimit before {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &before), 0);
  struct rlimit tiny = before;
  tiny.rlim_cur = 4;
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &tiny), 0);
  std::string error = "no error";
  try {
    saveProject(validProject(), path);
  } catch (const IoError& e) {
    error = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, previous);
  EXPECT_EQ(error, path + ": cannot save: File too large");
  EXPECT_EQ(readFile(path), old);
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"x.tuft.json"});
}

TEST(ProjectFiles, SaveIntoAMissingFolderFails) {
  TempDir dir;
  const std::string path = dir.file("none/x.tuft.json");
  try {
    saveProject(validProject(), path);
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": cannot save: folder " + dir.file("none") + " does not exist");
  }
  EXPECT_TRUE(listDir(dir.path()).empty());
}

TEST(ProjectFiles, SaveRefusesAnInvalidProject) {
  TempDir dir;
  const std::string path = dir.file("x.tuft.json");
  writeFile(path, "old");
  Project project = validProject();
  project.tufts[3].d = 0;
  try {
    saveProject(project, path);
    ADD_FAILURE() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), path + ": tufts[3].d: 0 is outside 1..100");
  }
  EXPECT_EQ(readFile(path), "old");
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"x.tuft.json"});
}

TEST(ProjectFiles, SaveToAnEmptyPathFails) {
  EXPECT_THROW(saveProject(validProject(), ""), IoError);
}

} // namespace
