#pragma once
//! \file scene_export.h
//! The hair, and the head when asked for, as a scene for game engines and DCC tools (Blender,
//! Unity, Unreal), written through Assimp: glTF 2.0 (.gltf with its .bin, and .glb) and
//! binary FBX. docs/interop.md describes the layout for the people who load these files.
//!
//! - Nodes: a root node named after the project; under it "hair" holds one node per tuft
//!   ("tuft <id>", or "tuft <id> <name>"), each with the one mesh of that tuft, so a tuft can
//!   be selected, hidden or deleted on its own; "head" (its own node and mesh) sits beside
//!   "hair" when the head is written. "hair" and "head" carry the rotation from the modelling
//!   frame (Z up, face towards -Y) into the frame of glTF and FBX (Y up, front towards +Z)
//!   and, in glTF, the scale from centimetres (the project's unit, FBX's unit) to metres; the
//!   vertex positions themselves stay in project units.
//! - Materials: one per distinct tuft colour ("hair #rrggbb"), shared by every tuft of that
//!   colour, and "skin" for the head. glTF multiplies the base colour by the vertex colours,
//!   so there the hair materials' base colour is white and COLOR_0 carries the tuft colour
//!   (linear, as glTF requires); in FBX the material's diffuse colour and the vertex colours
//!   both carry the tuft colour as its sRGB values.
//! - Vertices: positions, unit normals, texture coordinates (u around the tuft, v = s from the
//!   root to the tip), vertex colours. The swept tuft is closed with `sides` vertices per
//!   ring, so u would jump from (sides-1)/sides back to 0 across the last column of quads;
//!   here every vertex on that seam gets a copy with u = 1, so that u runs from 0 to 1 without
//!   wrapping and a texture can be painted across the whole tuft. The copies share position
//!   and normal with their originals: the surface is still closed, only the UV layout is cut.

#include "tuft/vtk/writers.h"

#include "tuft/mesh.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace tuft::vtk {

//! The formats written through Assimp.
enum class SceneFormat {
  Gltf, //!< .gltf (JSON) with its buffer in "<stem>.<hash>.bin" beside it (writeHairScene)
  Glb,  //!< .glb (binary glTF, one file)
  Fbx   //!< .fbx (binary FBX)
};

//! The scene format of a file name's extension (".gltf", ".glb", ".fbx", case ignored), or
//! nothing for any other extension.
std::optional<SceneFormat> sceneFormatFor(const std::string& path);

//! Vertices of the hair in the scene formats: the mesh's own vertices plus the seam copies
//! (one per vertex at u = 0 that a triangle across the seam uses; one per ring for a swept
//! tuft). A triangle crosses the seam when its u values span more than one half.
std::size_t sceneVertexCount(const tuft::HairMesh& mesh);

//! Writes `mesh` (every triangle must lie in a tuft range and use only that tuft's vertices)
//! and options.head as a scene in `format`, through the atomic writer (tuft/atomic_file.h):
//! Assimp writes a .gltf with its .bin, or a .glb, into temporary files beside the target,
//! which are then renamed into place; an FBX into memory (Assimp 5.2's FBX writer aborts on a
//! write that fails), whose bytes the atomic writer writes.
//! A .gltf's buffer goes into "<stem>.<hash>.bin" beside it: the stem with every character
//! outside A-Z, a-z, 0-9, "-._~" replaced by "_", and 16 hex digits of a hash of the .bin's
//! bytes (a file of that name with other bytes: "-2", "-3" ... after them). The .bin is renamed
//! into place first, the .gltf second, then the .bin the old .gltf named (under this naming, or
//! the "<stem>.bin" of earlier versions) is removed, so that the .gltf on disk always names a
//! complete .bin that holds its buffer, whenever the program is stopped.
//! Throws InvalidInput for a mesh that cannot be split into tufts (validateHairMesh, a
//! triangle outside every range), IoError when Assimp or the file system fails; the
//! targets are then left as they were. Returns the files written: `path`, then the .bin of a
//! .gltf.
std::vector<std::string> writeHairScene(const tuft::HairMesh& mesh, const std::string& path,
                                        SceneFormat format, const HairFileOptions& options);

} // namespace tuft::vtk
