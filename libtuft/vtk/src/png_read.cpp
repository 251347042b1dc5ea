// Reading a PNG picture (a baseline of `tuft render --baseline`) with libpng directly, under
// its setjmp error handling (docs/reliability.md, "Readers"). vtkPNGReader reports a libpng
// error and then goes on with the half-read picture (a corrupt or truncated file ended in a
// SEGV); here every libpng error ends the reading with an IoError naming the file, before
// anything is returned, and the picture's size is bounded before its rows are allocated.

#include "tuft/vtk/render.h"

#include "tuft/error.h"

#include <png.h>
#include <vtkImageData.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace tuft::vtk {

namespace {

// The largest picture read: the largest tuft renders (8192 pixels a side, parseSize).
constexpr png_uint_32 kMaxPngSide = 8192;

struct PngReading {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::FILE* file = nullptr;
  char error[200] = {};  // libpng's message; a C buffer, since the error handler longjmps
  bool tooLarge = false; // libpng warned that a side is beyond png_set_user_limits
};

extern "C" void onPngError(png_structp png, png_const_charp message) {
  auto* reading = static_cast<PngReading*>(png_get_error_ptr(png));
  std::snprintf(reading->error, sizeof reading->error, "%s", message ? message : "error");
  png_longjmp(png, 1);
}

// libpng's warnings (a wrong CRC in an ancillary chunk, extra data) would go to stderr; the one
// before "Invalid IHDR data" says why.
extern "C" void onPngWarning(png_structp png, png_const_charp message) {
  auto* reading = static_cast<PngReading*>(png_get_error_ptr(png));
  if (message && std::strstr(message, "exceeds user limit")) reading->tooLarge = true;
}

// libpng's own reading says "Read Error" at the end of the file.
extern "C" void readPngData(png_structp png, png_bytep data, png_size_t length) {
  auto* reading = static_cast<PngReading*>(png_get_io_ptr(png));
  if (std::fread(data, 1, length, reading->file) != length)
    png_error(png, std::ferror(reading->file) ? "read error" : "the file ends early (truncated)");
}

// The image rows as 8-bit RGB or RGBA, top row first, in `pixels`; false with
// `reading.error` set on any libpng error. Nothing with a destructor may live in this frame
// between the setjmp and a longjmp to it: the buffers are the caller's.
bool readRows(PngReading& reading, std::vector<unsigned char>& pixels, std::vector<png_bytep>& rows,
              png_uint_32& width, png_uint_32& height, int& channels) {
  if (setjmp(png_jmpbuf(reading.png))) return false;
  png_set_read_fn(reading.png, &reading, readPngData);
  png_set_user_limits(reading.png, kMaxPngSide, kMaxPngSide);
  png_read_info(reading.png, reading.info);
  // The conversions vtkPNGReader makes: a palette to RGB, grey below 8 bits to 8 bits, a
  // transparent colour to an alpha channel.
  const int colorType = png_get_color_type(reading.png, reading.info);
  const int bitDepth = png_get_bit_depth(reading.png, reading.info);
  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(reading.png);
  if (colorType == PNG_COLOR_TYPE_GRAY && bitDepth < 8) png_set_expand_gray_1_2_4_to_8(reading.png);
  if (png_get_valid(reading.png, reading.info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(reading.png);
  png_set_interlace_handling(reading.png);
  png_read_update_info(reading.png, reading.info);
  width = png_get_image_width(reading.png, reading.info);
  height = png_get_image_height(reading.png, reading.info);
  channels = png_get_channels(reading.png, reading.info);
  if (png_get_bit_depth(reading.png, reading.info) != 8 || channels < 3) {
    channels = 0; // not RGB(A) in 8 bits: the caller refuses it before reading the rows
    return true;
  }
  const std::size_t rowBytes = png_get_rowbytes(reading.png, reading.info);
  if (rowBytes != static_cast<std::size_t>(width) * static_cast<std::size_t>(channels)) {
    std::snprintf(reading.error, sizeof reading.error, "unexpected row size");
    return false;
  }
  pixels.resize(rowBytes * height);
  rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = pixels.data() + rowBytes * y;
  png_read_image(reading.png, rows.data());
  png_read_end(reading.png, nullptr);
  return true;
}

std::string printable(const char* text) {
  std::string out(text);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  return out;
}

} // namespace

vtkSmartPointer<vtkImageData> readPng(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw IoError(path + ": no such file");
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw IoError("cannot read " + path + ": " + std::strerror(errno));
  png_byte signature[8] = {};
  const std::size_t got = std::fread(signature, 1, sizeof signature, file);
  if (got != sizeof signature || png_sig_cmp(signature, 0, sizeof signature) != 0) {
    std::fclose(file);
    throw IoError(path + ": not a PNG file");
  }
  PngReading reading;
  reading.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &reading, onPngError, onPngWarning);
  if (reading.png) reading.info = png_create_info_struct(reading.png);
  if (!reading.png || !reading.info) {
    png_destroy_read_struct(&reading.png, &reading.info, nullptr);
    std::fclose(file);
    throw IoError("cannot read " + path + ": out of memory");
  }
  png_set_sig_bytes(reading.png, sizeof signature);
  std::vector<unsigned char> pixels;
  std::vector<png_bytep> rows;
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int channels = 0;
  bool ok = false;
  try {
    reading.file = file;
    ok = readRows(reading, pixels, rows, width, height, channels);
  } catch (const std::bad_alloc&) {
    std::snprintf(reading.error, sizeof reading.error, "out of memory");
  }
  png_destroy_read_struct(&reading.png, &reading.info, nullptr);
  std::fclose(file);
  if (!ok && reading.tooLarge)
    throw IoError("cannot read " + path + ": larger than " + std::to_string(kMaxPngSide) +
                  " pixels a side, the most tuft renders");
  if (!ok) throw IoError("cannot read " + path + ": " + printable(reading.error));
  if (channels == 0) throw InvalidInput(path + ": not an 8-bit RGB or RGBA picture");

  // VTK's pictures start at the bottom row; an alpha channel is dropped.
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(static_cast<int>(width), static_cast<int>(height), 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(image->GetScalarPointer());
  for (png_uint_32 y = 0; y < height; ++y) {
    const unsigned char* row = rows[height - 1 - y];
    unsigned char* target = out + static_cast<std::size_t>(y) * width * 3;
    for (png_uint_32 x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) target[x * 3 + c] = row[x * channels + c];
  }
  return image;
}

} // namespace tuft::vtk
