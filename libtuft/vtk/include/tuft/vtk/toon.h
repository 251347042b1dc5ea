#pragma once
//! \file toon.h
//! The cel-shaded ("toon") look of the modeler's preview and of `tuft render --style toon`:
//! the lit colour of a surface is replaced by a few flat bands chosen by N.L, and a dark
//! outline is drawn as a back-face shell pushed out along the normals by a constant width in screen
//! space (the "inverted hull" technique of real-time anime rendering). Both are GLSL replacements
//! on VTK's own polydata shaders, so they cost nothing per frame on the CPU and follow every camera
//! move; the geometry is never copied or filtered.
//!
//! Depends on VTK's OpenGL2 rendering only (no Qt): the modeler's view and the offscreen
//! renderScene (style "toon", render.h) draw it the same way.

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>

namespace tuft::vtk {

//! How the toon look is drawn.
struct ToonOptions {
  std::array<double, 3> lightDirection{
      -0.35, 0.55,
      0.76}; //!< towards the light, in camera coordinates (x right, y up, z towards the viewer)
  double highlightThreshold = 0.93; //!< N.L above which the lightest band (a highlight) is used
  double litThreshold = 0.35;       //!< N.L above which the lit band is used
  double shadowThreshold =
      -0.05; //!< N.L above which the half-shadow band is used, below it the core shadow
  double highlightBrightness = 1.18;                    //!< colour factor of the highlight band
  double litBrightness = 1.0;                           //!< colour factor of the lit band
  double halfShadowBrightness = 0.72;                   //!< colour factor of the half-shadow band
  double shadowBrightness = 0.52;                       //!< colour factor of the core-shadow band
  double outlineWidth = 2.0;                            //!< outline width in pixels
  std::array<double, 3> outlineColor{0.08, 0.06, 0.10}; //!< outline colour (linear RGB 0..1)
};

//! Makes `actor` draw in flat colour bands instead of smooth lighting. Its colour (the
//! property's or per-vertex scalars) is kept; only the lighting is replaced. Needs point
//! normals on the actor's input (the hair and head polydata have them).
void applyToonShading(vtkActor* actor, const ToonOptions& options = {});

//! Restores VTK's own lighting on an actor changed by applyToonShading.
void removeToonShading(vtkActor* actor);

//! An outline actor for `surface` (which needs point normals): the same polydata drawn as a
//! back-face shell, pushed out along the normals by options.outlineWidth pixels, in
//! options.outlineColor. It has its own mapper on the same data (VTK shares the vertex
//! buffers between both), so it follows every change of `surface`. `width` x `height` is the
//! size in pixels of the picture it is drawn into (call setOutlineViewport when that changes).
vtkSmartPointer<vtkActor> makeOutlineActor(vtkPolyData* surface, int width, int height,
                                           const ToonOptions& options = {});

//! Keeps an outline's width constant in pixels when the picture's size changes.
void setOutlineViewport(vtkActor* outline, int width, int height, const ToonOptions& options = {});

} // namespace tuft::vtk
