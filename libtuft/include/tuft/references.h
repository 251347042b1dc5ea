#pragma once
//! \file references.h
//! Reference images: pictures of the character (a front, side or back drawing, a photo) that
//! an editor shows behind the head in the matching standard view, so that hair can be drawn
//! over them. They are part of the project file (its "references" key,
//! docs/project-format.md) and of nothing made from it: exports and renders never contain
//! them. Their paths behave like head paths (edits.h): absolute in an editor's memory,
//! relative to the project file's folder in the file, made relative to the new folder when a
//! project is written elsewhere.

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace tuft {

struct Project;

//! One reference image.
struct ReferenceImage {
  std::string view;                   //!< the standard view it belongs to (referenceViews())
  std::string image;                  //!< PNG or JPEG file, relative to the project's folder
  double opacity = 0.5;               //!< 0 (invisible) .. 1 (opaque)
  std::optional<double> height;       //!< the picture's height in world units; unset: the head's
  std::array<double, 2> offset{0, 0}; //!< the picture's centre from H: right and up in the view
  bool operator==(const ReferenceImage& o) const;
  bool operator!=(const ReferenceImage& o) const { return !(*this == o); }
};

//! The views a reference image can belong to, in file order: "front", "back", "left",
//! "right", "top" (the standard views of the modeler that look along an axis).
const std::vector<std::string>& referenceViews();

//! Whether `view` is one of referenceViews().
bool isReferenceView(const std::string& view);

//! The project's image for `view`, or null.
const ReferenceImage* findReferenceImage(const Project& project, const std::string& view);

//! The project with `image` as the image of its view (replacing the one there was), the list
//! kept in the order of referenceViews(). InvalidInput for an unknown view or an empty path.
Project setReferenceImage(const Project& project, const ReferenceImage& image);

//! The project without an image for `view` (unchanged when it has none).
Project removeReferenceImage(const Project& project, const std::string& view);

//! The project with relative reference image paths made absolute against `projectDir` (the
//! current folder when empty), lexically normalised (withAbsoluteHeadPath does this too).
Project withAbsoluteReferencePaths(Project project, const std::string& projectDir);

//! The project with absolute reference image paths made relative to `folder` (lexically,
//! "../" included; withHeadPathRelativeTo and relocateProject do this too). Unlike head
//! files, reference images may lie outside the project's folder: they are only shown.
Project withReferencePathsRelativeTo(Project project, const std::string& folder);

//! Limits of the values, enforced with a clear error (docs/project-format.md).
constexpr double kMaxReferenceHeight = 1e9; //!< height, offset: world units
constexpr std::size_t kMaxReferencePathBytes = 4096;

} // namespace tuft
