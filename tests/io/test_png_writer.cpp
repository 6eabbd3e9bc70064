#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gg/common/error.h"
#include "gg/io/png_writer.h"

namespace gg::io {
namespace {

namespace fs = std::filesystem;

// A temporary directory removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path_ = fs::temp_directory_path() /
            ("gg_png_writer_" + std::string(info->name()) + "_" + std::to_string(stamp));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::vector<std::uint8_t> readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in),
                                   std::istreambuf_iterator<char>());
}

std::uint32_t be32(const std::vector<std::uint8_t>& b, std::size_t pos) {
  return (std::uint32_t{b.at(pos)} << 24) | (std::uint32_t{b.at(pos + 1)} << 16) |
         (std::uint32_t{b.at(pos + 2)} << 8) | std::uint32_t{b.at(pos + 3)};
}

// Bit-by-bit CRC-32, deliberately independent of the writer's table-driven one.
std::uint32_t referenceCrc(const std::uint8_t* data, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFU;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ ((crc & 1U) != 0 ? 0xEDB88320U : 0U);
  }
  return ~crc;
}

std::uint32_t referenceAdler(const std::vector<std::uint8_t>& data) {
  std::uint64_t a = 1;
  std::uint64_t b = 0;
  for (const std::uint8_t x : data) {
    a = (a + x) % 65521;
    b = (b + a) % 65521;
  }
  return static_cast<std::uint32_t>((b << 16) | a);
}

struct Chunk {
  std::string type;
  std::vector<std::uint8_t> data;
};

struct DecodedPng {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> ihdr;
  std::vector<Chunk> chunks;
  std::vector<std::uint8_t> raw;  // Inflated scanlines, filter bytes included.
  std::size_t stored_blocks = 0;
};

// Parses a PNG written with stored deflate blocks, checking every structural rule on the way.
DecodedPng decode(const std::vector<std::uint8_t>& file) {
  DecodedPng png;
  const std::vector<std::uint8_t> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  EXPECT_GE(file.size(), signature.size());
  EXPECT_TRUE(std::equal(signature.begin(), signature.end(), file.begin()));
  std::size_t pos = signature.size();
  std::vector<std::uint8_t> zlib;
  while (pos < file.size()) {
    EXPECT_LE(pos + 12, file.size());
    if (pos + 12 > file.size()) return png;
    const std::uint32_t length = be32(file, pos);
    EXPECT_LE(pos + 12 + length, file.size());
    if (pos + 12 + length > file.size()) return png;
    Chunk chunk;
    chunk.type.assign(file.begin() + pos + 4, file.begin() + pos + 8);
    chunk.data.assign(file.begin() + pos + 8, file.begin() + pos + 8 + length);
    EXPECT_EQ(be32(file, pos + 8 + length), referenceCrc(file.data() + pos + 4, 4 + length))
        << "CRC of chunk " << chunk.type;
    if (chunk.type == "IDAT") zlib.insert(zlib.end(), chunk.data.begin(), chunk.data.end());
    png.chunks.push_back(chunk);
    pos += 12 + length;
  }
  EXPECT_EQ(pos, file.size());
  EXPECT_GE(png.chunks.size(), 3u);
  if (png.chunks.size() < 3) return png;
  EXPECT_EQ(png.chunks.front().type, "IHDR");
  EXPECT_EQ(png.chunks.back().type, "IEND");
  EXPECT_TRUE(png.chunks.back().data.empty());
  png.ihdr = png.chunks.front().data;
  EXPECT_EQ(png.ihdr.size(), 13u);
  if (png.ihdr.size() != 13) return png;
  png.width = be32(png.ihdr, 0);
  png.height = be32(png.ihdr, 4);

  // zlib: CMF/FLG header, stored deflate blocks, Adler-32 of the inflated data.
  EXPECT_GE(zlib.size(), 2u + 5u + 4u);
  if (zlib.size() < 11) return png;
  EXPECT_EQ(zlib[0] & 0x0F, 8) << "compression method deflate";
  EXPECT_EQ((zlib[0] * 256 + zlib[1]) % 31, 0) << "FCHECK";
  EXPECT_EQ(zlib[1] & 0x20, 0) << "no preset dictionary";
  std::size_t z = 2;
  bool final_block = false;
  while (!final_block) {
    EXPECT_LE(z + 5, zlib.size());
    if (z + 5 > zlib.size()) return png;
    const std::uint8_t header = zlib[z];
    final_block = (header & 1) != 0;
    EXPECT_EQ((header >> 1) & 3, 0) << "BTYPE stored";
    const std::uint32_t len = zlib[z + 1] | (zlib[z + 2] << 8);
    const std::uint32_t nlen = zlib[z + 3] | (zlib[z + 4] << 8);
    EXPECT_EQ(len ^ 0xFFFFU, nlen);
    z += 5;
    EXPECT_LE(z + len, zlib.size());
    if (z + len > zlib.size()) return png;
    png.raw.insert(png.raw.end(), zlib.begin() + z, zlib.begin() + z + len);
    z += len;
    ++png.stored_blocks;
  }
  EXPECT_EQ(z + 4, zlib.size()) << "only the Adler-32 may follow the final block";
  if (z + 4 <= zlib.size()) {
    EXPECT_EQ(be32(zlib, z), referenceAdler(png.raw));
  }
  return png;
}

RgbImage makeImage(int width, int height) {
  RgbImage image;
  image.width = width;
  image.height = height;
  image.rgb.assign(3 * static_cast<std::size_t>(width) * height, 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.set(x, y, static_cast<std::uint8_t>(x * 7 + y), static_cast<std::uint8_t>(y * 13),
                static_cast<std::uint8_t>(x ^ y));
    }
  }
  return image;
}

void expectPixels(const DecodedPng& png, const RgbImage& image) {
  const std::size_t row = 1 + 3 * static_cast<std::size_t>(image.width);
  ASSERT_EQ(png.raw.size(), row * image.height);
  for (int y = 0; y < image.height; ++y) {
    EXPECT_EQ(png.raw[row * y], 0) << "filter byte of row " << y;
    for (std::size_t i = 0; i + 1 < row; ++i) {
      ASSERT_EQ(png.raw[row * y + 1 + i], image.rgb[(row - 1) * y + i]) << "row " << y;
    }
  }
}

TEST(PngWriter, Writes3x2ImageThatDecodesByHand) {
  const TempDir dir;
  RgbImage image;
  image.width = 3;
  image.height = 2;
  image.rgb.assign(18, 0);
  image.set(0, 0, 255, 0, 0);
  image.set(1, 0, 0, 255, 0);
  image.set(2, 0, 0, 0, 255);
  image.set(0, 1, 1, 2, 3);
  image.set(1, 1, 128, 64, 32);
  image.set(2, 1, 255, 255, 255);
  const std::string path = dir.file("small.png");
  writePng(path, image);
  EXPECT_FALSE(fs::exists(path + ".tmp"));

  const DecodedPng png = decode(readAll(path));
  EXPECT_EQ(png.width, 3u);
  EXPECT_EQ(png.height, 2u);
  ASSERT_EQ(png.ihdr.size(), 13u);
  EXPECT_EQ(png.ihdr[8], 8) << "bit depth";
  EXPECT_EQ(png.ihdr[9], 2) << "colour type RGB";
  EXPECT_EQ(png.ihdr[10], 0) << "compression";
  EXPECT_EQ(png.ihdr[11], 0) << "filter method";
  EXPECT_EQ(png.ihdr[12], 0) << "interlace";
  EXPECT_EQ(png.stored_blocks, 1u);
  const std::vector<std::uint8_t> expected = {0, 255, 0, 0, 0,   255, 0,  0,   0,   255,
                                              0, 1,   2, 3, 128, 64,  32, 255, 255, 255};
  EXPECT_EQ(png.raw, expected);
}

// 200 x 150 gives 90150 bytes of scanlines, more than one stored block holds; 1000 x 400 gives
// 1.2 MB, which the writer spreads over more than one IDAT chunk.
TEST(PngWriter, LargeImagesUseSeveralBlocksAndChunks) {
  const TempDir dir;
  {
    const RgbImage image = makeImage(200, 150);
    writePng(dir.file("medium.png"), image);
    const DecodedPng png = decode(readAll(dir.file("medium.png")));
    EXPECT_EQ(png.stored_blocks, 2u);
    expectPixels(png, image);
  }
  {
    const RgbImage image = makeImage(1000, 400);
    writePng(dir.file("large.png"), image);
    const DecodedPng png = decode(readAll(dir.file("large.png")));
    std::size_t idat = 0;
    for (const Chunk& c : png.chunks) idat += c.type == "IDAT" ? 1 : 0;
    EXPECT_GE(idat, 2u);
    EXPECT_EQ(png.stored_blocks, (400u * 3001u + 65534u) / 65535u);
    expectPixels(png, image);
  }
}

TEST(PngWriter, ReplacesExistingFile) {
  const TempDir dir;
  const std::string path = dir.file("replace.png");
  std::ofstream(path) << "old content";
  const RgbImage image = makeImage(4, 4);
  writePng(path, image);
  expectPixels(decode(readAll(path)), image);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(PngWriter, InvalidSizeThrowsConfigError) {
  const TempDir dir;
  const std::string path = dir.file("invalid.png");
  RgbImage image;
  EXPECT_THROW(writePng(path, image), ConfigError);
  image.width = 2;
  image.height = -1;
  EXPECT_THROW(writePng(path, image), ConfigError);
  image.height = 2;
  image.rgb.assign(11, 0);
  EXPECT_THROW(writePng(path, image), ConfigError);
  EXPECT_FALSE(fs::exists(path));
  image.rgb.assign(12, 0);
  EXPECT_THROW(image.set(2, 0, 1, 1, 1), ConfigError);
  EXPECT_THROW(image.set(0, -1, 1, 1, 1), ConfigError);
  EXPECT_NO_THROW(image.set(1, 1, 1, 1, 1));
}

TEST(PngWriter, UnwritablePathThrowsInputErrorAndLeavesNoFile) {
  const TempDir dir;
  const std::string path = (dir.path() / "no_such_dir" / "out.png").string();
  try {
    writePng(path, makeImage(3, 2));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_FALSE(fs::exists(dir.path() / "no_such_dir"));
}

// The final path is a directory: the temporary file is written, the rename fails, and the
// temporary file must be cleaned up.
TEST(PngWriter, FailedRenameRemovesTemporaryFile) {
  const TempDir dir;
  const std::string path = dir.file("is_a_dir.png");
  fs::create_directories(fs::path(path) / "child");
  EXPECT_THROW(writePng(path, makeImage(3, 2)), InputError);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_TRUE(fs::is_directory(path));
}

}  // namespace
}  // namespace gg::io
