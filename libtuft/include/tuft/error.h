#pragma once
//! \file error.h
//! The one small exception hierarchy of libtuft. Every message names the thing and the
//! reason (for project files: the JSON path, e.g. "tufts[3].d: 0 is outside 1..100").
//! Front ends catch at the edge: the CLI exits 2 on InvalidInput and RefusedOutput, 1 on any
//! other Error.

#include <stdexcept>
#include <string>

namespace tuft {

//! Base of every error libtuft throws.
class Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

//! The input (a file, a parameter, a mesh) is not acceptable. Nothing was changed.
class InvalidInput : public Error {
public:
  using Error::Error;
};

//! The input asks for more than a documented limit allows (kMaxHairTriangles, say): an
//! InvalidInput that a caller choosing among settings can tell from a broken input.
class LimitExceeded : public InvalidInput {
public:
  using InvalidInput::InvalidInput;
};

//! Reading or writing a file failed for a reason outside the input's content.
class IoError : public Error {
public:
  using Error::Error;
};

//! A file was not written because of what was named as the output: a folder, a device, a
//! FIFO, no file name, or a file the same command reads (tuft/atomic_file.h, CommandInputs).
//! Nothing was written. Front ends report it as bad input (the CLI: exit status 2).
class RefusedOutput : public IoError {
public:
  using IoError::IoError;
};

} // namespace tuft
