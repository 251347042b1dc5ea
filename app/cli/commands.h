#pragma once
//! \file commands.h
//! The subcommands of the `tuft` command-line tool, each a function of a plain options
//! struct. They throw tuft::InvalidInput for bad input and tuft::IoError for failures outside
//! the input; main() turns those into one line on stderr and an exit status.

#include <cstddef>
#include <string>

namespace tuft::cli {

//! Exit status of a finished command: 0 = success, 3 = the picture differs from its
//! baseline (or there is no baseline).
using ExitStatus = int;

//! `tuft export PROJECT -o OUT.vtp|.ply|.obj|.stl|.gltf|.glb|.fbx [--max-triangles N]
//! [--sides M] [--samples K] [--with-head] [--rig] [--spring-bones]`
struct ExportOptions {
  std::string project;          //!< project file
  std::string output;           //!< mesh file; its extension picks the format
  std::size_t maxTriangles = 0; //!< fit the sweep into this many triangles; 0 = no budget
  int sides = 0;                //!< ring sides (3..64); 0 = the project's or the budget's choice
  int samples = 0;       //!< uniform sampling, K samples per Bezier segment (1..64); 0 = not fixed
  bool withHead = false; //!< write the head too
  int threads = 0;       //!< sweep threads, 0 = all
  bool rig = false;      //!< joints and skins (.gltf/.glb/.fbx); on for a project with a rig
  bool springBones = false; //!< VRMC_springBone 1.0 (.gltf/.glb); implies rig
};
ExitStatus runExport(const ExportOptions& options);

//! `tuft render PROJECT -o OUT.png [--size WxH] [--view V] [--no-head] [--baseline B.png]`
struct RenderCommandOptions {
  std::string project;                //!< project file
  std::string output;                 //!< picture to write (always written, also when comparing)
  std::string size = "800x800";       //!< WIDTHxHEIGHT in pixels
  std::string view = "three-quarter"; //!< camera position (tuft::vtk::renderViews)
  std::string style = "shaded";       //!< hair drawing style (tuft::vtk::renderStyles)
  bool noHead = false;                //!< leave the head out
  std::string baseline;               //!< PNG to compare with; empty = no comparison
  double threshold = 0.15;            //!< largest accepted error (vtkTesting's default)
  int threads = 0;                    //!< sweep threads, 0 = all
  double swingTime = -1; //!< >= 0: the hair swung to this time (s) of the head's rock (swing.h)
};
ExitStatus runRender(const RenderCommandOptions& options);

//! `tuft info PROJECT [--json]`
struct InfoOptions {
  std::string project; //!< project file
  bool json = false;   //!< print one JSON object instead of text
  int threads = 0;     //!< sweep threads, 0 = all
};
ExitStatus runInfo(const InfoOptions& options);

//! `tuft bake PROJECT -o OUT.tuft.json`
struct BakeOptions {
  std::string project; //!< project file
  std::string output;  //!< project file to write, every fill replaced by its tufts
};
ExitStatus runBake(const BakeOptions& options);

//! `tuft swing PROJECT [--frames N] [--dt S] [--amplitude DEG] [--period S] [--json]`: the
//! spring bones (tuft/spring.h) swung from rest with the head rocking (tuft::HeadRock).
struct SwingOptions {
  std::string project;     //!< project file
  int frames = 120;        //!< steps after the rest pose
  double dt = 1.0 / 60.0;  //!< seconds per step
  double amplitude = 20.0; //!< the rock's amplitude, degrees
  double period = 1.2;     //!< the rock's period, seconds
  bool json = false;       //!< every joint of every frame as JSON, glTF frame, metres
};
ExitStatus runSwing(const SwingOptions& options);

//! Parses "WIDTHxHEIGHT" (e.g. "800x600"); throws InvalidInput naming `what`.
void parseSize(const std::string& text, const std::string& what, int& width, int& height);

} // namespace tuft::cli
