#include "fbx_repair.h"

#include "tuft/error.h"

#include <cstring>

namespace tuft::vtk::detail {

namespace {

// "Kaydara FBX Binary  \0" 0x1a 0x00, then the version (uint32).
constexpr std::size_t kHeaderSize = 27;
constexpr std::size_t kRecordHeader =
    25; // end offset, property count, property bytes (uint64), name length (uint8)
constexpr std::size_t kNullRecord = 25;
constexpr std::size_t kFooterId = 16;
constexpr std::size_t kFooterMagic = 16;
constexpr std::uint32_t kFirst64BitVersion = 7500;

std::uint64_t readU64(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | b[at + i];
  return v;
}

void writeU64(std::vector<std::uint8_t>& b, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) b[at + i] = std::uint8_t(v >> (8 * i));
}

class Repair {
public:
  Repair(const std::vector<std::uint8_t>& in, const std::string& what) : in_(in), what_(what) {}

  std::vector<std::uint8_t> run() {
    if (in_.size() < kHeaderSize || std::memcmp(in_.data(), "Kaydara FBX Binary  ", 20) != 0) {
      fail("not a binary FBX file");
    }
    const std::uint32_t version = std::uint32_t(in_[23]) | std::uint32_t(in_[24]) << 8 |
                                  std::uint32_t(in_[25]) << 16 | std::uint32_t(in_[26]) << 24;
    if (version < kFirst64BitVersion)
      fail("FBX version " + std::to_string(version) + " is not 7500 or later");
    out_.assign(in_.begin(), in_.begin() + kHeaderSize);
    std::size_t at = kHeaderSize;
    // Top-level records until the null record that Assimp does write at the top level.
    for (;;) {
      if (at + kNullRecord > in_.size()) fail("the top-level node list has no end");
      if (isNull(at)) break;
      at = copyRecord(at, in_.size());
    }
    out_.insert(out_.end(), kNullRecord, 0);
    at += kNullRecord;
    // Footer: an id, zero padding to a multiple of 16 bytes (16 when already aligned), 4 zero
    // bytes, the version, 120 zero bytes, a magic number. The padding depends on where the
    // footer starts, which the repair moved.
    if (at + kFooterId + kFooterMagic > in_.size()) fail("the footer is missing");
    out_.insert(out_.end(), in_.begin() + at, in_.begin() + at + kFooterId);
    const std::size_t pad = 16 - out_.size() % 16;
    out_.insert(out_.end(), pad + 4, 0);
    for (int i = 0; i < 4; ++i) out_.push_back(std::uint8_t(version >> (8 * i)));
    out_.insert(out_.end(), 120, 0);
    out_.insert(out_.end(), in_.end() - kFooterMagic, in_.end());
    return std::move(out_);
  }

private:
  [[noreturn]] void fail(const std::string& why) const {
    throw IoError("cannot write " + what_ + ": the FBX writer's output cannot be read back (" +
                  why + ")");
  }

  bool isNull(std::size_t at) const {
    for (std::size_t i = 0; i < kNullRecord; ++i)
      if (in_[at + i] != 0) return false;
    return true;
  }

  // Copies the record at `at` (which must end by `limit`) with its children, closing a child
  // list with a null record; returns where the next record starts in the input.
  std::size_t copyRecord(std::size_t at, std::size_t limit) {
    if (at + kRecordHeader > limit) fail("a node header runs past its parent");
    const std::uint64_t end = readU64(in_, at);
    const std::uint64_t propertyBytes = readU64(in_, at + 16);
    const std::size_t nameLength = in_[at + 24];
    const std::size_t propertiesEnd = at + kRecordHeader + nameLength + propertyBytes;
    if (end <= at || end > limit || propertiesEnd > end)
      fail("a node's end offset is out of range");

    const std::size_t start = out_.size();
    out_.insert(out_.end(), in_.begin() + at, in_.begin() + propertiesEnd);
    std::size_t child = propertiesEnd;
    if (child < end) { // a nested list
      while (child < end) {
        if (end - child == kNullRecord && isNull(child)) { // already closed properly
          child = end;
          break;
        }
        child = copyRecord(child, end);
      }
      out_.insert(out_.end(), kNullRecord, 0);
    }
    writeU64(out_, start, out_.size());
    return end;
  }

  const std::vector<std::uint8_t>& in_;
  const std::string& what_;
  std::vector<std::uint8_t> out_;
};

} // namespace

std::vector<std::uint8_t> repairFbxNullRecords(const std::vector<std::uint8_t>& bytes,
                                               const std::string& what) {
  return Repair(bytes, what).run();
}

} // namespace tuft::vtk::detail
