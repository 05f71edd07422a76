#include "imaging/image_io.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "core/diagnostics.h"
#include "imaging/oiio_api.h"

namespace bumpview::imaging {
namespace {

void fail(core::DiagnosticSink& sink, core::SourceLoc where, std::string_view name, const std::string& reason) {
    sink.error(where, "cannot read image '" + std::string{name} + "': " + reason);
}

// The formats bumpview reads, recognised by their first bytes (spec/imaging.md, "Formats").
// Naming the reader keeps OpenImageIO from trying each of its ~30 readers (DICOM, FFmpeg,
// RAW, ...) on bytes that are no image: that is attack surface, and slow (a text file took
// seconds while the DICOM reader loaded its dictionary). Targa has no signature and goes by
// the file name's extension.
constexpr std::size_t kHeaderBytes = 32;  // the signatures, and the sizes claimedSize() reads
constexpr std::string_view kFormatList = "PNG, JPEG, GIF, BMP, TIFF, PNM, HDR, OpenEXR, DDS, WebP or Targa";

std::optional<std::string_view> readerFor(std::span<const std::byte> head, std::string_view name) {
    const auto startsWith = [&](std::string_view magic, std::size_t offset = 0) {
        return head.size() >= offset + magic.size() && std::memcmp(head.data() + offset, magic.data(), magic.size()) == 0;
    };
    if (startsWith("\x89PNG\r\n\x1a\n")) return "png";
    if (startsWith("\xff\xd8\xff")) return "jpeg";
    if (startsWith("GIF87a") || startsWith("GIF89a")) return "gif";
    if (startsWith("BM")) return "bmp";
    if (startsWith(std::string_view{"II*\0", 4}) || startsWith(std::string_view{"MM\0*", 4})) return "tiff";
    if (head.size() >= 3 && startsWith("P") && std::to_integer<char>(head[1]) >= '1' && std::to_integer<char>(head[1]) <= '6' &&
        std::strchr(" \t\r\n", std::to_integer<char>(head[2])) != nullptr)
        return "pnm";
    if (startsWith("#?RADIANCE") || startsWith("#?RGBE")) return "hdr";
    if (startsWith("\x76\x2f\x31\x01")) return "openexr";
    if (startsWith("DDS ")) return "dds";
    if (startsWith("RIFF") && startsWith("WEBP", 8)) return "webp";
    std::string extension{std::filesystem::path{name}.extension().string()};
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c); });
    if (extension == ".tga" || extension == ".tpic") return "targa";
    return std::nullopt;
}

// The size a header claims, for the readers that allocate it inside open(), before
// OpenImageIO reports the spec that readOpened() checks (spec/imaging.md, "Limits").
struct ClaimedSize {
    std::int64_t width;
    std::int64_t height;
    int channels;
};

std::optional<ClaimedSize> claimedSize(std::string_view format, std::span<const std::byte> head) {
    const auto le = [&](std::size_t at, std::size_t bytes) {
        std::uint32_t value = 0;
        for (std::size_t i = 0; i < bytes; ++i) value |= std::to_integer<std::uint32_t>(head[at + i]) << (8 * i);
        return value;
    };
    // GIF: the logical screen (bytes 6-9), which the reader allocates as RGBA. The fuzzer's
    // 19-byte GIF claiming 26122x17993 took 2 GB.
    if (format == "gif" && head.size() >= 10) return ClaimedSize{le(6, 2), le(8, 2), 4};
    // BMP: the reader decodes a run-length-encoded image whole in open(). The fuzzer's 59-byte
    // RLE BMP claiming 167772172x9 took 1.6 GB. After the 14-byte file header comes the info
    // header: its size, then width and height as 16-bit (OS/2, size 12) or signed 32-bit
    // (negative height: top-down rows) values, then planes and bits per pixel.
    if (format == "bmp" && head.size() >= 30) {
        if (le(14, 4) == 12) return ClaimedSize{le(18, 2), le(20, 2), le(24, 2) == 32 ? 4 : 3};
        const auto width = static_cast<std::int32_t>(le(18, 4));
        const auto height = static_cast<std::int32_t>(le(22, 4));
        return ClaimedSize{std::abs(std::int64_t{width}), std::abs(std::int64_t{height}), le(28, 2) == 32 ? 4 : 3};
    }
    return std::nullopt;
}

// Reads with the one reader, in the OpenImageIO module: from the file `name`, or from `memory`
// when it is not empty. A claimed size is checked before the reader sees the header.
std::optional<Image> readWith(std::string_view format, std::span<const std::byte> head, const std::string& name,
                              std::span<const std::byte> memory, core::DiagnosticSink& sink, core::SourceLoc where,
                              const ImageLimits& limits) {
    const oiio::Limits moduleLimits{limits.maxWidth, limits.maxHeight, limits.maxBytes};
    if (const std::optional<ClaimedSize> claimed = claimedSize(format, head)) {
        const std::string violation = oiio::limitViolation(claimed->width, claimed->height, claimed->channels, moduleLimits);
        if (!violation.empty()) {
            fail(sink, where, name, violation);
            return std::nullopt;
        }
    }
    std::string unavailable;
    const oiio::Api* module = oiio::api(&unavailable);
    if (module == nullptr) {
        fail(sink, where, name, unavailable);
        return std::nullopt;
    }
    std::optional<Image> image;
    const oiio::PixelSink pixels{&image, [](void* context, int width, int height, int channels, bool linear) {
                                     auto& slot = *static_cast<std::optional<Image>*>(context);
                                     slot.emplace(width, height, channels,
                                                  linear ? ColorEncoding::Linear : ColorEncoding::Srgb);
                                     return slot->pixels().data();
                                 }};
    const std::string reason = module->read(std::string{format}.c_str(), name, memory, moduleLimits, pixels);
    if (!reason.empty()) {
        fail(sink, where, name, reason);
        return std::nullopt;
    }
    return image;
}

}  // namespace

std::optional<Image> loadImage(const std::filesystem::path& path, core::DiagnosticSink& sink, core::SourceLoc where,
                               const ImageLimits& limits) {
    const std::string name = path.string();
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (!std::filesystem::exists(status)) {
        fail(sink, where, name, "file does not exist");
        return std::nullopt;
    }
    if (std::filesystem::is_directory(status)) {
        fail(sink, where, name, "is a directory");
        return std::nullopt;
    }
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (!error && size == 0) {
        fail(sink, where, name, "file is empty");
        return std::nullopt;
    }
    std::array<std::byte, kHeaderBytes> head{};
    std::ifstream file{path, std::ios::binary};
    file.read(reinterpret_cast<char*>(head.data()), head.size());
    const std::optional<std::string_view> format =
        readerFor(std::span{head.data(), static_cast<std::size_t>(file.gcount())}, name);
    if (!format) {
        fail(sink, where, name, "not a readable image file (not a " + std::string{kFormatList} + " file)");
        return std::nullopt;
    }
    return readWith(*format, std::span{head.data(), static_cast<std::size_t>(file.gcount())}, name, {}, sink, where,
                    limits);
}

std::optional<Image> decodeImage(std::span<const std::byte> bytes, std::string_view displayName,
                                 core::DiagnosticSink& sink, core::SourceLoc where, const ImageLimits& limits) {
    if (bytes.empty()) {
        fail(sink, where, displayName, "file is empty");
        return std::nullopt;
    }
    const std::optional<std::string_view> format =
        readerFor(bytes.first(std::min(bytes.size(), kHeaderBytes)), displayName);
    if (!format) {
        fail(sink, where, displayName, "not a readable image file (not a " + std::string{kFormatList} + " file)");
        return std::nullopt;
    }
    return readWith(*format, bytes.first(std::min(bytes.size(), kHeaderBytes)), std::string{displayName}, bytes, sink,
                    where, limits);
}

bool savePng(const Image& image, const std::filesystem::path& path, core::DiagnosticSink& sink,
             core::SourceLoc where) {
    const std::string name = path.string();
    if (image.empty()) {
        sink.error(where, "cannot write image '" + name + "': image is empty");
        return false;
    }
    std::string unavailable;
    const oiio::Api* module = oiio::api(&unavailable);
    if (module == nullptr) {
        sink.error(where, "cannot write image '" + name + "': " + unavailable);
        return false;
    }
    std::vector<unsigned char> bytes(image.pixels().size());
    std::transform(image.pixels().begin(), image.pixels().end(), bytes.begin(), quantize8);
    const std::string reason = module->writePng(name, image.width(), image.height(), image.channels(), bytes.data());
    if (!reason.empty()) {
        sink.error(where, "cannot write image '" + name + "': " + reason);
        return false;
    }
    return true;
}

}  // namespace bumpview::imaging
