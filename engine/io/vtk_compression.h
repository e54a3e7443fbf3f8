// VTK's compressed binary layout with LZMA (vtkLZMADataCompressor, read by VTK's XML readers and
// ParaView since VTK 8.1): the bytes cut into blocks of kVtkBlockSize, each compressed on its own
// into a complete .xz stream (lzma_easy_buffer_encode, CRC32 check, as VTK writes them), behind a
// header of UInt64 words [block count, block size, uncompressed size of the last block if partial
// (0: the last block is full), compressed size of each block]. Each block is compressed into its
// own slot, in parallel: the bytes do not depend on the thread count.
//
// Why LZMA and not zlib: a frame is mostly float coordinates and triangle indices, which deflate
// leaves at 57 % and 24 % of their size; LZMA's range coder takes them to about 35 % and 12 %,
// so the default goat run's frames are 17 MB instead of 29 MB for the same CPU time at preset 1
// (docs/outputs.md, "contacts/").
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace quern::io {

// 128 KiB: larger blocks than VTK's default 32 KiB give LZMA a longer history (4 % smaller
// frames); VTK's readers take the block size from the header (unit: bytes).
inline constexpr std::size_t kVtkBlockSize = 131072;
// xz preset 1: within 5 % of preset 6's size at a quarter of its time.
inline constexpr std::uint32_t kVtkLzmaPreset = 1;

// The header and the compressed blocks of `size` bytes at `data`, ready to append.
std::string compressVtkBlocks(const char* data, std::size_t size);

}  // namespace quern::io
