//! \file hairstyle.cpp
//! From a project to the tufts that are drawn: user tufts, then every fill's output.

#include "tuft/hairstyle.h"

#include "tuft/error.h"
#include "tuft/keep_outside.h"
#include "tuft/sweep.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <utility>

namespace tuft {

namespace {

//! Appends generated tufts to `out`, numbering them from `nextId` on.
void appendNumbered(std::vector<Tuft>& generated, std::int32_t& nextId, std::vector<Tuft>& out) {
  for (Tuft& t : generated) {
    t.id = nextId++;
    out.push_back(std::move(t));
  }
}

} // namespace

Hairstyle expandHairstyle(const Project& project, const HeadSurface& head) {
  Hairstyle style;
  style.tufts = project.tufts;
  style.userTufts = project.tufts.size();
  style.fills.reserve(project.fills.size());

  // Fills look their tufts up by id; a map keeps a project with many fills linear.
  std::unordered_map<std::int32_t, std::size_t> byId;
  byId.reserve(project.tufts.size());
  std::int32_t largestId = 0;
  for (std::size_t i = 0; i < project.tufts.size(); ++i) {
    byId.emplace(project.tufts[i].id, i);
    largestId = std::max(largestId, project.tufts[i].id);
  }
  // Generated ids follow the largest user id so that baking keeps every id.
  std::int32_t nextId = largestId + 1;
  // The fewest triangles the tufts so far make (minimumTuftTriangles), checked after each
  // fill, so that fills that each stay within the limit cannot together ask for gigabytes of
  // strokes that the sweep would refuse (docs/reliability.md, "Limits").
  std::uint64_t fewest = 0;
  for (const Tuft& t : project.tufts)
    fewest += minimumTuftTriangles(t.points.size(), project.settings.sweep);

  for (std::size_t i = 0; i < project.fills.size(); ++i) {
    const Fill& fill = project.fills[i];
    const std::string where = "fills[" + std::to_string(i) + "]: ";
    const auto start = byId.find(fill.start);
    if (start == byId.end())
      throw InvalidInput(where + "start tuft " + std::to_string(fill.start) + " does not exist");
    const auto end = byId.find(fill.end);
    if (end == byId.end())
      throw InvalidInput(where + "end tuft " + std::to_string(fill.end) + " does not exist");

    FillResult result;
    try {
      result = generateFill(fill, project.tufts[start->second], project.tufts[end->second], head,
                            project.settings);
    } catch (const LimitExceeded& e) { // stays one, for the budget's search (budget.h)
      throw LimitExceeded(where + e.what());
    } catch (const InvalidInput& e) {
      throw InvalidInput(where + e.what());
    }

    const std::size_t made = result.around.size() + result.crown.size() + result.neck.size();
    if (style.tufts.size() + made > kMaxTufts)
      throw InvalidInput(where + "the hairstyle would have " +
                         std::to_string(style.tufts.size() + made) +
                         " tufts, more than the limit of " + std::to_string(kMaxTufts));

    for (const auto* part : {&result.around, &result.crown, &result.neck})
      for (const Tuft& t : *part)
        fewest += minimumTuftTriangles(t.points.size(), project.settings.sweep);
    if (fewest > kMaxHairTriangles)
      throw LimitExceeded(where + "the hairstyle would have at least " + std::to_string(fewest) +
                          " triangles (settings.sides, settings.sampling), at most " +
                          std::to_string(kMaxHairTriangles) + " are allowed");

    FillSummary summary;
    summary.fillId = fill.id;
    summary.around = static_cast<int>(result.around.size());
    summary.crown = static_cast<int>(result.crown.size());
    summary.neck = static_cast<int>(result.neck.size());
    style.fills.push_back(summary);

    style.tufts.reserve(style.tufts.size() + made);
    if (fill.keepOutside)
      for (auto* part : {&result.around, &result.crown, &result.neck})
        for (Tuft& t : *part) t.keepOutside = fill.keepOutside;
    appendNumbered(result.around, nextId, style.tufts);
    appendNumbered(result.crown, nextId, style.tufts);
    appendNumbered(result.neck, nextId, style.tufts);
  }
  // The strokes as they are swept (docs/method.md, "Keeping hair outside the head"); the
  // fills above read the user's own.
  keepTuftsOutside(style.tufts, 0, head, project.settings);
  return style;
}

std::vector<TuftGeometry> hairGeometry(const std::vector<Tuft>& tufts,
                                       const ProjectSettings& settings) {
  std::vector<TuftGeometry> geometry;
  geometry.reserve(tufts.size());
  for (const Tuft& t : tufts) geometry.push_back(tuftGeometry(t, settings));
  return geometry;
}

} // namespace tuft
