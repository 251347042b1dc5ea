#pragma once
//! \file fuzz_head.h
//! The head fuzz targets' work (fuzz_head.cpp), for the targets that make their own files.

#include <cstddef>
#include <cstdint>

namespace tuft::fuzz {

//! Writes `data` to a temporary file with the extension TUFT_FUZZ_HEAD_EXTENSION, reads it
//! with tuft::vtk::readHeadFile and uses the head as the CLI does, aborting (a finding) on any
//! broken property. Returns false when readHeadFile refused the file with a tuft::Error.
bool readAndUseHead(const std::uint8_t* data, std::size_t size);

} // namespace tuft::fuzz
