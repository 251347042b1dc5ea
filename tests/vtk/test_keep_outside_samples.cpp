// Keeping strokes outside the head (tuft/keep_outside.h) on the bundled style samples, on the
// builtin mannequin head: the swept hair of each has no vertex inside the head (as `tuft info`
// reports, tests/cli), and the spirals that keeping them outside moved still curl as wide as
// their files ask (docs/method.md, "Keeping hair outside the head": a spiral's reach is met by
// lifting the stroke's own points, not by adding points that bend it so much that its curl is
// brought down, docs/styles.md "Too tight a curl").

#include "tuft/hairstyle.h"
#include "tuft/head.h"
#include "tuft/inside.h"
#include "tuft/keep_outside.h"
#include "tuft/project.h"
#include "tuft/sweep.h"
#include "tuft/vtk/head_io.h"

#include <gtest/gtest.h>

#include <string>

namespace {

const tuft::HeadSurface& mannequin() {
  static const tuft::HeadSurface head(tuft::vtk::loadBuiltinHead("mannequin"));
  return head;
}

tuft::Project sample(const std::string& name) {
  return tuft::loadProject(std::string(TUFT_TEST_DATA_DIR) + "/samples/" + name + ".tuft.json");
}

} // namespace

TEST(KeepOutsideSamples, SpiralsKeepTheirCurlAndNoVertexIsInside) {
  const tuft::HeadSurface& head = mannequin();
  int spirals = 0, moved = 0;
  for (const char* name : {"styles-curls", "styles-hairstyle"}) {
    SCOPED_TRACE(name);
    const tuft::Project project = sample(name);
    const tuft::Hairstyle style = tuft::expandHairstyle(project, head);
    const std::vector<tuft::TuftGeometry> geometry =
        tuft::hairGeometry(style.tufts, project.settings);
    for (std::size_t i = 0; i < style.tufts.size(); ++i) {
      const tuft::Tuft& tuft = style.tufts[i];
      ASSERT_TRUE(tuft.keepOutside.has_value()) << tuft.name;
      if (tuft.style.curl.kind != tuft::CurlKind::Spiral) continue;
      ++spirals;
      if (i < project.tufts.size() && tuft.points != project.tufts[i].points) ++moved;
      EXPECT_EQ(tuft::sweptCurlAmplitude(geometry[i], head.center(), project.settings.f,
                                         project.settings.sweep),
                tuft.style.curl.amplitude)
          << tuft.name;
    }
    const tuft::HairMesh hair =
        tuft::sweepHairstyle(geometry, head.center(), project.settings.f, project.settings.sweep);
    tuft::InsideOptions options;
    options.tuftRootFractions = tuft::rootArcFractions(geometry, head.center(), project.settings.f);
    const tuft::InsideReport inside = tuft::measureInside(hair, head, options);
    EXPECT_EQ(inside.inside, 0u);
    EXPECT_EQ(inside.worstDepth, 0.0);
  }
  // styles-curls: the narrow and the wide spiral and the tip curl; styles-hairstyle: the twin
  // drills and the spiral fills' tufts.
  EXPECT_GE(spirals, 5);
  EXPECT_GE(moved, 1);
}

// Kept outside once, a spiral's stroke is left as it is the second time (a baked tuft).
TEST(KeepOutsideSamples, ASpiralKeptOutsideIsKeptOutsideAsItIs) {
  const tuft::HeadSurface& head = mannequin();
  const tuft::Project project = sample("styles-curls");
  int spirals = 0;
  for (const tuft::Tuft& tuft : project.tufts) {
    if (tuft.style.curl.kind != tuft::CurlKind::Spiral) continue;
    ++spirals;
    SCOPED_TRACE(tuft.name);
    const tuft::KeepOutsideOptions options = tuft::keepOutsideOptions(tuft, project.settings);
    const std::vector<tuft::Vec3> once =
        tuft::keepOutside(tuft.points, head, project.settings.f, options);
    EXPECT_EQ(tuft::keepOutside(once, head, project.settings.f, options), once);
  }
  EXPECT_EQ(spirals, 3);
}
