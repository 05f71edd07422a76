#include "imaging/contact_sheet.h"

#include <algorithm>
#include <string>

#include "core/assert.h"
#include "core/diagnostics.h"
#include "imaging/oiio_api.h"

namespace bumpview::imaging {

Image contactSheet(const std::vector<Image>& images, const std::vector<std::string>& labels, int columns,
                   const ContactSheetOptions& options, core::DiagnosticSink* sink) {
    BUMPVIEW_ASSERT(!images.empty() && columns >= 1, "imaging::contactSheet(): no images or no columns");
    int cellWidth = 0;
    int cellHeight = 0;
    for (const Image& image : images) {
        BUMPVIEW_ASSERT(!image.empty(), "imaging::contactSheet(): empty image");
        cellWidth = std::max(cellWidth, image.width());
        cellHeight = std::max(cellHeight, image.height());
    }
    const int count = static_cast<int>(images.size());
    const int usedColumns = std::min(columns, count);
    const int rows = (count + usedColumns - 1) / usedColumns;
    const int strideX = cellWidth + 2 * options.padding;
    const int strideY = cellHeight + options.captionHeight + 2 * options.padding;
    constexpr float kBackground = 0.2f;
    Image sheet{usedColumns * strideX, rows * strideY, 3, ColorEncoding::Srgb};
    std::fill(sheet.pixels().begin(), sheet.pixels().end(), kBackground);
    std::string captionFailure;
    for (int i = 0; i < count; ++i) {
        const Image& image = images[static_cast<std::size_t>(i)];
        const int left = (i % usedColumns) * strideX + options.padding + (cellWidth - image.width()) / 2;
        const int top = (i / usedColumns) * strideY + options.padding + (cellHeight - image.height()) / 2;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const float alpha = image.channels() == 2 || image.channels() == 4
                                        ? std::clamp(image.at(x, y, image.channels() - 1), 0.0f, 1.0f)
                                        : 1.0f;
                for (int c = 0; c < 3; ++c) {
                    // Stored values are shown as they are: a normal map is data, not a colour to re-encode.
                    const float value = image.at(x, y, image.channels() < 3 ? 0 : c);
                    sheet.at(left + x, top + y, c) = value * alpha + kBackground * (1.0f - alpha);
                }
            }
        if (i >= static_cast<int>(labels.size()) || labels[static_cast<std::size_t>(i)].empty() ||
            !captionFailure.empty())
            continue;
        const oiio::Api* module = oiio::api(&captionFailure);
        if (module == nullptr) continue;
        const int column = i % usedColumns;
        const int captionTop = (i / usedColumns) * strideY + options.padding + cellHeight;
        const float white[3] = {1.0f, 1.0f, 1.0f};
        captionFailure = module->drawText({sheet.pixels().data(), sheet.width(), sheet.height(), 3},
                                          column * strideX + strideX / 2, captionTop + options.captionHeight / 2,
                                          labels[static_cast<std::size_t>(i)], options.fontSize, options.font, white,
                                          oiio::Align::Centre, oiio::Align::Centre, column * strideX,
                                          (column + 1) * strideX, captionTop,
                                          captionTop + options.captionHeight + options.padding);
    }
    if (sink && !captionFailure.empty())
        sink->warning({}, "cannot render contact-sheet captions with font '" + options.font + "': " + captionFailure);
    return sheet;
}

}  // namespace bumpview::imaging
