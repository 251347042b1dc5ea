#pragma once
//! \file memory.h
//! Large fresh arrays: the sweep, the VTK bridge and the benchmarks allocate tens of megabytes
//! at a time, and on a virtual machine faulting their pages in 4 KiB at a time costs more than
//! writing them (docs/performance.md).

#include <cstddef>

namespace tuft {

//! Arrays at least this large are advised huge pages when they are allocated.
constexpr std::size_t kHugePageBytes = std::size_t(4) << 20;

//! Asks the kernel to back the 2 MiB-aligned inside of [data, data + bytes), a new allocation
//! not touched yet, with huge pages (madvise MADV_HUGEPAGE) when it is at least kHugePageBytes.
//! Linux only; elsewhere, and for smaller arrays, it does nothing. Only a hint: the contents
//! and the lifetime of the memory are unchanged.
void adviseHugePages(void* data, std::size_t bytes);

} // namespace tuft
