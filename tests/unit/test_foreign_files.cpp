// Files picked by mistake for a project (tuft/project.h recogniseForeignFile): named by what
// they are, by the CLI and the modeler alike, instead of the JSON parser's first complaint.

#include "files.h"
#include "messages.h"
#include "tuft/project.h"

#include <gtest/gtest.h>

#include <string>

using tuft::loadProject;
using tuft::recogniseForeignFile;
using tuft::test::invalidInputMessage;
using tuft::test::TempDir;
using tuft::test::writeFile;

TEST(ForeignFiles, KnownStartsAreNamed) {
  const auto png = recogniseForeignFile(std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  ASSERT_TRUE(png);
  EXPECT_EQ(png->what, "a PNG picture");
  EXPECT_FALSE(png->mesh);
  const auto ply = recogniseForeignFile("ply\nformat ascii 1.0\n");
  ASSERT_TRUE(ply);
  EXPECT_EQ(ply->what, "a PLY mesh");
  EXPECT_TRUE(ply->mesh);
  const auto zip = recogniseForeignFile(std::string("PK\x03\x04rest", 8));
  ASSERT_TRUE(zip);
  EXPECT_EQ(zip->what, "a ZIP archive");
}

TEST(ForeignFiles, ProjectsAndShortTextAreNotNamed) {
  EXPECT_FALSE(recogniseForeignFile("{\"format\": \"tuft-project\"}"));
  EXPECT_FALSE(recogniseForeignFile(""));
  EXPECT_FALSE(recogniseForeignFile("pl")); // shorter than "ply"
  EXPECT_FALSE(recogniseForeignFile("PK")); // not the four bytes of a ZIP entry
}

TEST(ForeignFiles, LoadProjectSaysWhatTheFileIs) {
  TempDir dir;
  const std::string png = dir.file("picture.png");
  writeFile(png, std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  EXPECT_EQ(invalidInputMessage([&] { loadProject(png); }),
            png + ": a PNG picture, not a tuft project (a .tuft.json file)");
  const std::string stl = dir.file("head.stl");
  writeFile(stl, "solid head\nendsolid head\n");
  EXPECT_EQ(invalidInputMessage([&] { loadProject(stl); }),
            stl + ": an STL mesh, not a tuft project (a .tuft.json file)");
}
