#pragma once
//! \file render.h
//! Offscreen pictures of a hairstyle on its head, and their comparison with baseline
//! pictures the way vtkTesting compares them (vtkImageDifference, thresholded error).
//!
//! The views, lights and materials are those of look.h, shared with the modeler's view.
//!
//! Debian's VTK 9.1 renders through X11/GLX only and aborts the whole process when there is
//! no X server, so renderScene checks displayAvailable() first and throws instead, saying
//! what is wrong; what to do about it is the front end's to say (`tuft render` names a
//! virtual X server and the OSMesa route of docs/interop.md). Rendering never switches to
//! OSMesa by itself: that renderer is another VTK with other pictures, which a baseline
//! comparison must not be fed silently.

#include "tuft/head.h"
#include "tuft/mesh.h"
#include "tuft/vtk/look.h"

#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace tuft::vtk {

//! What a picture shows and how big it is.
struct RenderOptions {
  int width = 800;                    //!< picture width in pixels (1..8192)
  int height = 800;                   //!< picture height in pixels (1..8192)
  std::string view = "three-quarter"; //!< one of renderViews() (look.h)
  bool showHead = true;               //!< draw the head under the hair
  std::string style = "shaded";       //!< one of renderStyles()
  //! When set, the camera is aimed at these bounds (x min, x max, y min, y max, z min, z max)
  //! instead of the scene's, so that pictures of a moving scene share one camera; the depth
  //! range covers both.
  std::optional<std::array<double, 6>> frameBounds;
};

//! The hair drawing styles: "shaded" (smooth, from the sweep's normals), "flat" (one
//! shade per triangle), "wireframe" (the triangle edges), "toon" (hair and head in flat
//! colour bands with dark outlines of a fixed width in pixels, the modeler's cel-shaded look:
//! toon.h).
std::vector<std::string> renderStyles();

//! Whether an X display can be opened ($DISPLAY set and XOpenDisplay succeeding). When not,
//! `why` (if given) receives what is wrong: "no X display (DISPLAY is not set)" or "cannot
//! open the X display \"NAME\"".
bool displayAvailable(std::string* why = nullptr);

//! Renders `head` (in kSkinColor, when options.showHead) and `hair` (may be null or
//! empty) offscreen and returns the picture (RGB, unsigned char). The hair is one actor; its
//! point array "Colors" (3 x unsigned char, see tuftColors) gives the per-tuft colours, else
//! kDefaultHairColor is used. For the style "toon", hair without point normals gets
//! them computed (the outline is pushed out along them). Camera, lights and background are
//! fixed for each view so that the same scene gives the same picture. Throws InvalidInput for
//! unknown options or nothing to show, IoError when no display is available (see displayAvailable).
vtkSmartPointer<vtkImageData> renderScene(const tuft::HeadMesh& head, vtkPolyData* hair,
                                          const RenderOptions& options);

//! renderScene for a swept hairstyle: hairToPolyData plus its tuft colours.
vtkSmartPointer<vtkImageData> renderHairstyle(const tuft::HeadMesh& head,
                                              const tuft::HairMesh& hair,
                                              const RenderOptions& options);

//! Writes `image` as a PNG file, atomically (see writeFileAtomically). Throws IoError.
void writePng(vtkImageData* image, const std::string& path);

//! Reads a PNG file as RGB (an alpha channel is dropped; png_read.cpp). Throws IoError when
//! the file is missing, not a PNG, corrupt or truncated (any libpng error) or larger than
//! 8192 pixels a side, InvalidInput when it is not 8-bit RGB or RGBA (grey, 16 bits).
vtkSmartPointer<vtkImageData> readPng(const std::string& path);

//! The outcome of comparing a picture with a baseline.
struct ImageComparison {
  double error = 0;       //!< vtkImageDifference's thresholded error (infinite when sizes differ)
  double threshold = 0;   //!< the largest error that passes
  bool passed = false;    //!< error <= threshold and the sizes are equal
  int width = 0;          //!< picture width
  int height = 0;         //!< picture height
  int baselineWidth = 0;  //!< baseline width
  int baselineHeight = 0; //!< baseline height
};

//! The error vtkTesting's legacy comparison (vtkRegressionTestImage) would report: RGB only,
//! vtkImageDifference with its default pixel threshold, averaging and shift allowance, and
//! its GetThresholdedError(). Pictures of different sizes fail. Throws IoError when the
//! baseline cannot be read, InvalidInput when `image` is not an 8-bit RGB(A) picture.
ImageComparison compareImages(vtkImageData* image, const std::string& baselinePng,
                              double threshold);

//! compareImages on two in-memory pictures.
ImageComparison compareImages(vtkImageData* image, vtkImageData* baseline, double threshold);

} // namespace tuft::vtk
