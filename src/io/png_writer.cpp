#include "gg/io/png_writer.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "gg/common/atomic_file.h"
#include "gg/common/error.h"

namespace gg::io {

namespace {

// A stored deflate block carries at most 65535 bytes: its length field is 16 bits.
constexpr std::size_t kMaxStoredBlock = 65535;
// The zlib stream is split over IDAT chunks of bounded size. PNG limits a chunk to 2^31 - 1
// bytes, and smaller chunks keep the per-chunk buffers small for large images.
constexpr std::size_t kMaxIdatChunk = std::size_t{1} << 20;

// CRC-32 as used by PNG (ISO 3309 / ITU-T V.42, reflected polynomial 0xEDB88320), driven by a
// 256-entry table built once.
const std::array<std::uint32_t, 256>& crcTable() {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1U) != 0 ? 0xEDB88320U ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  return table;
}

// Continues a CRC over more bytes; start with crc = 0.
std::uint32_t updateCrc(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
  const auto& table = crcTable();
  std::uint32_t c = crc ^ 0xFFFFFFFFU;
  for (std::size_t i = 0; i < size; ++i) c = table[(c ^ data[i]) & 0xFFU] ^ (c >> 8);
  return c ^ 0xFFFFFFFFU;
}

// Adler-32 checksum of the uncompressed data, required at the end of a zlib stream.
class Adler32 {
 public:
  void update(const std::uint8_t* data, std::size_t size) {
    constexpr std::uint32_t kMod = 65521;
    // 5552 is the largest run for which the sums cannot overflow 32 bits before the modulo.
    constexpr std::size_t kRun = 5552;
    while (size > 0) {
      const std::size_t n = std::min(size, kRun);
      for (std::size_t i = 0; i < n; ++i) {
        a_ += data[i];
        b_ += a_;
      }
      a_ %= kMod;
      b_ %= kMod;
      data += n;
      size -= n;
    }
  }
  std::uint32_t value() const { return (b_ << 16) | a_; }

 private:
  std::uint32_t a_ = 1;
  std::uint32_t b_ = 0;
};

void putBe32(std::vector<std::uint8_t>* out, std::uint32_t v) {
  out->push_back(static_cast<std::uint8_t>(v >> 24));
  out->push_back(static_cast<std::uint8_t>(v >> 16));
  out->push_back(static_cast<std::uint8_t>(v >> 8));
  out->push_back(static_cast<std::uint8_t>(v));
}

void putLe16(std::vector<std::uint8_t>* out, std::uint32_t v) {
  out->push_back(static_cast<std::uint8_t>(v));
  out->push_back(static_cast<std::uint8_t>(v >> 8));
}

// Appends one chunk: length, type, data, and the CRC over type and data.
void appendChunk(std::vector<std::uint8_t>* out, const char type[4], const std::uint8_t* data,
                 std::size_t size) {
  putBe32(out, static_cast<std::uint32_t>(size));
  const std::size_t type_pos = out->size();
  out->insert(out->end(), type, type + 4);
  out->insert(out->end(), data, data + size);
  putBe32(out, updateCrc(0, out->data() + type_pos, 4 + size));
}

// The zlib stream of the filtered scanlines, as stored (uncompressed) deflate blocks. Every row
// starts with filter type 0 (none), so the decoder copies the bytes unchanged.
std::vector<std::uint8_t> zlibStream(const RgbImage& image) {
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(image.width);
  std::vector<std::uint8_t> raw;
  raw.reserve((row_bytes + 1) * static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    raw.push_back(0);
    const auto row = image.rgb.begin() + static_cast<std::ptrdiff_t>(row_bytes * y);
    raw.insert(raw.end(), row, row + static_cast<std::ptrdiff_t>(row_bytes));
  }

  std::vector<std::uint8_t> z;
  const std::size_t blocks = (raw.size() + kMaxStoredBlock - 1) / kMaxStoredBlock;
  z.reserve(raw.size() + 5 * blocks + 6);
  // CMF 0x78: deflate with a 32 KiB window; FLG 0x01: no dictionary, "fastest" level, and the
  // check bits that make 0x7801 a multiple of 31.
  z.push_back(0x78);
  z.push_back(0x01);
  for (std::size_t pos = 0; pos < raw.size(); pos += kMaxStoredBlock) {
    const std::size_t len = std::min(kMaxStoredBlock, raw.size() - pos);
    const bool last = pos + len == raw.size();
    // Block header: BFINAL in bit 0, BTYPE 00 (stored) in bits 1-2; a stored block then skips to
    // the next byte boundary, so the header fills a whole byte.
    z.push_back(last ? 0x01 : 0x00);
    putLe16(&z, static_cast<std::uint32_t>(len));
    putLe16(&z, static_cast<std::uint32_t>(~len & 0xFFFFU));
    z.insert(z.end(), raw.begin() + static_cast<std::ptrdiff_t>(pos),
             raw.begin() + static_cast<std::ptrdiff_t>(pos + len));
  }
  Adler32 adler;
  adler.update(raw.data(), raw.size());
  putBe32(&z, adler.value());
  return z;
}

void checkImage(const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0) {
    throw ConfigError("png: image size " + std::to_string(image.width) + " x " +
                      std::to_string(image.height) + " must be positive");
  }
  const std::size_t expected =
      3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (image.rgb.size() != expected) {
    throw ConfigError("png: pixel buffer holds " + std::to_string(image.rgb.size()) +
                      " bytes, expected 3 * " + std::to_string(image.width) + " * " +
                      std::to_string(image.height) + " = " + std::to_string(expected));
  }
}

}  // namespace

void RgbImage::set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  if (x < 0 || y < 0 || x >= width || y >= height) {
    throw ConfigError("png: pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                      ") is outside the " + std::to_string(width) + " x " + std::to_string(height) +
                      " image");
  }
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(x));
  if (i + 2 >= rgb.size()) {
    throw ConfigError("png: pixel buffer holds " + std::to_string(rgb.size()) +
                      " bytes, too few for a " + std::to_string(width) + " x " +
                      std::to_string(height) + " image");
  }
  rgb[i] = r;
  rgb[i + 1] = g;
  rgb[i + 2] = b;
}

void writePng(const std::string& path, const RgbImage& image) {
  checkImage(image);

  std::vector<std::uint8_t> file = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<std::uint8_t> ihdr;
  putBe32(&ihdr, static_cast<std::uint32_t>(image.width));
  putBe32(&ihdr, static_cast<std::uint32_t>(image.height));
  ihdr.push_back(8);  // Bit depth.
  ihdr.push_back(2);  // Colour type 2: RGB triples.
  ihdr.push_back(0);  // Compression method 0: deflate.
  ihdr.push_back(0);  // Filter method 0: adaptive, one filter byte per row.
  ihdr.push_back(0);  // No interlace.
  appendChunk(&file, "IHDR", ihdr.data(), ihdr.size());

  const std::vector<std::uint8_t> z = zlibStream(image);
  for (std::size_t pos = 0; pos < z.size(); pos += kMaxIdatChunk) {
    appendChunk(&file, "IDAT", z.data() + pos, std::min(kMaxIdatChunk, z.size() - pos));
  }
  appendChunk(&file, "IEND", nullptr, 0);

  // Written under a temporary name and renamed at the end: a crash or a full disk never leaves a
  // truncated PNG under the final name.
  writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(file.data()), file.size()));
}

}  // namespace gg::io
