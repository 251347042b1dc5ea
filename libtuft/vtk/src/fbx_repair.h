#pragma once
//! \file fbx_repair.h
//! A repair of the binary FBX files Debian's Assimp 5.2.5 writes. Its writer ends every nested
//! node list without the null record (25 zero bytes in FBX 7.5) that readers look for: the
//! 25-byte constant is a char array turned into an empty std::string on its way to the stream
//! (assimp issue 4686, fixed in Assimp 5.3). Readers (Assimp's own, Blender's, the FBX SDK)
//! then take the next node's header for a child and stop with "block offset is out of range".
//! Internal to the bridge: scene_export.cpp runs it on every FBX it writes.

#include <cstdint>
#include <string>
#include <vector>

namespace tuft::vtk::detail {

//! The file `bytes` (binary FBX, version 7500 or later) with a null record closing every
//! nested node list and every node's end offset recomputed; the top-level null record and the
//! footer are kept, its 16-byte alignment padding recomputed. A list that already ends in a
//! null record is left as it is, so repairing a good file changes nothing. Throws IoError
//! naming `what` for a file whose node structure cannot be read.
std::vector<std::uint8_t> repairFbxNullRecords(const std::vector<std::uint8_t>& bytes,
                                               const std::string& what);

} // namespace tuft::vtk::detail
