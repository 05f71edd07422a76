// libFuzzer target: the image-loading wrapper (imaging::decodeImage) as normal maps and height
// maps use it: decode, then take the height channel. The limits are far lower than the defaults:
// a 1600x900 seed took a second per execution under ASan, so larger images are refused at the
// header (the same refusal path as the defaults) and the mutations work on small images.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <span>

#include "core/diagnostics.h"
#include "imaging/image_io.h"
#include "imaging/normal_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    bumpview::core::DiagnosticList diagnostics;
    bumpview::imaging::ImageLimits limits;
    limits.maxWidth = 256;
    limits.maxHeight = 256;
    limits.maxBytes = std::uint64_t{1} << 20;
    const std::optional<bumpview::imaging::Image> image = bumpview::imaging::decodeImage(
        std::as_bytes(std::span{data, size}), "fuzz.png", diagnostics, {}, limits);
    // The contract: either an image with pixels and no error, or nothing and an error.
    if (image.has_value() == diagnostics.hasErrors()) std::abort();
    if (!image) return 0;
    if (image->empty() || image->channels() < 1 || image->channels() > 4 ||
        image->pixels().size() != std::size_t(image->width()) * std::size_t(image->height()) * std::size_t(image->channels()))
        std::abort();
    // Height maps are read through the luma of each pixel.
    const bumpview::imaging::Image height = bumpview::imaging::heightChannel(*image);
    if (height.width() != image->width() || height.height() != image->height()) std::abort();
    return 0;
}
