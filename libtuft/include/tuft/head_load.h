#pragma once
//! \file head_load.h
//! The head a project refers to, once its file is read: the rotation from the file's up/front
//! axes, the project's 4x4 transform (a mirroring one reverses the triangles), the bundled
//! heads' metadata (heads/<name>.json: up, front, center) and H, given or fitted to the
//! cranium (docs/project-format.md, "head"). The core reads no mesh file itself: the caller
//! passes a reader (the VTK bridge's in tuft/vtk/head_io.h, the Python package's own), so that
//! every program that loads a project's head makes the same mesh, to the bit.

#include "tuft/head.h"
#include "tuft/project.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace tuft {

//! Turns a head file's path into its mesh as stored: vertices and triangles in the file's own
//! frame, named after the file; H is not read. Throws InvalidInput naming the file for one it
//! cannot read.
using HeadFileReader = std::function<HeadMesh(const std::string& path)>;

//! The file at `path` read with `read`, rotated from the file's `up`/`front` axes into the
//! modelling frame (orientHead) and validated (validateHead, naming `path`). H is left as the
//! reader gave it.
HeadMesh readHead(const std::string& path, Axis up, Axis front, const HeadFileReader& read);

//! Names of the bundled heads in `dataDirectory`/heads (a <name>.ply, the extension's case
//! ignored, with a <name>.json beside it), sorted; none when the folder cannot be listed.
std::vector<std::string> builtinHeads(const std::string& dataDirectory);

//! The bundled head `name` of `dataDirectory` in the modelling frame, with its stored H: its
//! <name>.json gives the PLY's "up" (default "+z") and "front" (default "-y") and "center" (H
//! in the file's frame, rotated with the vertices). Throws InvalidInput for an unknown name
//! (listing the available ones), JSON that does not parse, an axis that is not a string or not
//! an axis, a "center" that is not 3 numbers, or a mesh `read` or validateHead refuses.
HeadMesh loadBuiltinHead(const std::string& name, const std::string& dataDirectory,
                         const HeadFileReader& read);

//! True when `m` (row-major 4x4) is exactly the identity.
bool isIdentityTransform(const std::array<double, 16>& m);

//! Applies the row-major affine 4x4 `m` to the vertices, and to H when `moveCenter`; a
//! mirroring matrix (negative determinant) also reverses every triangle so that the mesh stays
//! outward-oriented. Throws InvalidInput ("head.transform: ...") for an entry that is not
//! finite, a last row other than 0 0 0 1, or a singular matrix, leaving the mesh unchanged.
void transformHead(HeadMesh& head, const std::array<double, 16>& m, bool moveCenter);

//! The head `ref` refers to: the builtin of `dataDirectory` or the file (relative to
//! `projectDir` unless absolute or `projectDir` is empty) read with `read`, rotated by
//! ref.up/ref.front (which describe the mesh as stored: "+z"/"-y" leave a builtin as it is),
//! then ref.transform applied (transformHead; a builtin's H moves with it); H = ref.center
//! when set, else the builtin's stored H carried along, else fitCraniumCenter of the final
//! mesh. Validated at the end, naming the head.
HeadMesh loadHead(const HeadReference& ref, const std::string& projectDir,
                  const std::string& dataDirectory, const HeadFileReader& read);

} // namespace tuft
