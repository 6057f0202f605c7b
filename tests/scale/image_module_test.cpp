// The image module (image/image_module.h): loaded on demand, once, and the
// comparator's built-in byte -> float table is bit-identical to OpenImageIO's own.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "image/image_io.h"
#include "image/image_module.h"

namespace sc {
namespace {

TEST(ImageModule, NotLoadedUntilAFileIsReadOrWritten) {
  // Quantising, comparing tables and formats need no module.
  Image img(4, 4, 4, 0.25f);
  Image q = quantize_8bit(img);
  EXPECT_EQ(image_format_of("x.PNG"), ImageFormat::png);
  EXPECT_FALSE(image_module_loaded());
  std::string why;
  ASSERT_NE(image_module(why), nullptr) << why;
  EXPECT_TRUE(image_module_loaded());
}

TEST(ImageModule, ByteTableMatchesOpenImageIO) {
  std::string why;
  const ImageModuleApi* api = image_module(why);
  ASSERT_NE(api, nullptr) << why;
  float theirs[256];
  api->byte_to_float_table(theirs);
  EXPECT_EQ(std::memcmp(theirs, quantize_8bit_table(), sizeof(theirs)), 0);
}

TEST(ImageModule, WriteAndReadThroughTheModule) {
  Image img(8, 8, 4, 0.0f);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = static_cast<float>(i % 7) / 6.0f;
  const std::string path = (std::filesystem::temp_directory_path() / "sc_module_test.png").string();
  std::string why;
  ASSERT_TRUE(write_image(path, img, why)) << why;
  Image back;
  ASSERT_TRUE(read_image(path, back, why)) << why;
  Image q = quantize_8bit(img);
  EXPECT_EQ(back.pixels, q.pixels);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sc
