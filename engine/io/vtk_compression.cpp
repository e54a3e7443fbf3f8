#include "engine/io/vtk_compression.h"

#include <lzma.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace quern::io {

namespace {

// One .xz stream of preset kVtkLzmaPreset, its dictionary cut to the block: the encoder's tables
// scale with the dictionary, and clearing preset 1's 1 MiB one for every block of a frame cost
// more than compressing it. A dictionary as long as the data loses no match.
lzma_ret compressBlock(const char* data, std::size_t n, std::string& out, std::size_t& out_size) {
  lzma_options_lzma options;
  if (lzma_lzma_preset(&options, kVtkLzmaPreset)) return LZMA_OPTIONS_ERROR;
  options.dict_size = std::max<std::uint32_t>(LZMA_DICT_SIZE_MIN, static_cast<std::uint32_t>(n));
  const lzma_filter filters[] = {{LZMA_FILTER_LZMA2, &options}, {LZMA_VLI_UNKNOWN, nullptr}};
  return lzma_stream_buffer_encode(const_cast<lzma_filter*>(filters), LZMA_CHECK_CRC32, nullptr,
                                   reinterpret_cast<const std::uint8_t*>(data), n,
                                   reinterpret_cast<std::uint8_t*>(out.data()), &out_size,
                                   out.size());
}

}  // namespace

std::string compressVtkBlocks(const char* data, std::size_t size) {
  const std::size_t blocks = (size + kVtkBlockSize - 1) / kVtkBlockSize;
  std::vector<std::string> packed(blocks);
  bool failed = false;
#pragma omp parallel for schedule(dynamic) if (blocks > 1) reduction(|| : failed)
  for (long b = 0; b < static_cast<long>(blocks); ++b) {
    const std::size_t begin = static_cast<std::size_t>(b) * kVtkBlockSize;
    const std::size_t n = std::min(kVtkBlockSize, size - begin);
    std::string& out = packed[static_cast<std::size_t>(b)];
    out.resize(lzma_stream_buffer_bound(n));
    std::size_t out_size = 0;
    const lzma_ret rc = compressBlock(data + begin, n, out, out_size);
    failed = failed || rc != LZMA_OK;
    out.resize(out_size);
  }
  if (failed) throw std::runtime_error("liblzma could not compress a VTK data block");
  std::vector<std::uint64_t> header{blocks, kVtkBlockSize, size % kVtkBlockSize};
  for (const std::string& p : packed) header.push_back(p.size());
  std::string bytes(reinterpret_cast<const char*>(header.data()),
                    header.size() * sizeof(std::uint64_t));
  for (const std::string& p : packed) bytes += p;
  return bytes;
}

}  // namespace quern::io
