#pragma once
//! \file bounded_file.h
//! Reading a whole text file that the library parses (a project, a preset) with a size limit,
//! so that a huge or endless input is refused before it is held in memory.

#include <cstdint>
#include <string>

namespace tuft::detail {

//! The bytes of the regular file `path`. InvalidInput "<path>: no such file", "<path>: is a
//! directory", "<path>: not a regular file" (a FIFO or a device would block or never end),
//! "<path>: cannot read: <reason>", and "<path>: larger than <limit in MiB> MiB, too large for
//! <what>" (`what`: "a project file") when it is larger than `limit` bytes, told by its size
//! before reading and by what was read.
std::string readBoundedFile(const std::string& path, std::uintmax_t limit, const char* what);

} // namespace tuft::detail
