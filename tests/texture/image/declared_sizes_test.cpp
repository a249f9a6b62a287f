// The walk over an image's declared record sizes that runs before OpenEXR, libpng or OpenImageIO's JPEG
// reader sees the file: real files pass, a size beyond the end of the file (or of its JPEG segment) is
// named with both figures, an EXR cut inside its header or whose attribute content disagrees with its
// size is reported, and other files are left to their own readers.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"
#include "texture/image/declared_sizes.h"

namespace tt {
namespace {

std::string scratch(const std::string& name, const std::string& bytes) {
  const std::string path = test::scratch_dir() + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string u32(uint32_t v) {
  return std::string{char(v & 0xff), char(v >> 8 & 0xff), char(v >> 16 & 0xff), char(v >> 24)};
}

std::string attribute(const std::string& name, const std::string& type, const std::string& value, uint32_t declared) {
  return name + '\0' + type + '\0' + u32(declared) + value;
}

const std::string kMagicAndVersion = std::string("\x76\x2f\x31\x01", 4) + u32(2);

// A 4 x 2 RGB image written by OpenImageIO, so its header is whatever a real writer produces.
std::string written(const std::string& name, OIIO::TypeDesc format) {
  const std::string path = test::scratch_dir() + "/" + name;
  OIIO::ImageSpec spec(4, 2, 3, format);
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out && out->open(path, spec));
  const std::vector<float> texels(4 * 2 * 3, 0.5f);
  EXPECT_TRUE(out && out->write_image(OIIO::TypeDesc::FLOAT, texels.data()));
  if (out) out->close();
  return path;
}

TEST(DeclaredSizes, AFileOpenImageIOWroteHasNoProblem) {
  EXPECT_FALSE(declared_size_problem(written("header-ok.exr", OIIO::TypeDesc::HALF)).has_value());
}

TEST(DeclaredSizes, AnAttributeLargerThanTheRestOfTheFileIsNamed) {
  // The value holds 4 bytes, then the header's end (1) and 3 more: 8 bytes remain after the size field.
  const std::string bytes = kMagicAndVersion + attribute("junk", "mystery", "abcd", 1162412032) + '\0' + "xyz";
  const auto problem = declared_size_problem(scratch("big-attribute.exr", bytes));
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(*problem,
            "OpenEXR header attribute 'junk' (mystery) declares 1162412032 bytes, but only 8 remain in the file");
}

TEST(DeclaredSizes, ANegativeSizeIsRefusedToo) {
  const std::string bytes = kMagicAndVersion + attribute("junk", "mystery", "abcd", 0xffffffffu) + '\0';
  EXPECT_TRUE(declared_size_problem(scratch("negative-attribute.exr", bytes)).has_value());
}

TEST(DeclaredSizes, SizesThatFitPassAndAHeaderCutShortIsReported) {
  const std::string whole =
      kMagicAndVersion + attribute("a", "int", "1234", 4) + attribute("b", "int", "5678", 4) + '\0';
  EXPECT_FALSE(declared_size_problem(scratch("fits.exr", whole)).has_value());
  const std::string cut = whole.substr(0, kMagicAndVersion.size() + 5);  // inside attribute a's type name
  ASSERT_TRUE(declared_size_problem(scratch("cut.exr", cut)).has_value());
  EXPECT_NE(declared_size_problem(scratch("cut.exr", cut))->find("'a'"), std::string::npos);
}

TEST(DeclaredSizes, AKnownTypeWhoseContentDisagreesWithItsSizeIsAProblem) {
  // An int is 4 bytes whatever the size field says; OpenEXR would read 4 and take the next 4 as a name.
  const std::string wrong_int = kMagicAndVersion + attribute("a", "int", "12345678", 8) + '\0';
  ASSERT_TRUE(declared_size_problem(scratch("int8.exr", wrong_int)).has_value());
  EXPECT_EQ(*declared_size_problem(scratch("int8.exr", wrong_int)),
            "OpenEXR header attribute 'a' (int) declares 8 bytes, but a int holds 4");
  // A channel list is read up to its empty name: one channel "R" is 2 + 16 bytes and the end 1 more.
  const std::string channel = std::string("R\0", 2) + std::string(16, '\1');
  const std::string good = kMagicAndVersion + attribute("channels", "chlist", channel + '\0', 19) + '\0';
  EXPECT_FALSE(declared_size_problem(scratch("chlist-ok.exr", good)).has_value());
  const std::string padded = kMagicAndVersion + attribute("channels", "chlist", channel + '\0' + "pad", 22) + '\0';
  ASSERT_TRUE(declared_size_problem(scratch("chlist-padded.exr", padded)).has_value());
  EXPECT_NE(declared_size_problem(scratch("chlist-padded.exr", padded))->find("ends at byte 19"), std::string::npos);
  // A preview of 1000 x 1000 texels in 12 bytes: OpenEXR would allocate the 4 MB it describes.
  const std::string preview = kMagicAndVersion + attribute("p", "preview", u32(1000) + u32(1000) + "abcd", 12) + '\0';
  EXPECT_TRUE(declared_size_problem(scratch("preview.exr", preview)).has_value());
}

TEST(DeclaredSizes, MultiPartHeadersAreEachWalked) {
  const std::string multi = std::string("\x76\x2f\x31\x01", 4) + u32(2 | 1u << 12);
  const std::string ok =
      multi + attribute("a", "int", "1234", 4) + '\0' + attribute("b", "int", "5678", 4) + '\0' + '\0';
  EXPECT_FALSE(declared_size_problem(scratch("multi-ok.exr", ok)).has_value());
  // The second part's attribute lies; the first part alone would pass.
  const std::string bad =
      multi + attribute("a", "int", "1234", 4) + '\0' + attribute("b", "int", "5678", 4000) + '\0' + '\0';
  ASSERT_TRUE(declared_size_problem(scratch("multi-bad.exr", bad)).has_value());
  EXPECT_NE(declared_size_problem(scratch("multi-bad.exr", bad))->find("'b'"), std::string::npos);
}

std::string be32(uint32_t v) {
  return std::string{char(v >> 24), char(v >> 16 & 0xff), char(v >> 8 & 0xff), char(v & 0xff)};
}

TEST(DeclaredSizes, APngWhoseChunkClaimsMoreThanTheFileIsNamed) {
  EXPECT_FALSE(declared_size_problem(written("sizes-ok.png", OIIO::TypeDesc::UINT8)).has_value());
  // Signature, then a tEXt chunk claiming 2130706525 bytes with 6 bytes of data and a CRC after it:
  // 10 bytes remain after the type, 4 of them the CRC.
  const std::string lying = std::string("\x89PNG\r\n\x1a\n", 8) + be32(2130706525) + "tEXt" + "abcdef" + "crc!";
  ASSERT_TRUE(declared_size_problem(scratch("lying.png", lying)).has_value());
  EXPECT_EQ(*declared_size_problem(scratch("lying.png", lying)),
            "PNG chunk tEXt declares 2130706525 bytes, but only 6 remain in the file");
}

std::string be16(uint16_t v) { return std::string{char(v >> 8), char(v & 0xff)}; }

// SOI, then one APP13 segment holding `data` (its length field counts itself).
std::string jpeg_with_app13(const std::string& data) {
  return std::string("\xff\xd8", 2) + std::string("\xff\xed", 2) + be16(uint16_t(data.size() + 2)) + data +
         std::string("\xff\xd9", 2);
}

// "Photoshop 3.0", then an 8BIM resource 0x0404 (IPTC-NAA) with an empty name and `declared` as its size,
// then `block`.
std::string iptc_resource(uint16_t declared, const std::string& block) {
  std::string r("Photoshop 3.0\0", 14);  // appended piece by piece: GCC 12 misreads the chained + (-Warray-bounds)
  for (const std::string& part : {std::string("8BIM"), be16(0x0404), be16(0), be16(0), be16(declared), block})
    r += part;
  return r;
}

TEST(DeclaredSizes, AJpegWithIptcThatOpenImageIOWroteHasNoProblem) {
  const std::string path = test::scratch_dir() + "/iptc-ok.jpg";
  OIIO::ImageSpec spec(4, 2, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("IPTC:Caption", "a caption long enough to be a dataset of its own");
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, spec));
  const std::vector<unsigned char> texels(4 * 2 * 3, 128);
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, texels.data()));
  out->close();
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_NE(bytes.find(std::string("Photoshop 3.0\0"
                                   "8BIM",
                                   18)),
            std::string::npos)
      << "the walk had an IPTC block to read";
  EXPECT_FALSE(declared_size_problem(path).has_value());
}

TEST(DeclaredSizes, AJpegIptcBlockLongerThanItsSegmentIsNamed) {
  // The block declares 102 bytes; the segment holds 16 after the resource header (dataset 2:65, its
  // 5-byte header declaring 97 bytes, then 11).
  const std::string data = iptc_resource(102, std::string("\x1c\x02\x41\x00\x61"
                                                          "OpenImageIO",
                                                          16));
  const auto problem = declared_size_problem(scratch("iptc-long-block.jpg", jpeg_with_app13(data)));
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(*problem, "JPEG APP13 IPTC block declares 102 bytes, but only 16 remain in the segment");
}

TEST(DeclaredSizes, AJpegIptcDatasetLongerThanItsBlockIsNamed) {
  // Dataset 2:120 declares 97 bytes of a block of 16 (5 of header, 11 of value).
  const std::string block = std::string("\x1c\x02\x78\x00\x61", 5) + "OpenImageIO";
  const auto problem =
      declared_size_problem(scratch("iptc-long-dataset.jpg", jpeg_with_app13(iptc_resource(16, block))));
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(*problem, "JPEG APP13 IPTC dataset 2:120 declares 97 bytes, but only 11 remain in its block");
  // The same dataset at its true length passes.
  const std::string fits = std::string("\x1c\x02\x78\x00\x0b", 5) + "OpenImageIO";
  EXPECT_FALSE(
      declared_size_problem(scratch("iptc-ok-dataset.jpg", jpeg_with_app13(iptc_resource(16, fits)))).has_value());
}

TEST(DeclaredSizes, AJpegApp13CutInsideWhatOpenImageIOComparesIsNamed) {
  // Each of these ends where OpenImageIO's reader would go on comparing or reading past the segment.
  for (const std::string& data : {std::string("Photoshop 3"),
                                  std::string("Photoshop 3.0\0"
                                              "8B",
                                              16),
                                  std::string("Photoshop 3.0\0"
                                              "8BIM\x04",
                                              19),
                                  std::string("Photoshop 3.0\0"
                                              "8BIM\x04\x04\0\0\0",
                                              23)}) {
    SCOPED_TRACE(data.size());
    EXPECT_TRUE(declared_size_problem(scratch("iptc-cut.jpg", jpeg_with_app13(data))).has_value());
  }
  // Other APP13 contents and other resources are not OpenImageIO's to decode: no problem.
  EXPECT_FALSE(declared_size_problem(scratch("app13-other.jpg", jpeg_with_app13("Adobe_CM"))).has_value());
  const std::string other_resource =
      std::string("Photoshop 3.0\0", 14) + "8BIM" + be16(0x03ed) + be16(0) + be16(0) + be16(500);
  EXPECT_FALSE(declared_size_problem(scratch("app13-resolution.jpg", jpeg_with_app13(other_resource))).has_value());
}

TEST(DeclaredSizes, OtherFilesAreNotJudged) {
  EXPECT_FALSE(declared_size_problem(scratch("png-as-exr.exr", "\x89PNG\r\n\x1a\n")).has_value());
  EXPECT_FALSE(declared_size_problem(scratch("text.exr", "hello, world")).has_value());
  EXPECT_FALSE(declared_size_problem(test::scratch_dir() + "/does-not-exist.exr").has_value());
}

}  // namespace
}  // namespace tt
