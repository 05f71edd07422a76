// libbumpview_oiio.so: everything bumpview asks of OpenImageIO, behind imaging/oiio_api.h.
// Loaded by imaging/oiio_loader.cpp on first use; exports only bumpview_oiio_api.
#include <algorithm>
#include <exception>
#include <memory>
#include <string>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "imaging/oiio_api.h"

namespace bumpview::imaging::oiio {
namespace {

// OpenImageIO keeps a per-thread error string that grows until it is read;
// reading it here both clears it and gives the reason for the diagnostic.
std::string firstLine(std::string text) {
    const std::size_t end = text.find('\n');
    if (end != std::string::npos) text.resize(end);
    while (!text.empty() && (text.back() == '.' || text.back() == ' ')) text.pop_back();
    if (!text.empty() && text.front() >= 'A' && text.front() <= 'Z' &&
        !(text.size() > 1 && text[1] >= 'A' && text[1] <= 'Z'))
        text.front() = static_cast<char>(text.front() - 'A' + 'a');
    return text.empty() ? std::string{"unknown error"} : text;
}

bool isLinear(const OIIO::ImageSpec& spec) {
    std::string space = spec.get_string_attribute("oiio:ColorSpace");
    std::transform(space.begin(), space.end(), space.begin(),
                   [](unsigned char c) { return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c); });
    if (space.find("linear") != std::string::npos) return true;
    return space.empty() && (spec.format == OIIO::TypeDesc::FLOAT || spec.format == OIIO::TypeDesc::HALF);
}

std::string readOpened(OIIO::ImageInput& input, const Limits& limits, const PixelSink& sink) {
    const OIIO::ImageSpec& spec = input.spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return "image has no pixels (" + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", " +
               std::to_string(spec.nchannels) + " channels)";
    if (spec.depth > 1) return "volume images (depth " + std::to_string(spec.depth) + ") are not supported";
    const int channels = std::min(spec.nchannels, 4);
    if (std::string violation = limitViolation(spec.width, spec.height, channels, limits); !violation.empty())
        return violation;
    float* pixels = sink.allocate(sink.context, spec.width, spec.height, channels, isLinear(spec));
    if (pixels == nullptr) return "out of memory";
    if (!input.read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels)) {
        std::string reason = "corrupt image data: " + firstLine(input.geterror());
        OIIO::geterror();
        return reason;
    }
    return {};
}

// OpenImageIO 2.4's IOMemReader checks an offset with `size + size_t(offset) > buffer size`, which a
// negative offset wraps past: a BMP whose pixel-data offset is 0xfffffffe made it copy from two
// bytes before the buffer (the image fuzzer, ASan). Reads before the start (or from nowhere) give
// nothing, as past the end does.
class BoundedMemReader final : public OIIO::Filesystem::IOMemReader {
public:
    using IOMemReader::IOMemReader;
    size_t pread(void* buf, size_t size, int64_t offset) override {
        return offset < 0 ? 0 : IOMemReader::pread(buf, size, offset);
    }
};

// PNG stores colour unassociated with alpha and OpenImageIO premultiplies it on
// read (and divides on write) unless told otherwise. A normal map with height in
// alpha must come through unchanged, so every read and write keeps alpha separate.
OIIO::ImageSpec unassociatedAlphaConfig() {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    return config;
}

// Opens `name` with exactly the reader of `format`, through `proxy` when given (memory).
std::unique_ptr<OIIO::ImageInput> openWith(const char* format, const std::string& name,
                                           OIIO::Filesystem::IOProxy* proxy, std::string& reason) {
    OIIO::ImageSpec config = unassociatedAlphaConfig();
    std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::create(format, false, &config);
    if (!input) {
        reason = firstLine(OIIO::geterror());
        return nullptr;
    }
    // OpenImageIO 2.4's readers take the proxy from the config's "oiio:ioproxy" in open().
    if (proxy) config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    if (proxy && !input->set_ioproxy(proxy)) {
        reason = "the " + std::string{format} + " reader cannot read from memory";
        return nullptr;
    }
    OIIO::ImageSpec spec;
    if (!input->open(name, spec, config)) {
        reason = firstLine(input->geterror());
        OIIO::geterror();
        return nullptr;
    }
    return input;
}

// OpenImageIO's readers can throw on malformed files (the GIF reader threw std::length_error
// on a fuzzed header): that is a corrupt image too.
std::string read(const char* format, const std::string& name, std::span<const std::byte> memory, const Limits& limits,
                 const PixelSink& sink) {
    try {
        BoundedMemReader reader{memory.data(), memory.size()};
        std::string reason;
        std::unique_ptr<OIIO::ImageInput> input = openWith(format, name, memory.empty() ? nullptr : &reader, reason);
        if (!input) return "not a readable image file (" + reason + ")";
        return readOpened(*input, limits, sink);
    } catch (const std::exception& error) {
        OIIO::geterror();
        return "corrupt image: the " + std::string{format} + " reader failed (" + error.what() + ")";
    }
}

std::string writePng(const std::string& name, int width, int height, int channels, const unsigned char* bytes) {
    std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create("png");
    OIIO::ImageSpec spec{width, height, channels, OIIO::TypeDesc::UINT8};
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!output || !output->open(name, spec) || !output->write_image(OIIO::TypeDesc::UINT8, bytes) || !output->close()) {
        std::string reason = firstLine(output ? output->geterror() : OIIO::geterror());
        OIIO::geterror();
        return reason;
    }
    return {};
}

int textWidth(const std::string& text, int size, const std::string& font) {
    const OIIO::ROI extent = OIIO::ImageBufAlgo::text_size(text, size, font);
    return extent.defined() ? extent.xend : -1;
}

std::string drawText(const Canvas& canvas, int x, int y, const std::string& text, int size, const std::string& font,
                     const float* colour, Align alignX, Align alignY, int clipX0, int clipX1, int clipY0, int clipY1) {
    OIIO::ImageBuf buffer{OIIO::ImageSpec{canvas.width, canvas.height, canvas.channels, OIIO::TypeDesc::FLOAT},
                          canvas.pixels};
    const OIIO::ROI clip{clipX0, clipX1, clipY0, clipY1, 0, 1, 0, canvas.channels};
    const auto textAlignX = alignX == Align::Centre ? OIIO::ImageBufAlgo::TextAlignX::Center
                                                    : OIIO::ImageBufAlgo::TextAlignX::Left;
    const auto textAlignY = alignY == Align::Centre ? OIIO::ImageBufAlgo::TextAlignY::Center
                                                    : OIIO::ImageBufAlgo::TextAlignY::Baseline;
    const OIIO::cspan<float> textColour{colour, static_cast<OIIO::cspan<float>::size_type>(canvas.channels)};
    if (OIIO::ImageBufAlgo::render_text(buffer, x, y, text, size, font, textColour, textAlignX, textAlignY, 0, clip))
        return {};
    std::string reason = buffer.geterror();
    while (!reason.empty() && (reason.back() == '\n' || reason.back() == '.')) reason.pop_back();
    return reason;
}

}  // namespace
}  // namespace bumpview::imaging::oiio

extern "C" __attribute__((visibility("default"))) const bumpview::imaging::oiio::Api bumpview_oiio_api{
    bumpview::imaging::oiio::kApiVersion, &bumpview::imaging::oiio::read, &bumpview::imaging::oiio::writePng,
    &bumpview::imaging::oiio::textWidth, &bumpview::imaging::oiio::drawText};
