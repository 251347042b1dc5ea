// docs/modeler.md names every format the modeler's Export Hair writes: the bullet of *Export
// Hair* under "Files" lists each extension of tuft::vtk::hairFormats() (the dialog's and the
// CLI's list), so that the manual does not offer fewer formats than the dialog has.

#include "tuft/vtk/writers.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

TEST(DocsFormats, ModelerManualNamesEveryExportFormat) {
  std::ifstream file(std::string(TUFT_TEST_DATA_DIR) + "/../docs/modeler.md");
  ASSERT_TRUE(file) << "docs/modeler.md not found";
  std::stringstream text;
  text << file.rdbuf();
  const std::string manual = text.str();
  // The bullet: from "- *Export Hair*:" to the next bullet.
  const std::size_t start = manual.find("- *Export Hair*:");
  ASSERT_NE(start, std::string::npos);
  const std::size_t end = manual.find("\n- ", start + 1);
  const std::string bullet = manual.substr(start, end - start);
  const std::vector<std::string> formats = tuft::vtk::hairFormats();
  EXPECT_EQ(formats.size(), 7u);
  for (const std::string& extension : formats)
    EXPECT_NE(bullet.find("`" + extension + "`"), std::string::npos)
        << extension << " is not named in: " << bullet;
}
