// The diameter profile (paper 3.2, docs/method.md).
#include "tuft/profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace tuft;

TEST(Profile, PeakFractionClampsIntoOneToNinetyNinePercent) {
  EXPECT_DOUBLE_EQ(peakFraction(1), 0.01);
  EXPECT_DOUBLE_EQ(peakFraction(40), 0.40);
  EXPECT_DOUBLE_EQ(peakFraction(100), 0.99);
}

TEST(Profile, ZeroAtBothEndsAndDAtThePeak) {
  for (ProfileShape shape : {ProfileShape::Smooth, ProfileShape::Linear})
    for (double peak : {0.01, 0.25, 0.5, 0.75, 0.99}) {
      EXPECT_DOUBLE_EQ(profileDiameter(shape, 0.0, 3.0, peak), 0.0);
      EXPECT_DOUBLE_EQ(profileDiameter(shape, peak, 3.0, peak), 3.0);
      EXPECT_DOUBLE_EQ(profileDiameter(shape, 1.0, 3.0, peak), 0.0);
    }
}

TEST(Profile, SmoothIsSineUpAndCosineDown) {
  const double pi = 3.14159265358979323846;
  // p' = 0.25, D = 2: at s = 0.125, 2 sin(pi/4); at s = 0.625 (halfway down), 2 cos(pi/4).
  EXPECT_NEAR(profileDiameter(ProfileShape::Smooth, 0.125, 2.0, 0.25), 2 * std::sin(pi / 4), 1e-15);
  EXPECT_NEAR(profileDiameter(ProfileShape::Smooth, 0.625, 2.0, 0.25), 2 * std::cos(pi / 4), 1e-15);
  EXPECT_NEAR(profileDiameter(ProfileShape::Linear, 0.125, 2.0, 0.25), 1.0, 1e-15);
  EXPECT_NEAR(profileDiameter(ProfileShape::Linear, 0.625, 2.0, 0.25), 1.0, 1e-15);
  // The smooth profile has a level top: zero slope at the peak from both sides.
  EXPECT_NEAR(profileSlope(ProfileShape::Smooth, 0.25, 2.0, 0.25), 0.0, 1e-15);
  EXPECT_NEAR(profileSlope(ProfileShape::Smooth, 0.25 + 1e-12, 2.0, 0.25), 0.0, 1e-9);
  // Slopes at the ends: D pi/(2 p') up, -D pi/(2 (1-p')) down.
  EXPECT_NEAR(profileSlope(ProfileShape::Smooth, 0.0, 2.0, 0.25), 2 * pi / 2 / 0.25, 1e-12);
  EXPECT_NEAR(profileSlope(ProfileShape::Smooth, 1.0, 2.0, 0.25), -2 * pi / 2 / 0.75, 1e-12);
  EXPECT_DOUBLE_EQ(profileSlope(ProfileShape::Linear, 0.5, 2.0, 0.25), -2.0 / 0.75);
}

TEST(Profile, SlopeMatchesFiniteDifferences) {
  for (ProfileShape shape : {ProfileShape::Smooth, ProfileShape::Linear})
    for (double s : {0.05, 0.2, 0.45, 0.7, 0.95}) {
      const double h = 1e-6;
      const double numeric =
          (profileDiameter(shape, s + h, 1.5, 0.3) - profileDiameter(shape, s - h, 1.5, 0.3)) /
          (2 * h);
      EXPECT_NEAR(profileSlope(shape, s, 1.5, 0.3), numeric, 1e-5) << "s = " << s;
    }
}

TEST(Profile, ZeroOutsideTheStroke) {
  EXPECT_EQ(profileDiameter(ProfileShape::Smooth, -0.1, 1.0, 0.5), 0.0);
  EXPECT_EQ(profileDiameter(ProfileShape::Smooth, 1.1, 1.0, 0.5), 0.0);
  EXPECT_EQ(profileDiameter(ProfileShape::Smooth, std::nan(""), 1.0, 0.5), 0.0);
}

// The sweep evaluates both at once; the result must be the two functions' own values.
TEST(Profile, ValueIsDiameterAndSlopeToTheBit) {
  const std::vector<double> curve = {0.3, 1.0, 0.6, 0.2};
  for (ProfileShape shape : {ProfileShape::Smooth, ProfileShape::Linear, ProfileShape::Curve})
    for (double peak : {0.01, 0.3, 0.99})
      for (double s : {-0.5, 0.0, 1e-9, 0.01, 0.1234, 0.3, 0.30000000000000004, 0.5, 0.77, 0.99,
                       1.0 - 1e-12, 1.0, 2.0, std::nan("")}) {
        const ProfileValue v = profileValue(shape, curve, s, 2.5, peak);
        const double d = profileDiameter(shape, curve, s, 2.5, peak);
        const double k = profileSlope(shape, curve, s, 2.5, peak);
        EXPECT_TRUE(v.diameter == d || (std::isnan(v.diameter) && std::isnan(d))) << s;
        EXPECT_TRUE(v.slope == k || (std::isnan(v.slope) && std::isnan(k))) << s;
      }
}
