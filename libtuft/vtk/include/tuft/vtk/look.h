#pragma once
//! \file look.h
//! How a hairstyle is shown, in one place for `tuft render` (render.h) and the modeler's 3D
//! view: the standard camera views, the background, the lights, and the materials of the head
//! and the hair. The cel-shaded variant of the materials is toon.h. Both front ends set up
//! their renderers through these functions only, so that a picture of the CLI and the
//! modeler's view of the same scene from the same view look alike.

#include "tuft/types.h"

#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <array>
#include <string>
#include <vector>

namespace tuft::vtk {

//! An RGB colour, each channel in 0..1 (what vtkProperty::SetColor takes).
using Rgb = std::array<double, 3>;

//! An 8-bit tuft colour in 0..1, channel by channel (c / 255).
constexpr Rgb toRgb(const tuft::Color& color) {
  return {color.r / 255.0, color.g / 255.0, color.b / 255.0};
}

//! The head's skin colour.
constexpr Rgb kSkinColor{1.0, 0.89, 0.80};
//! The hair's colour where the polydata carries no per-tuft colours: a tuft's default colour.
constexpr Rgb kDefaultHairColor = toRgb(tuft::Color{});
//! The background, a vertical gradient from kBackgroundBottom to kBackgroundTop.
constexpr Rgb kBackgroundTop{1.0, 1.0, 1.0};
constexpr Rgb kBackgroundBottom{0.84, 0.86, 0.89}; //!< see kBackgroundTop

//! A camera position, named as seen from the head.
struct StandardView {
  std::string name;                    //!< one of renderViews()
  std::array<double, 3> towardsCamera; //!< unit, from the focal point towards the camera
  std::array<double, 3> up;            //!< the view-up vector
};

//! The standard views, in this order: "front" looks at the face (the camera on -Y), "back"
//! from +Y, "left" at the head's left side (camera on +X), "right" at its right side (camera
//! on -X), "top" down from +Z (face at the bottom of the picture), "three-quarter" from the
//! front-left and a little above (45 degrees round from the front towards +X, 15 degrees up).
const std::vector<StandardView>& standardViews();

//! The names of standardViews(), in the same order.
std::vector<std::string> renderViews();

//! The standard view called `name`, or null when there is none.
const StandardView* findStandardView(const std::string& name);

//! The standard view called `name`. Throws InvalidInput naming the views there are.
const StandardView& standardView(const std::string& name);

//! Points the renderer's active camera at the centre of `bounds` (xmin, xmax, ymin, ymax,
//! zmin, zmax) from `view`, with a 30-degree view angle, fits the bounding sphere of `bounds`
//! (vtkRenderer::ResetCamera, which also sets the clipping range for them) and zooms in by
//! 1.15, so that head and hair fill the picture whatever the view.
void aimCamera(vtkRenderer* renderer, const StandardView& view, const double bounds[6]);

//! The gradient background (kBackgroundBottom to kBackgroundTop).
void applyBackground(vtkRenderer* renderer);

//! Replaces the renderer's lights by a fixed vtkLightKit, which moves with the camera: every
//! view is lit the same way.
void applyLights(vtkRenderer* renderer);

//! The head's material: kSkinColor, mostly diffuse, a faint highlight.
void applyHeadMaterial(vtkProperty* property);

//! The hair's material: kDefaultHairColor (used where the mapper shows no per-tuft colours),
//! diffuse with a glossy highlight.
void applyHairMaterial(vtkProperty* property);

//! Makes the mapper colour the hair by its point array "Colors" (tuftColors in polydata.h),
//! taken as they are (no lookup table). Where the input has no such array, the property's
//! colour is used.
void useTuftColors(vtkPolyDataMapper* mapper);

} // namespace tuft::vtk
