// Pictures by extension (app/viewer/image_file.h): .png is PNG, .jpg/.jpeg is
// JPEG (never PNG bytes under a .jpg name, issue 15), anything else refused
// with InputError before anything is written.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "app/viewer/image_file.h"
#include "core/input_error.h"
#include "tests/support/temp_folder.h"

using namespace voussoir;
using namespace voussoir::viewer;

namespace {

std::vector<unsigned char> bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(ImageFile, FormatFollowsTheExtension) {
  EXPECT_EQ(image_format_of("a/b.png"), ImageFormat::Png);
  EXPECT_EQ(image_format_of("B.PNG"), ImageFormat::Png);
  EXPECT_EQ(image_format_of("c.jpg"), ImageFormat::Jpeg);
  EXPECT_EQ(image_format_of("d.JPEG"), ImageFormat::Jpeg);
  for (const std::string bad : {"e.gif", "f", "g.png.txt", "h.tif"}) EXPECT_THROW(image_format_of(bad), InputError) << bad;
}

TEST(ImageFile, WritesPngAndJpegBytesAndNothingForAnUnknownExtension) {
  const std::filesystem::path folder = voussoir::test_support::test_path("images");
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  std::vector<unsigned char> rgba(8 * 4 * 4);
  for (size_t k = 0; k < rgba.size(); ++k) rgba[k] = static_cast<unsigned char>(k * 7);
  write_image((folder / "x.png").string(), 8, 4, rgba);
  write_image((folder / "x.jpg").string(), 8, 4, rgba);
  const auto png = bytes_of((folder / "x.png").string()), jpg = bytes_of((folder / "x.jpg").string());
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(png[0], 0x89);
  EXPECT_EQ(png[1], 'P');
  ASSERT_GE(jpg.size(), 3u);
  EXPECT_EQ(jpg[0], 0xFF);  // JPEG start-of-image marker
  EXPECT_EQ(jpg[1], 0xD8);
  EXPECT_THROW(write_image((folder / "x.bmp").string(), 8, 4, rgba), InputError);
  EXPECT_FALSE(std::filesystem::exists(folder / "x.bmp"));
  std::filesystem::remove_all(folder);
}
