#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace bumpview::renderer {

/// How `emboss` turns the two height samples into colour (spec/techniques.md, "emboss").
enum class EmbossVariant : std::uint8_t {
    Modulate3,       ///< "modulate3": colour × (1 − darkening) in a third combiner unit.
    Modulate2Blend,  ///< "modulate2-blend": the same product done by blending instead of a unit.
    Add,             ///< "add": colour + brightening (Castle demo's "hack" columns).
};

/// How `steep-shadow` decides whether the light reaches the point the view march found
/// (spec/techniques.md, "steep-shadow").
enum class ShadowMethod : std::uint8_t {
    Horizon,  ///< "horizon": the height field's precomputed horizon in 8 directions, two fetches per light.
    March,    ///< "march": McGuire & McGuire's march of 8-24 height fetches towards each light.
};

/// The exact --shadow spelling, e.g. "horizon".
std::string_view shadowMethodName(ShadowMethod method);
/// Parses a --shadow spelling; nullopt when unknown.
std::optional<ShadowMethod> shadowMethodFromName(std::string_view name);

/// The exact --emboss-variant spelling, e.g. "modulate2-blend".
std::string_view embossVariantName(EmbossVariant variant);
/// Parses an --emboss-variant spelling; nullopt when unknown.
std::optional<EmbossVariant> embossVariantFromName(std::string_view name);

/// Settings of individual techniques that are not per shape (per run).
struct TechniqueOptions {
    EmbossVariant embossVariant = EmbossVariant::Modulate3;
    /// Length of the emboss shift in texels of the height texture (Castle demo's EmbossScale).
    float embossShiftTexels = 1.5f;
    /// Multiplies every layer count of the layered height marches (steep, steep-shadow,
    /// relief: view and shadow layers; spec/techniques.md "Layer scale"), for the trade-off
    /// bench's step sweep. 1 = the documented counts; results stay clamped to [1, 64].
    float layerScale = 1.0f;
    ShadowMethod shadowMethod = ShadowMethod::Horizon;
};

}  // namespace bumpview::renderer
