#include "hair_samples.h"

#include "tuft/error.h"
#include "tuft/vtk/polydata.h"
#include "tuft/vtk/render.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>

namespace fs = std::filesystem;
using tuft::test::twoTufts;

namespace {

// A picture of one colour, `components` 3 (RGB) or 4 (RGBA).
vtkSmartPointer<vtkImageData> solidImage(int width, int height, unsigned char r, unsigned char g,
                                         unsigned char b, int components = 3) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, components);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int i = 0; i < width * height; ++i) {
    p[components * i] = r;
    p[components * i + 1] = g;
    p[components * i + 2] = b;
    if (components == 4) p[components * i + 3] = 255;
  }
  return image;
}

unsigned char* pixel(vtkImageData* image, int x, int y) {
  return static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
}

// A UV sphere of radius 1.5 centred 3 below the origin, under the two test tufts.
tuft::HeadMesh sphereHead() {
  tuft::HeadMesh head;
  head.name = "sphere";
  head.center = {0, 0, -3};
  const int rings = 12, segments = 24;
  head.vertices.push_back({0, 0, -4.5});
  for (int i = 1; i < rings; ++i) {
    const double phi = glm::pi<double>() * i / rings - glm::half_pi<double>();
    for (int j = 0; j < segments; ++j) {
      const double theta = 2 * glm::pi<double>() * j / segments;
      head.vertices.push_back({1.5 * std::cos(phi) * std::cos(theta),
                               1.5 * std::cos(phi) * std::sin(theta), -3 + 1.5 * std::sin(phi)});
    }
  }
  head.vertices.push_back({0, 0, -1.5});
  const auto top = static_cast<std::uint32_t>(head.vertices.size() - 1);
  auto at = [&](int ring, int j) { return std::uint32_t(1 + ring * segments + (j % segments)); };
  for (int j = 0; j < segments; ++j) head.triangles.push_back({0, at(0, j + 1), at(0, j)});
  for (int i = 0; i + 1 < rings - 1; ++i) {
    for (int j = 0; j < segments; ++j) {
      head.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      head.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  }
  for (int j = 0; j < segments; ++j) {
    head.triangles.push_back({at(rings - 2, j), at(rings - 2, j + 1), top});
  }
  return head;
}

// Points DISPLAY at the fixture's Xvfb (tests/xvfb/start.sh) when it runs.
void useFixtureDisplay() {
  const char* state = std::getenv("TUFT_TEST_XVFB_STATE");
  if (!state) return;
  std::ifstream in(fs::path(state) / "display");
  std::string display;
  if (in >> display) ::setenv("DISPLAY", display.c_str(), 1);
}

// Restores DISPLAY when a test has changed it.
class DisplayGuard {
public:
  DisplayGuard() {
    if (const char* d = std::getenv("DISPLAY")) saved_ = d;
  }
  ~DisplayGuard() {
    if (saved_) {
      ::setenv("DISPLAY", saved_->c_str(), 1);
    } else {
      ::unsetenv("DISPLAY");
    }
  }

private:
  std::optional<std::string> saved_;
};

class Render : public ::testing::Test {
protected:
  void SetUp() override {
    useFixtureDisplay();
    std::string why;
    if (!tuft::vtk::displayAvailable(&why)) {
      // Under ctest the "xvfb" fixture provides the display; only a run by hand may skip.
      if (std::getenv("TUFT_TEST_XVFB_STATE"))
        FAIL() << "the xvfb fixture gave no display: " << why;
      GTEST_SKIP() << why;
    }
  }
};

class PngFiles : public ::testing::Test {
protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "tuft-render-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

} // namespace

TEST(CompareImages, IdenticalPicturesHaveNoError) {
  auto a = solidImage(32, 24, 10, 200, 30);
  auto b = solidImage(32, 24, 10, 200, 30);
  const tuft::vtk::ImageComparison c = tuft::vtk::compareImages(a, b, 0.15);
  EXPECT_EQ(c.error, 0.0);
  EXPECT_TRUE(c.passed);
  EXPECT_EQ(c.threshold, 0.15);
  EXPECT_EQ(c.width, 32);
  EXPECT_EQ(c.height, 24);
  EXPECT_EQ(c.baselineWidth, 32);
  EXPECT_EQ(c.baselineHeight, 24);
}

TEST(CompareImages, AlphaIsIgnored) {
  auto rgb = solidImage(16, 16, 1, 2, 3, 3);
  auto rgba = solidImage(16, 16, 1, 2, 3, 4);
  const tuft::vtk::ImageComparison c = tuft::vtk::compareImages(rgb, rgba, 0.0);
  EXPECT_EQ(c.error, 0.0);
  EXPECT_TRUE(c.passed);
}

TEST(CompareImages, DifferentPicturesFail) {
  auto black = solidImage(32, 32, 0, 0, 0);
  auto white = solidImage(32, 32, 255, 255, 255);
  const tuft::vtk::ImageComparison c = tuft::vtk::compareImages(black, white, 0.15);
  EXPECT_GT(c.error, 0.15);
  EXPECT_FALSE(c.passed);
  // The same error passes a threshold above it.
  EXPECT_TRUE(tuft::vtk::compareImages(black, white, c.error).passed);
}

TEST(CompareImages, OnePixelOffWithinTheShiftAllowancePasses) {
  auto a = solidImage(32, 32, 255, 255, 255);
  auto b = solidImage(32, 32, 255, 255, 255);
  pixel(b, 10, 10)[0] = 0;
  const tuft::vtk::ImageComparison c = tuft::vtk::compareImages(a, b, 0.15);
  EXPECT_LE(c.error, 0.15);
  EXPECT_TRUE(c.passed);
}

TEST(CompareImages, DifferentSizesFailWithBothSizes) {
  auto a = solidImage(32, 24, 0, 0, 0);
  auto b = solidImage(24, 32, 0, 0, 0);
  const tuft::vtk::ImageComparison c = tuft::vtk::compareImages(a, b, 1e9);
  EXPECT_FALSE(c.passed);
  EXPECT_TRUE(std::isinf(c.error));
  EXPECT_EQ(c.width, 32);
  EXPECT_EQ(c.height, 24);
  EXPECT_EQ(c.baselineWidth, 24);
  EXPECT_EQ(c.baselineHeight, 32);
}

TEST(CompareImages, RejectsPicturesThatAreNotEightBitRgb) {
  auto gray = vtkSmartPointer<vtkImageData>::New();
  gray->SetDimensions(4, 4, 1);
  gray->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  EXPECT_THROW(tuft::vtk::compareImages(gray, solidImage(4, 4, 0, 0, 0), 0.15), tuft::InvalidInput);
}

TEST_F(PngFiles, PngRoundTripAndBaselineFile) {
  auto image = solidImage(20, 10, 12, 34, 56, 4);
  pixel(image, 3, 4)[1] = 200;
  const std::string file = (dir_ / "picture.png").string();
  tuft::vtk::writePng(image, file);
  vtkSmartPointer<vtkImageData> back = tuft::vtk::readPng(file);
  int dims[3];
  back->GetDimensions(dims);
  EXPECT_EQ(dims[0], 20);
  EXPECT_EQ(dims[1], 10);
  EXPECT_EQ(back->GetNumberOfScalarComponents(), 3);
  EXPECT_EQ(pixel(back, 0, 0)[0], 12);
  EXPECT_EQ(pixel(back, 0, 0)[2], 56);
  EXPECT_EQ(pixel(back, 3, 4)[1], 200);
  const tuft::vtk::ImageComparison c = tuft::vtk::compareImages(image, file, 0.15);
  EXPECT_EQ(c.error, 0.0);
  EXPECT_TRUE(c.passed);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 1);
}

TEST_F(PngFiles, MissingOrBrokenBaselineIsIoError) {
  auto image = solidImage(4, 4, 0, 0, 0);
  const std::string missing = (dir_ / "missing.png").string();
  try {
    tuft::vtk::compareImages(image, missing, 0.15);
    FAIL() << "no IoError";
  } catch (const tuft::IoError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": no such file");
  }
  const std::string broken = (dir_ / "broken.png").string();
  std::ofstream(broken) << "not a png";
  EXPECT_THROW(tuft::vtk::compareImages(image, broken, 0.15), tuft::IoError);
}

TEST_F(PngFiles, WritePngIntoMissingFolderIsIoError) {
  const std::string file = (dir_ / "nope" / "picture.png").string();
  EXPECT_THROW(tuft::vtk::writePng(solidImage(4, 4, 0, 0, 0), file), tuft::IoError);
  EXPECT_FALSE(fs::exists(file));
}

TEST(DisplayAvailable, NoDisplayExplainsWhatToDo) {
  DisplayGuard guard;
  ::unsetenv("DISPLAY");
  std::string why;
  EXPECT_FALSE(tuft::vtk::displayAvailable(&why));
  // What is wrong, and nothing more: what to do about it is the front end's to say (the CLI's
  // advice is checked by cli.error.no-display).
  EXPECT_EQ(why, "no X display (DISPLAY is not set)");
  // Rendering throws instead of letting VTK abort the process.
  try {
    tuft::vtk::renderHairstyle(sphereHead(), twoTufts(), {});
    FAIL() << "no IoError";
  } catch (const tuft::IoError& e) {
    EXPECT_STREQ(e.what(), "cannot render: no X display (DISPLAY is not set)");
  }
}

TEST(DisplayAvailable, UnreachableDisplayIsReported) {
  DisplayGuard guard;
  ::setenv("DISPLAY", ":4095", 1);
  std::string why;
  EXPECT_FALSE(tuft::vtk::displayAvailable(&why));
  EXPECT_EQ(why, "cannot open the X display \":4095\"");
}

TEST(RenderOptionsCheck, UnknownViewStyleOrSizeIsInvalidInput) {
  tuft::vtk::RenderOptions options;
  options.view = "sideways";
  try {
    tuft::vtk::renderHairstyle(sphereHead(), twoTufts(), options);
    FAIL() << "no InvalidInput";
  } catch (const tuft::InvalidInput& e) {
    EXPECT_STREQ(e.what(), "render view \"sideways\" is unknown; use one of front, back, left, "
                           "right, top, three-quarter");
  }
  // The views of look.h, shared with the modeler: looked up by name, unknown names found
  // nowhere, each direction and up vector of unit length, the up vector well away from the
  // direction (VTK makes it perpendicular; three-quarter's (0, 0, 1) is 75 degrees from it).
  EXPECT_EQ(tuft::vtk::findStandardView("sideways"), nullptr);
  ASSERT_EQ(tuft::vtk::standardViews().size(), tuft::vtk::renderViews().size());
  for (const std::string& name : tuft::vtk::renderViews()) {
    const tuft::vtk::StandardView* view = tuft::vtk::findStandardView(name);
    ASSERT_NE(view, nullptr) << name;
    EXPECT_EQ(view->name, name);
    const auto& d = view->towardsCamera;
    const auto& u = view->up;
    EXPECT_NEAR(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], 1.0, 1e-7) << name;
    EXPECT_EQ(u[0] * u[0] + u[1] * u[1] + u[2] * u[2], 1.0) << name;
    EXPECT_LE(std::abs(d[0] * u[0] + d[1] * u[1] + d[2] * u[2]),
              std::sin(glm::radians(15.0)) + 1e-7)
        << name;
  }
  // 45 degrees round from the front (-Y) towards +X, 15 degrees up: (cos 15 sin 45,
  // -cos 15 cos 45, sin 15).
  const tuft::vtk::StandardView& threeQuarter = tuft::vtk::standardView("three-quarter");
  EXPECT_NEAR(threeQuarter.towardsCamera[0], std::cos(glm::radians(15.0)) * std::sqrt(0.5), 1e-7);
  EXPECT_NEAR(threeQuarter.towardsCamera[1], -std::cos(glm::radians(15.0)) * std::sqrt(0.5), 1e-7);
  EXPECT_NEAR(threeQuarter.towardsCamera[2], std::sin(glm::radians(15.0)), 1e-7);
  options = {};
  options.style = "watercolour"; // not one of renderStyles()
  EXPECT_THROW(tuft::vtk::renderHairstyle(sphereHead(), twoTufts(), options), tuft::InvalidInput);
  options = {};
  options.width = 0;
  EXPECT_THROW(tuft::vtk::renderHairstyle(sphereHead(), twoTufts(), options), tuft::InvalidInput);
  options = {};
  options.showHead = false;
  EXPECT_THROW(tuft::vtk::renderHairstyle(sphereHead(), tuft::HairMesh{}, options),
               tuft::InvalidInput);
}

TEST_F(Render, FrontViewShowsHairAndHeadOnTheBackground) {
  tuft::vtk::RenderOptions options;
  options.width = 120;
  options.height = 90;
  options.view = "front";
  vtkSmartPointer<vtkImageData> image =
      tuft::vtk::renderHairstyle(sphereHead(), twoTufts(), options);
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], 120);
  ASSERT_EQ(dims[1], 90);
  ASSERT_EQ(image->GetNumberOfScalarComponents(), 3);
  ASSERT_EQ(image->GetScalarType(), VTK_UNSIGNED_CHAR);
  int red = 0, green = 0, skin = 0, background = 0;
  for (int y = 0; y < dims[1]; ++y) {
    for (int x = 0; x < dims[0]; ++x) {
      const unsigned char* p = pixel(image, x, y);
      if (p[0] > 2 * p[1] && p[0] > 2 * p[2]) ++red;
      if (p[1] > 2 * p[0] && p[1] > 2 * p[2]) ++green;
      if (p[0] > 150 && p[0] > p[1] + 10 && p[1] > p[2] + 10) ++skin;
      if (p[0] > 200 && std::abs(int(p[0]) - int(p[1])) < 8 && p[2] >= p[1]) ++background;
    }
  }
  EXPECT_GT(red, 50);
  EXPECT_GT(green, 50);
  EXPECT_GT(skin, 100);
  EXPECT_GT(background, 120 * 90 / 4);
  // Seen from the front (camera on -Y), +X is on the right: the green tuft (x = 3) lies right
  // of the red one (x = 0).
  double redX = 0, greenX = 0;
  for (int y = 0; y < dims[1]; ++y) {
    for (int x = 0; x < dims[0]; ++x) {
      const unsigned char* p = pixel(image, x, y);
      if (p[0] > 2 * p[1] && p[0] > 2 * p[2]) redX += x;
      if (p[1] > 2 * p[0] && p[1] > 2 * p[2]) greenX += x;
    }
  }
  EXPECT_LT(redX / red, greenX / green);
}

TEST_F(Render, SameSceneGivesTheSamePicture) {
  tuft::vtk::RenderOptions options;
  options.width = 64;
  options.height = 64;
  auto first = tuft::vtk::renderHairstyle(sphereHead(), twoTufts(), options);
  auto second = tuft::vtk::renderHairstyle(sphereHead(), twoTufts(), options);
  EXPECT_EQ(tuft::vtk::compareImages(first, second, 0.0).error, 0.0);
}

TEST_F(Render, EveryViewAndStyleRenders) {
  vtkSmartPointer<vtkPolyData> hair = tuft::vtk::hairToPolyData(twoTufts(), "two");
  for (const std::string& view : tuft::vtk::renderViews()) {
    for (const std::string& style : tuft::vtk::renderStyles()) {
      tuft::vtk::RenderOptions options;
      options.width = 32;
      options.height = 32;
      options.view = view;
      options.style = style;
      auto image = tuft::vtk::renderScene(sphereHead(), hair, options);
      int dims[3];
      image->GetDimensions(dims);
      EXPECT_EQ(dims[0], 32) << view << " " << style;
      // No "Colors" array: the default hair colour (a blue-violet) is used.
      if (style == "shaded") {
        int hairPixels = 0;
        for (int y = 0; y < 32; ++y) {
          for (int x = 0; x < 32; ++x) {
            const unsigned char* p = pixel(image, x, y);
            if (p[2] > p[0] + 30 && p[2] > p[1] + 30) ++hairPixels;
          }
        }
        EXPECT_GT(hairPixels, 10) << view;
      }
    }
  }
}

TEST_F(Render, HeadAloneAndHairAlone) {
  tuft::vtk::RenderOptions options;
  options.width = 48;
  options.height = 48;
  EXPECT_NO_THROW(tuft::vtk::renderScene(sphereHead(), nullptr, options));
  options.showHead = false;
  EXPECT_NO_THROW(tuft::vtk::renderHairstyle(sphereHead(), twoTufts(), options));
}
