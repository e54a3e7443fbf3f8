// Unit tests of engine/io/vtk_compression: the header words of VTK's compressed layout, each
// block a whole .xz stream as vtkLZMADataCompressor decodes it (lzma_stream_buffer_decode),
// lossless, and the same bytes for any thread count.
#include "engine/io/vtk_compression.h"

#include <gtest/gtest.h>
#include <lzma.h>
#include <omp.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace quern::io {
namespace {

std::vector<std::uint64_t> header(const std::string& packed) {
  std::uint64_t blocks = 0;
  std::memcpy(&blocks, packed.data(), 8);
  std::vector<std::uint64_t> words(3 + blocks);
  std::memcpy(words.data(), packed.data(), words.size() * 8);
  return words;
}

// Decodes every block from the header's sizes.
std::string decode(const std::string& packed) {
  const std::vector<std::uint64_t> h = header(packed);
  std::string out;
  std::size_t at = h.size() * 8;
  for (std::size_t b = 0; b < h[0]; ++b) {
    const bool last = b + 1 == h[0];
    std::string block(last && h[2] != 0 ? h[2] : h[1], '\0');
    std::uint64_t memory_limit = UINT64_MAX;
    std::size_t in_pos = 0, out_pos = 0;
    EXPECT_EQ(lzma_stream_buffer_decode(
                  &memory_limit, 0, nullptr,
                  reinterpret_cast<const std::uint8_t*>(packed.data() + at), &in_pos, h[3 + b],
                  reinterpret_cast<std::uint8_t*>(block.data()), &out_pos, block.size()),
              LZMA_OK)
        << "block " << b;
    EXPECT_EQ(in_pos, h[3 + b]) << "block " << b << " is one whole stream";
    EXPECT_EQ(out_pos, block.size()) << "block " << b;
    out += block;
    at += h[3 + b];
  }
  EXPECT_EQ(at, packed.size()) << "bytes after the last block";
  return out;
}

std::string sample(std::size_t n) {
  std::string s(n, '\0');
  std::uint32_t x = 12345;
  for (std::size_t i = 0; i < n; ++i) s[i] = char((x = x * 1664525u + 1013904223u) >> 29);
  return s;
}

TEST(VtkCompression, PartialLastBlockIsNamedInTheHeader) {
  const std::string data = sample(2 * kVtkBlockSize + 100);
  const std::string packed = compressVtkBlocks(data.data(), data.size());
  const std::vector<std::uint64_t> h = header(packed);
  EXPECT_EQ(h[0], 3u);
  EXPECT_EQ(h[1], kVtkBlockSize);
  EXPECT_EQ(h[2], 100u);
  EXPECT_EQ(decode(packed), data);
}

TEST(VtkCompression, FullLastBlockHasZeroInTheHeader) {
  const std::string data = sample(kVtkBlockSize);
  const std::string packed = compressVtkBlocks(data.data(), data.size());
  EXPECT_EQ(header(packed), (std::vector<std::uint64_t>{1, kVtkBlockSize, 0, header(packed)[3]}));
  EXPECT_EQ(decode(packed), data);
}

TEST(VtkCompression, ArrayBelowTheSmallestDictionaryDecodes) {
  // The dictionary is cut to the block but never below liblzma's 4 KiB minimum.
  const std::string data = sample(100);
  const std::string packed = compressVtkBlocks(data.data(), data.size());
  EXPECT_EQ(header(packed)[0], 1u);
  EXPECT_EQ(decode(packed), data);
}

TEST(VtkCompression, EmptyArrayIsAHeaderWithoutBlocks) {
  const std::string packed = compressVtkBlocks(nullptr, 0);
  EXPECT_EQ(packed.size(), 24u);
  EXPECT_EQ(header(packed), (std::vector<std::uint64_t>{0, kVtkBlockSize, 0}));
}

TEST(VtkCompression, SameBytesForAnyThreadCount) {
  // Several blocks: they are compressed in parallel.
  const std::string data = sample(9 * kVtkBlockSize + 7);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const std::string one = compressVtkBlocks(data.data(), data.size());
  omp_set_num_threads(2);
  const std::string two = compressVtkBlocks(data.data(), data.size());
  omp_set_num_threads(threads);
  EXPECT_EQ(one, two);
  EXPECT_EQ(decode(two), data);
}

}  // namespace
}  // namespace quern::io
