//! \file references.cpp
//! Reference images (references.h): the list kept one per view in view order, their paths
//! made absolute and relative like head paths, and the project file's rules for them
//! (project_validation.h).

#include "tuft/references.h"

#include "json_io.h"
#include "project_validation.h"
#include "tuft/error.h"
#include "tuft/project.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace tuft {

bool ReferenceImage::operator==(const ReferenceImage& o) const {
  return view == o.view && image == o.image && opacity == o.opacity && height == o.height &&
         offset == o.offset;
}

const std::vector<std::string>& referenceViews() {
  static const std::vector<std::string> views{"front", "back", "left", "right", "top"};
  return views;
}

bool isReferenceView(const std::string& view) {
  const auto& views = referenceViews();
  return std::find(views.begin(), views.end(), view) != views.end();
}

namespace {

std::size_t viewOrder(const std::string& view) {
  const auto& views = referenceViews();
  return static_cast<std::size_t>(std::find(views.begin(), views.end(), view) - views.begin());
}

} // namespace

const ReferenceImage* findReferenceImage(const Project& project, const std::string& view) {
  for (const ReferenceImage& image : project.references)
    if (image.view == view) return &image;
  return nullptr;
}

Project setReferenceImage(const Project& project, const ReferenceImage& image) {
  if (!isReferenceView(image.view))
    throw InvalidInput("reference image: " + project_rules::quoted(image.view) +
                       " is not a view (expected one of: front, back, left, right, top)");
  if (image.image.empty()) throw InvalidInput("reference image for " + image.view + ": no file");
  Project edited = removeReferenceImage(project, image.view);
  auto& list = edited.references;
  const auto at = std::find_if(list.begin(), list.end(), [&](const ReferenceImage& other) {
    return viewOrder(other.view) > viewOrder(image.view);
  });
  list.insert(at, image);
  return edited;
}

Project removeReferenceImage(const Project& project, const std::string& view) {
  Project edited = project;
  auto& list = edited.references;
  list.erase(std::remove_if(list.begin(), list.end(),
                            [&](const ReferenceImage& image) { return image.view == view; }),
             list.end());
  return edited;
}

Project withAbsoluteReferencePaths(Project project, const std::string& projectDir) {
  for (ReferenceImage& reference : project.references) {
    if (reference.image.empty()) continue;
    fs::path image(reference.image);
    if (image.is_relative()) {
      std::error_code error;
      const fs::path base = projectDir.empty() ? fs::current_path(error) : fs::path(projectDir);
      if (error) continue;
      image = fs::absolute(base / image, error);
      if (error) continue;
    }
    reference.image = image.lexically_normal().string();
  }
  return project;
}

Project withReferencePathsRelativeTo(Project project, const std::string& folder) {
  if (folder.empty()) return project;
  std::error_code error;
  const fs::path base = fs::absolute(folder, error).lexically_normal();
  if (error) return project;
  for (ReferenceImage& reference : project.references) {
    const fs::path image(reference.image);
    if (!image.is_absolute()) continue;
    const fs::path relative = image.lexically_normal().lexically_relative(base);
    if (!relative.empty()) reference.image = relative.generic_string();
  }
  return project;
}

namespace project_rules {

void Rules::references(const std::vector<ReferenceImage>& references) const {
  if (references.size() > referenceViews().size())
    fail("references", "has " + std::to_string(references.size()) + " images, more than " +
                           std::to_string(referenceViews().size()) + " (one per view)");
  for (std::size_t i = 0; i < references.size(); ++i) {
    const ReferenceImage& r = references[i];
    const std::string path = element("references", i);
    text(r.view, member(path, "view"));
    if (!isReferenceView(r.view))
      fail(member(path, "view"),
           quoted(r.view) + " is not a view (expected one of: front, back, left, right, top)");
    for (std::size_t j = 0; j < i; ++j)
      if (references[j].view == r.view)
        fail(member(path, "view"), "a second image for " + quoted(r.view) + " (references[" +
                                       std::to_string(j) + "] has one; one image per view)");
    text(r.image, member(path, "image"));
    if (r.image.empty()) fail(member(path, "image"), "is empty (give the image file)");
    if (r.image.size() > kMaxReferencePathBytes)
      fail(member(path, "image"),
           "is longer than " + std::to_string(kMaxReferencePathBytes) + " bytes");
    if (r.image.find('\0') != std::string::npos)
      fail(member(path, "image"), "contains a NUL character");
    realRange(r.opacity, 0.0, 1.0, "0..1", member(path, "opacity"));
    if (r.height) positiveUpTo(*r.height, kMaxReferenceHeight, member(path, "height"));
    for (std::size_t axis = 0; axis < 2; ++axis)
      realRange(r.offset[axis], -kMaxReferenceHeight, kMaxReferenceHeight, "-1e9..1e9",
                element(member(path, "offset"), axis));
  }
}

} // namespace project_rules

} // namespace tuft
