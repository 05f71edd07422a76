#pragma once

namespace bumpview::imaging {
enum class ColorEncoding;
class Image;
struct ImageLimits;
struct NormalMapOptions;
struct HeightMapOptions;
struct CompareOptions;
struct CompareResult;
struct ContactSheetOptions;
struct TextPanelOptions;
}  // namespace bumpview::imaging
