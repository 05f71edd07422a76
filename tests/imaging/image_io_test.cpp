#include "imaging/image_io.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/diagnostics.h"

namespace bumpview::imaging {
namespace {

namespace fs = std::filesystem;

class ImageIoTest : public ::testing::Test {
protected:
    void SetUp() override {
        directory_ = fs::temp_directory_path() /
                     ("bumpview_imaging_" + std::string{::testing::UnitTest::GetInstance()->current_test_info()->name()});
        fs::create_directories(directory_);
        sources_id_ = sources_.add("scene.wrl", "#VRML V2.0 utf8\nImageTexture { url \"x.png\" }\n");
    }
    void TearDown() override { fs::remove_all(directory_); }

    fs::path write(const std::string& name, const std::string& bytes) {
        const fs::path path = directory_ / name;
        std::ofstream{path, std::ios::binary} << bytes;
        return path;
    }
    // The ImageTexture node: line 2, column 1.
    core::SourceLoc where() const { return {sources_id_, 16}; }
    std::string only(const core::DiagnosticList& list) const {
        EXPECT_EQ(list.all().size(), 1u);
        return list.all().empty() ? std::string{} : core::formatDiagnostic(list.all().front(), sources_);
    }

    fs::path directory_;
    core::SourceManager sources_;
    std::uint32_t sources_id_ = 0;
};

std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t crc = 0xffffffffu;
    for (unsigned char byte : bytes) {
        crc ^= byte;
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

std::string bigEndian(std::uint32_t value) {
    return {static_cast<char>(value >> 24), static_cast<char>(value >> 16), static_cast<char>(value >> 8),
            static_cast<char>(value)};
}

std::string pngChunk(const std::string& type, const std::string& data) {
    return bigEndian(static_cast<std::uint32_t>(data.size())) + type + data + bigEndian(crc32(type + data));
}

// A well-formed PNG (valid chunks and CRCs) whose IHDR claims width x height RGBA8, and whose
// IDAT holds an empty zlib stream: the header is readable, the pixels are not there.
std::string pngHeader(std::uint32_t width, std::uint32_t height) {
    return std::string{"\x89PNG\r\n\x1a\n", 8} +
           pngChunk("IHDR", bigEndian(width) + bigEndian(height) + std::string{"\x08\x06\x00\x00\x00", 5}) +
           pngChunk("IDAT", std::string{"\x78\x9c\x03\x00\x00\x00\x00\x01", 8}) + pngChunk("IEND", "");
}

TEST_F(ImageIoTest, SaveThenLoadKeepsEightBitValues) {
    Image image{5, 3, 4};
    for (std::size_t i = 0; i < image.pixels().size(); ++i) image.pixels()[i] = static_cast<float>(i % 256) / 255.0f;
    core::DiagnosticList list;
    const fs::path path = directory_ / "round.png";
    ASSERT_TRUE(savePng(image, path, list));
    const std::optional<Image> loaded = loadImage(path, list, where());
    ASSERT_TRUE(loaded) << only(list);
    EXPECT_TRUE(list.all().empty());
    ASSERT_EQ(loaded->width(), 5);
    ASSERT_EQ(loaded->height(), 3);
    ASSERT_EQ(loaded->channels(), 4);
    for (std::size_t i = 0; i < image.pixels().size(); ++i)
        EXPECT_EQ(quantize8(loaded->pixels()[i]), quantize8(image.pixels()[i])) << i;
    EXPECT_EQ(loaded->encoding(), ColorEncoding::Srgb);
}

TEST_F(ImageIoTest, RowZeroIsTheTopOfTheFile) {
    Image image{1, 2, 1};
    image.at(0, 0, 0) = 1.0f;
    core::DiagnosticList list;
    const fs::path path = directory_ / "top.png";
    ASSERT_TRUE(savePng(image, path, list));
    std::ifstream in{path, std::ios::binary};
    const std::string bytes{std::istreambuf_iterator<char>{in}, {}};
    const std::optional<Image> decoded =
        decodeImage(std::as_bytes(std::span{bytes.data(), bytes.size()}), "top.png", list, where());
    ASSERT_TRUE(decoded) << only(list);
    EXPECT_EQ(decoded->at(0, 0, 0), 1.0f);
    EXPECT_EQ(decoded->at(0, 1, 0), 0.0f);
}

TEST_F(ImageIoTest, RefusesAbsurdDimensionsBeforeAllocating) {
    const fs::path path = write("huge.png", pngHeader(100000, 100000));
    core::DiagnosticList list;
    EXPECT_FALSE(loadImage(path, list, where()));
    EXPECT_EQ(only(list), "scene.wrl:2:1: error: cannot read image '" + path.string() +
                              "': image is 100000x100000, larger than the limit 16384x16384");
}

TEST_F(ImageIoTest, RefusesImagesOverTheByteLimit) {
    const fs::path path = write("big.png", pngHeader(16000, 16000));
    core::DiagnosticList list;
    EXPECT_FALSE(loadImage(path, list, where()));
    EXPECT_EQ(only(list), "scene.wrl:2:1: error: cannot read image '" + path.string() +
                              "': image needs 4096000000 bytes, more than the limit 1073741824");
}

// OpenImageIO's GIF reader allocates the logical screen when it opens the file, so its size
// is checked from the header first (a fuzzed 19-byte GIF took 2 GB).
TEST_F(ImageIoTest, GifLogicalScreenIsCheckedBeforeTheReaderOpens) {
    const std::string header = std::string{"GIF89a"} + std::string{"\x80\x3e\x80\x3e\x00\x00\x00", 7};  // 16000x16000
    const fs::path path = write("screen.gif", header);
    core::DiagnosticList list;
    EXPECT_FALSE(loadImage(path, list, where()));
    EXPECT_EQ(only(list), "scene.wrl:2:1: error: cannot read image '" + path.string() +
                              "': image needs 4096000000 bytes, more than the limit 1073741824");
}

// OpenImageIO's BMP reader decodes a run-length-encoded image whole when it opens the file, so
// the info header's size is checked first (a fuzzed 59-byte RLE BMP took 1.6 GB). Both header
// forms, and a negative (top-down) height.
TEST_F(ImageIoTest, BmpSizeIsCheckedBeforeTheReaderOpens) {
    const auto le = [](std::uint32_t value, int bytes) {
        std::string out;
        for (int i = 0; i < bytes; ++i) out += static_cast<char>((value >> (8 * i)) & 0xff);
        return out;
    };
    const std::string fileHeader = "BM" + le(1000, 4) + le(0, 4) + le(54, 4);
    const std::string info = fileHeader + le(40, 4) + le(12000, 4) + le(static_cast<std::uint32_t>(-12000), 4) +
                             le(1, 2) + le(32, 2) + le(1, 4) + std::string(20, '\0');
    const std::string core = fileHeader + le(12, 4) + le(20000, 2) + le(3, 2) + le(1, 2) + le(24, 2);
    core::DiagnosticList list;
    const fs::path infoPath = write("info.bmp", info);
    EXPECT_FALSE(loadImage(infoPath, list, where()));
    EXPECT_EQ(only(list), "scene.wrl:2:1: error: cannot read image '" + infoPath.string() +
                              "': image needs 2304000000 bytes, more than the limit 1073741824");
    list.clear();
    const fs::path corePath = write("core.bmp", core);
    EXPECT_FALSE(loadImage(corePath, list, where()));
    EXPECT_EQ(only(list), "scene.wrl:2:1: error: cannot read image '" + corePath.string() +
                              "': image is 20000x3, larger than the limit 16384x16384");
}

// A BMP whose pixel data starts at offset 0xfffffffe (-2): OpenImageIO's memory reader copied
// from before the buffer (found by image_fuzzer; the sanitizer build reports the overflow). Read
// from memory it is a corrupt image, with one error.
TEST_F(ImageIoTest, BmpPixelOffsetBeforeTheStartIsACorruptImage) {
    std::ifstream in{std::string{BUMPVIEW_SOURCE_DIR} + "/tests/fuzz/seeds/image_fuzzer/bmp_negative_offset.bmp",
                     std::ios::binary};
    const std::string bytes{std::istreambuf_iterator<char>{in}, std::istreambuf_iterator<char>{}};
    ASSERT_EQ(bytes.substr(0, 2), "BM");
    core::DiagnosticList list;
    EXPECT_FALSE(decodeImage(std::as_bytes(std::span{bytes.data(), bytes.size()}), "offset.bmp", list, where()));
    EXPECT_NE(only(list).find("error: cannot read image 'offset.bmp': "), std::string::npos) << only(list);
}

TEST_F(ImageIoTest, LimitsAreConfigurable) {
    Image image{8, 8, 1};
    core::DiagnosticList list;
    const fs::path path = directory_ / "small.png";
    ASSERT_TRUE(savePng(image, path, list));
    EXPECT_FALSE(loadImage(path, list, where(), {4, 4, 1024}));
    EXPECT_EQ(only(list), "scene.wrl:2:1: error: cannot read image '" + path.string() +
                              "': image is 8x8, larger than the limit 4x4");
}

TEST_F(ImageIoTest, MissingFile) {
    core::DiagnosticList list;
    const fs::path path = directory_ / "missing.png";
    EXPECT_FALSE(loadImage(path, list, where()));
    EXPECT_EQ(only(list), "scene.wrl:2:1: error: cannot read image '" + path.string() + "': file does not exist");
}

TEST_F(ImageIoTest, EmptyFile) {
    const fs::path path = write("empty.png", "");
    core::DiagnosticList list;
    EXPECT_FALSE(loadImage(path, list, where()));
    EXPECT_EQ(only(list), "scene.wrl:2:1: error: cannot read image '" + path.string() + "': file is empty");
}

TEST_F(ImageIoTest, Directory) {
    core::DiagnosticList list;
    EXPECT_FALSE(loadImage(directory_, list, where()));
    EXPECT_EQ(only(list), "scene.wrl:2:1: error: cannot read image '" + directory_.string() + "': is a directory");
}

TEST_F(ImageIoTest, TextFileNamedPng) {
    const fs::path path = write("text.png", "#VRML V2.0 utf8\nthis is not an image\n");
    core::DiagnosticList list;
    EXPECT_FALSE(loadImage(path, list, where()));
    EXPECT_EQ(only(list), "scene.wrl:2:1: error: cannot read image '" + path.string() +
                              "': not a readable image file (not a PNG, JPEG, GIF, BMP, TIFF, PNM, HDR, OpenEXR, DDS, "
                              "WebP or Targa file)");
}

// The image fuzzer's seeds: a 12x9 image in each format the signature check names (spec/imaging.md).
TEST_F(ImageIoTest, EveryRecognisedFormatLoadsFromFileAndMemory) {
    const fs::path seeds = fs::path{BUMPVIEW_SOURCE_DIR} / "tests/fuzz/seeds/image_fuzzer";
    for (const char* name : {"grey8.png", "grey16.png", "grey_alpha.png", "rgb_interlaced.png", "rgba.png",
                             "palette_trns.png", "rgb.jpg", "rgb_progressive.jpg", "grey.jpg", "palette.gif", "rgb.bmp",
                             "rgba.tga", "rgb.ppm", "rgb.tif"}) {
        SCOPED_TRACE(name);
        core::DiagnosticList list;
        const std::optional<Image> loaded = loadImage(seeds / name, list, where());
        ASSERT_TRUE(loaded.has_value()) << (list.all().empty() ? "" : core::formatDiagnostic(list.all().front(), sources_));
        EXPECT_EQ(loaded->width(), 12);
        EXPECT_EQ(loaded->height(), 9);
        std::ifstream in{seeds / name, std::ios::binary};
        const std::string bytes{std::istreambuf_iterator<char>{in}, {}};
        const std::optional<Image> decoded =
            decodeImage(std::as_bytes(std::span{bytes.data(), bytes.size()}), name, list, where());
        ASSERT_TRUE(decoded.has_value()) << (list.all().empty() ? "" : core::formatDiagnostic(list.all().front(), sources_));
        EXPECT_EQ(decoded->pixels().size(), loaded->pixels().size());
        EXPECT_TRUE(list.all().empty());
    }
}

// A file whose bytes match no signature is refused without handing it to any reader, whatever its name says.
TEST_F(ImageIoTest, UnrecognisedBytesAreRefusedWhateverTheExtension) {
    for (const char* name : {"text.jpg", "text.exr", "text.dcm", "text"}) {
        const fs::path path = write(name, "P7 is not a PNM image, and GIF88 no GIF\n");
        core::DiagnosticList list;
        EXPECT_FALSE(loadImage(path, list, where()));
        EXPECT_NE(only(list).find("not a readable image file (not a PNG, JPEG"), std::string::npos) << name;
    }
}

TEST_F(ImageIoTest, TruncatedPixelData) {
    Image image{64, 64, 3};
    for (std::size_t i = 0; i < image.pixels().size(); ++i) image.pixels()[i] = static_cast<float>(i % 97) / 97.0f;
    core::DiagnosticList list;
    const fs::path path = directory_ / "full.png";
    ASSERT_TRUE(savePng(image, path, list));
    std::ifstream in{path, std::ios::binary};
    const std::string bytes{std::istreambuf_iterator<char>{in}, {}};
    const fs::path truncated = write("truncated.png", bytes.substr(0, bytes.size() / 2));
    EXPECT_FALSE(loadImage(truncated, list, where()));
    const std::string text = only(list);
    EXPECT_EQ(text.rfind("scene.wrl:2:1: error: cannot read image '" + truncated.string() + "': corrupt image data: ", 0),
              0u)
        << text;
}

TEST_F(ImageIoTest, HeaderOnlyPngIsCorrupt) {
    const fs::path path = write("header_only.png", pngHeader(4, 4));
    core::DiagnosticList list;
    EXPECT_FALSE(loadImage(path, list, where()));
    const std::string text = only(list);
    EXPECT_EQ(text.rfind("scene.wrl:2:1: error: cannot read image '" + path.string() + "': ", 0), 0u) << text;
}

TEST_F(ImageIoTest, DecodeFromMemoryReportsTheDisplayName) {
    const std::string bytes = pngHeader(100000, 100000);
    core::DiagnosticList list;
    EXPECT_FALSE(decodeImage(std::as_bytes(std::span{bytes.data(), bytes.size()}), "inline.png", list, where()));
    EXPECT_EQ(only(list),
              "scene.wrl:2:1: error: cannot read image 'inline.png': image is 100000x100000, larger than the limit "
              "16384x16384");
}

TEST_F(ImageIoTest, DecodeEveryPrefixNeverCrashes) {
    Image image{9, 7, 3};
    for (std::size_t i = 0; i < image.pixels().size(); ++i) image.pixels()[i] = static_cast<float>(i % 11) / 11.0f;
    core::DiagnosticList list;
    const fs::path path = directory_ / "prefix.png";
    ASSERT_TRUE(savePng(image, path, list));
    std::ifstream in{path, std::ios::binary};
    const std::string bytes{std::istreambuf_iterator<char>{in}, {}};
    int decodedCount = 0;
    for (std::size_t length = 0; length <= bytes.size(); ++length) {
        core::DiagnosticList prefixList;
        const std::optional<Image> decoded =
            decodeImage(std::as_bytes(std::span{bytes.data(), length}), "prefix.png", prefixList, where());
        // A prefix either fails with exactly one error or (when only the trailing IEND is cut) decodes fully.
        if (decoded) {
            ++decodedCount;
            EXPECT_EQ(decoded->width(), 9);
            EXPECT_TRUE(prefixList.all().empty());
        } else {
            EXPECT_EQ(prefixList.errorCount(), 1u) << length;
        }
    }
    // At least the whole file decodes.
    EXPECT_GE(decodedCount, 1);
}

TEST_F(ImageIoTest, SaveToMissingDirectoryReportsError) {
    core::DiagnosticList list;
    const fs::path path = directory_ / "no" / "such" / "dir.png";
    EXPECT_FALSE(savePng(Image{2, 2, 3}, path, list, where()));
    const std::string text = only(list);
    EXPECT_EQ(text.rfind("scene.wrl:2:1: error: cannot write image '" + path.string() + "': ", 0), 0u) << text;
}

TEST(ImageIoCorpus, LoadsEveryCorpusPng) {
    const fs::path corpus{BUMPVIEW_CORPUS_DIR};
    if (!fs::exists(corpus)) GTEST_SKIP() << "no corpus at " << corpus;
    int loaded = 0;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator{corpus}) {
        const std::string extension = entry.path().extension().string();
        if (extension != ".png" && extension != ".jpg" && extension != ".gif") continue;
        core::DiagnosticList list;
        EXPECT_TRUE(loadImage(entry.path(), list, {})) << entry.path();
        EXPECT_TRUE(list.all().empty()) << entry.path();
        ++loaded;
    }
    EXPECT_GT(loaded, 0);
}

}  // namespace
}  // namespace bumpview::imaging
