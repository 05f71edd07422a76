// Castle Game Engine's Teapot extension node (https://castle-engine.io/x3d_extensions.php):
// the Utah teapot, Newell's 32 bicubic Bezier patches, each cut into a fixed grid.
// Conventions (size, orientation, texture mapping, resolution): spec/geometry.md "Teapot".

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "geometry/build_context.h"

namespace bumpview::geometry::detail {

namespace {

// The public-domain teapot data set: Newell's control points (1975) with Blinn's height and
// Crow's four bottom patches, in Haines' arrangement (SPD; 290 distinct points). Newell's
// axes: Z up, spout toward +X. Row r, column c of a patch is kPatches[patch][4 r + c].
constexpr std::uint16_t kPatches[32][16] = {
    {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15},
    {3, 16, 17, 18, 7, 19, 20, 21, 11, 22, 23, 24, 15, 25, 26, 27},
    {18, 28, 29, 30, 21, 31, 32, 33, 24, 34, 35, 36, 27, 37, 38, 39},
    {30, 40, 41, 0, 33, 42, 43, 4, 36, 44, 45, 8, 39, 46, 47, 12},
    {12, 13, 14, 15, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59},
    {15, 25, 26, 27, 51, 60, 61, 62, 55, 63, 64, 65, 59, 66, 67, 68},
    {27, 37, 38, 39, 62, 69, 70, 71, 65, 72, 73, 74, 68, 75, 76, 77},
    {39, 46, 47, 12, 71, 78, 79, 48, 74, 80, 81, 52, 77, 82, 83, 56},
    {56, 57, 58, 59, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95},
    {59, 66, 67, 68, 87, 96, 97, 98, 91, 99, 100, 101, 95, 102, 103, 104},
    {68, 75, 76, 77, 98, 105, 106, 107, 101, 108, 109, 110, 104, 111, 112, 113},
    {77, 82, 83, 56, 107, 114, 115, 84, 110, 116, 117, 88, 113, 118, 119, 92},
    {120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135},
    {123, 136, 137, 120, 127, 138, 139, 124, 131, 140, 141, 128, 135, 142, 143, 132},
    {132, 133, 134, 135, 144, 145, 146, 147, 148, 149, 150, 151, 68, 152, 153, 154},
    {135, 142, 143, 132, 147, 155, 156, 144, 151, 157, 158, 148, 154, 159, 160, 68},
    {161, 162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176},
    {164, 177, 178, 161, 168, 179, 180, 165, 172, 181, 182, 169, 176, 183, 184, 173},
    {173, 174, 175, 176, 185, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196},
    {176, 183, 184, 173, 188, 197, 198, 185, 192, 199, 200, 189, 196, 201, 202, 193},
    {203, 203, 203, 203, 204, 205, 206, 207, 208, 208, 208, 208, 209, 210, 211, 212},
    {203, 203, 203, 203, 207, 213, 214, 215, 208, 208, 208, 208, 212, 216, 217, 218},
    {203, 203, 203, 203, 215, 219, 220, 221, 208, 208, 208, 208, 218, 222, 223, 224},
    {203, 203, 203, 203, 221, 225, 226, 204, 208, 208, 208, 208, 224, 227, 228, 209},
    {209, 210, 211, 212, 229, 230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240},
    {212, 216, 217, 218, 232, 241, 242, 243, 236, 244, 245, 246, 240, 247, 248, 249},
    {218, 222, 223, 224, 243, 250, 251, 252, 246, 253, 254, 255, 249, 256, 257, 258},
    {224, 227, 228, 209, 252, 259, 260, 229, 255, 261, 262, 233, 258, 263, 264, 237},
    {265, 265, 265, 265, 266, 267, 268, 269, 270, 271, 272, 273, 92, 119, 118, 113},
    {265, 265, 265, 265, 269, 274, 275, 276, 273, 277, 278, 279, 113, 112, 111, 104},
    {265, 265, 265, 265, 276, 280, 281, 282, 279, 283, 284, 285, 104, 103, 102, 95},
    {265, 265, 265, 265, 282, 286, 287, 266, 285, 288, 289, 270, 95, 94, 93, 92},
};
constexpr float kPoints[290][3] = {
    {1.4f, 0.0f, 2.4f}, {1.4f, -0.784f, 2.4f}, {0.784f, -1.4f, 2.4f}, {0.0f, -1.4f, 2.4f},
    {1.3375f, 0.0f, 2.53125f}, {1.3375f, -0.749f, 2.53125f}, {0.749f, -1.3375f, 2.53125f}, {0.0f, -1.3375f, 2.53125f},
    {1.4375f, 0.0f, 2.53125f}, {1.4375f, -0.805f, 2.53125f}, {0.805f, -1.4375f, 2.53125f}, {0.0f, -1.4375f, 2.53125f},
    {1.5f, 0.0f, 2.4f}, {1.5f, -0.84f, 2.4f}, {0.84f, -1.5f, 2.4f}, {0.0f, -1.5f, 2.4f},
    {-0.784f, -1.4f, 2.4f}, {-1.4f, -0.784f, 2.4f}, {-1.4f, 0.0f, 2.4f}, {-0.749f, -1.3375f, 2.53125f},
    {-1.3375f, -0.749f, 2.53125f}, {-1.3375f, 0.0f, 2.53125f}, {-0.805f, -1.4375f, 2.53125f}, {-1.4375f, -0.805f, 2.53125f},
    {-1.4375f, 0.0f, 2.53125f}, {-0.84f, -1.5f, 2.4f}, {-1.5f, -0.84f, 2.4f}, {-1.5f, 0.0f, 2.4f},
    {-1.4f, 0.784f, 2.4f}, {-0.784f, 1.4f, 2.4f}, {0.0f, 1.4f, 2.4f}, {-1.3375f, 0.749f, 2.53125f},
    {-0.749f, 1.3375f, 2.53125f}, {0.0f, 1.3375f, 2.53125f}, {-1.4375f, 0.805f, 2.53125f}, {-0.805f, 1.4375f, 2.53125f},
    {0.0f, 1.4375f, 2.53125f}, {-1.5f, 0.84f, 2.4f}, {-0.84f, 1.5f, 2.4f}, {0.0f, 1.5f, 2.4f},
    {0.784f, 1.4f, 2.4f}, {1.4f, 0.784f, 2.4f}, {0.749f, 1.3375f, 2.53125f}, {1.3375f, 0.749f, 2.53125f},
    {0.805f, 1.4375f, 2.53125f}, {1.4375f, 0.805f, 2.53125f}, {0.84f, 1.5f, 2.4f}, {1.5f, 0.84f, 2.4f},
    {1.75f, 0.0f, 1.875f}, {1.75f, -0.98f, 1.875f}, {0.98f, -1.75f, 1.875f}, {0.0f, -1.75f, 1.875f},
    {2.0f, 0.0f, 1.35f}, {2.0f, -1.12f, 1.35f}, {1.12f, -2.0f, 1.35f}, {0.0f, -2.0f, 1.35f},
    {2.0f, 0.0f, 0.9f}, {2.0f, -1.12f, 0.9f}, {1.12f, -2.0f, 0.9f}, {0.0f, -2.0f, 0.9f},
    {-0.98f, -1.75f, 1.875f}, {-1.75f, -0.98f, 1.875f}, {-1.75f, 0.0f, 1.875f}, {-1.12f, -2.0f, 1.35f},
    {-2.0f, -1.12f, 1.35f}, {-2.0f, 0.0f, 1.35f}, {-1.12f, -2.0f, 0.9f}, {-2.0f, -1.12f, 0.9f},
    {-2.0f, 0.0f, 0.9f}, {-1.75f, 0.98f, 1.875f}, {-0.98f, 1.75f, 1.875f}, {0.0f, 1.75f, 1.875f},
    {-2.0f, 1.12f, 1.35f}, {-1.12f, 2.0f, 1.35f}, {0.0f, 2.0f, 1.35f}, {-2.0f, 1.12f, 0.9f},
    {-1.12f, 2.0f, 0.9f}, {0.0f, 2.0f, 0.9f}, {0.98f, 1.75f, 1.875f}, {1.75f, 0.98f, 1.875f},
    {1.12f, 2.0f, 1.35f}, {2.0f, 1.12f, 1.35f}, {1.12f, 2.0f, 0.9f}, {2.0f, 1.12f, 0.9f},
    {2.0f, 0.0f, 0.45f}, {2.0f, -1.12f, 0.45f}, {1.12f, -2.0f, 0.45f}, {0.0f, -2.0f, 0.45f},
    {1.5f, 0.0f, 0.225f}, {1.5f, -0.84f, 0.225f}, {0.84f, -1.5f, 0.225f}, {0.0f, -1.5f, 0.225f},
    {1.5f, 0.0f, 0.15f}, {1.5f, -0.84f, 0.15f}, {0.84f, -1.5f, 0.15f}, {0.0f, -1.5f, 0.15f},
    {-1.12f, -2.0f, 0.45f}, {-2.0f, -1.12f, 0.45f}, {-2.0f, 0.0f, 0.45f}, {-0.84f, -1.5f, 0.225f},
    {-1.5f, -0.84f, 0.225f}, {-1.5f, 0.0f, 0.225f}, {-0.84f, -1.5f, 0.15f}, {-1.5f, -0.84f, 0.15f},
    {-1.5f, 0.0f, 0.15f}, {-2.0f, 1.12f, 0.45f}, {-1.12f, 2.0f, 0.45f}, {0.0f, 2.0f, 0.45f},
    {-1.5f, 0.84f, 0.225f}, {-0.84f, 1.5f, 0.225f}, {0.0f, 1.5f, 0.225f}, {-1.5f, 0.84f, 0.15f},
    {-0.84f, 1.5f, 0.15f}, {0.0f, 1.5f, 0.15f}, {1.12f, 2.0f, 0.45f}, {2.0f, 1.12f, 0.45f},
    {0.84f, 1.5f, 0.225f}, {1.5f, 0.84f, 0.225f}, {0.84f, 1.5f, 0.15f}, {1.5f, 0.84f, 0.15f},
    {-1.6f, 0.0f, 2.025f}, {-1.6f, -0.3f, 2.025f}, {-1.5f, -0.3f, 2.25f}, {-1.5f, 0.0f, 2.25f},
    {-2.3f, 0.0f, 2.025f}, {-2.3f, -0.3f, 2.025f}, {-2.5f, -0.3f, 2.25f}, {-2.5f, 0.0f, 2.25f},
    {-2.7f, 0.0f, 2.025f}, {-2.7f, -0.3f, 2.025f}, {-3.0f, -0.3f, 2.25f}, {-3.0f, 0.0f, 2.25f},
    {-2.7f, 0.0f, 1.8f}, {-2.7f, -0.3f, 1.8f}, {-3.0f, -0.3f, 1.8f}, {-3.0f, 0.0f, 1.8f},
    {-1.5f, 0.3f, 2.25f}, {-1.6f, 0.3f, 2.025f}, {-2.5f, 0.3f, 2.25f}, {-2.3f, 0.3f, 2.025f},
    {-3.0f, 0.3f, 2.25f}, {-2.7f, 0.3f, 2.025f}, {-3.0f, 0.3f, 1.8f}, {-2.7f, 0.3f, 1.8f},
    {-2.7f, 0.0f, 1.575f}, {-2.7f, -0.3f, 1.575f}, {-3.0f, -0.3f, 1.35f}, {-3.0f, 0.0f, 1.35f},
    {-2.5f, 0.0f, 1.125f}, {-2.5f, -0.3f, 1.125f}, {-2.65f, -0.3f, 0.9375f}, {-2.65f, 0.0f, 0.9375f},
    {-2.0f, -0.3f, 0.9f}, {-1.9f, -0.3f, 0.6f}, {-1.9f, 0.0f, 0.6f}, {-3.0f, 0.3f, 1.35f},
    {-2.7f, 0.3f, 1.575f}, {-2.65f, 0.3f, 0.9375f}, {-2.5f, 0.3f, 1.125f}, {-1.9f, 0.3f, 0.6f},
    {-2.0f, 0.3f, 0.9f}, {1.7f, 0.0f, 1.425f}, {1.7f, -0.66f, 1.425f}, {1.7f, -0.66f, 0.6f},
    {1.7f, 0.0f, 0.6f}, {2.6f, 0.0f, 1.425f}, {2.6f, -0.66f, 1.425f}, {3.1f, -0.66f, 0.825f},
    {3.1f, 0.0f, 0.825f}, {2.3f, 0.0f, 2.1f}, {2.3f, -0.25f, 2.1f}, {2.4f, -0.25f, 2.025f},
    {2.4f, 0.0f, 2.025f}, {2.7f, 0.0f, 2.4f}, {2.7f, -0.25f, 2.4f}, {3.3f, -0.25f, 2.4f},
    {3.3f, 0.0f, 2.4f}, {1.7f, 0.66f, 0.6f}, {1.7f, 0.66f, 1.425f}, {3.1f, 0.66f, 0.825f},
    {2.6f, 0.66f, 1.425f}, {2.4f, 0.25f, 2.025f}, {2.3f, 0.25f, 2.1f}, {3.3f, 0.25f, 2.4f},
    {2.7f, 0.25f, 2.4f}, {2.8f, 0.0f, 2.475f}, {2.8f, -0.25f, 2.475f}, {3.525f, -0.25f, 2.49375f},
    {3.525f, 0.0f, 2.49375f}, {2.9f, 0.0f, 2.475f}, {2.9f, -0.15f, 2.475f}, {3.45f, -0.15f, 2.5125f},
    {3.45f, 0.0f, 2.5125f}, {2.8f, 0.0f, 2.4f}, {2.8f, -0.15f, 2.4f}, {3.2f, -0.15f, 2.4f},
    {3.2f, 0.0f, 2.4f}, {3.525f, 0.25f, 2.49375f}, {2.8f, 0.25f, 2.475f}, {3.45f, 0.15f, 2.5125f},
    {2.9f, 0.15f, 2.475f}, {3.2f, 0.15f, 2.4f}, {2.8f, 0.15f, 2.4f}, {0.0f, 0.0f, 3.15f},
    {0.8f, 0.0f, 3.15f}, {0.8f, -0.45f, 3.15f}, {0.45f, -0.8f, 3.15f}, {0.0f, -0.8f, 3.15f},
    {0.0f, 0.0f, 2.85f}, {0.2f, 0.0f, 2.7f}, {0.2f, -0.112f, 2.7f}, {0.112f, -0.2f, 2.7f},
    {0.0f, -0.2f, 2.7f}, {-0.45f, -0.8f, 3.15f}, {-0.8f, -0.45f, 3.15f}, {-0.8f, 0.0f, 3.15f},
    {-0.112f, -0.2f, 2.7f}, {-0.2f, -0.112f, 2.7f}, {-0.2f, 0.0f, 2.7f}, {-0.8f, 0.45f, 3.15f},
    {-0.45f, 0.8f, 3.15f}, {0.0f, 0.8f, 3.15f}, {-0.2f, 0.112f, 2.7f}, {-0.112f, 0.2f, 2.7f},
    {0.0f, 0.2f, 2.7f}, {0.45f, 0.8f, 3.15f}, {0.8f, 0.45f, 3.15f}, {0.112f, 0.2f, 2.7f},
    {0.2f, 0.112f, 2.7f}, {0.4f, 0.0f, 2.55f}, {0.4f, -0.224f, 2.55f}, {0.224f, -0.4f, 2.55f},
    {0.0f, -0.4f, 2.55f}, {1.3f, 0.0f, 2.55f}, {1.3f, -0.728f, 2.55f}, {0.728f, -1.3f, 2.55f},
    {0.0f, -1.3f, 2.55f}, {1.3f, 0.0f, 2.4f}, {1.3f, -0.728f, 2.4f}, {0.728f, -1.3f, 2.4f},
    {0.0f, -1.3f, 2.4f}, {-0.224f, -0.4f, 2.55f}, {-0.4f, -0.224f, 2.55f}, {-0.4f, 0.0f, 2.55f},
    {-0.728f, -1.3f, 2.55f}, {-1.3f, -0.728f, 2.55f}, {-1.3f, 0.0f, 2.55f}, {-0.728f, -1.3f, 2.4f},
    {-1.3f, -0.728f, 2.4f}, {-1.3f, 0.0f, 2.4f}, {-0.4f, 0.224f, 2.55f}, {-0.224f, 0.4f, 2.55f},
    {0.0f, 0.4f, 2.55f}, {-1.3f, 0.728f, 2.55f}, {-0.728f, 1.3f, 2.55f}, {0.0f, 1.3f, 2.55f},
    {-1.3f, 0.728f, 2.4f}, {-0.728f, 1.3f, 2.4f}, {0.0f, 1.3f, 2.4f}, {0.224f, 0.4f, 2.55f},
    {0.4f, 0.224f, 2.55f}, {0.728f, 1.3f, 2.55f}, {1.3f, 0.728f, 2.55f}, {0.728f, 1.3f, 2.4f},
    {1.3f, 0.728f, 2.4f}, {0.0f, 0.0f, 0.0f}, {1.425f, 0.0f, 0.0f}, {1.425f, 0.798f, 0.0f},
    {0.798f, 1.425f, 0.0f}, {0.0f, 1.425f, 0.0f}, {1.5f, 0.0f, 0.075f}, {1.5f, 0.84f, 0.075f},
    {0.84f, 1.5f, 0.075f}, {0.0f, 1.5f, 0.075f}, {-0.798f, 1.425f, 0.0f}, {-1.425f, 0.798f, 0.0f},
    {-1.425f, 0.0f, 0.0f}, {-0.84f, 1.5f, 0.075f}, {-1.5f, 0.84f, 0.075f}, {-1.5f, 0.0f, 0.075f},
    {-1.425f, -0.798f, 0.0f}, {-0.798f, -1.425f, 0.0f}, {0.0f, -1.425f, 0.0f}, {-1.5f, -0.84f, 0.075f},
    {-0.84f, -1.5f, 0.075f}, {0.0f, -1.5f, 0.075f}, {0.798f, -1.425f, 0.0f}, {1.425f, -0.798f, 0.0f},
    {0.84f, -1.5f, 0.075f}, {1.5f, -0.84f, 0.075f},
};

/// Segments along each patch edge (spec/geometry.md "Teapot").
constexpr int kSegments = 8;

/// Cubic Bernstein weights at t and their derivatives.
struct Basis {
    std::array<double, 4> value, slope;
    explicit Basis(double t) {
        const double s = 1.0 - t;
        value = {s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t};
        slope = {-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t};
    }
};

/// A patch's control points in Y-up axes: Newell's (x, y, z) becomes (x, z, −y), a rotation,
/// so the spout points toward +X and the handle toward −X.
using Control = std::array<glm::dvec3, 16>;

Control controlPoints(int patch) {
    Control control;
    for (int k = 0; k < 16; ++k) {
        const float* p = kPoints[kPatches[patch][k]];
        control[k] = {p[0], p[2], -p[1]};
    }
    return control;
}

/// True when the four control points of row `r` (or of column `c`) coincide: that patch edge
/// is a single point (the lid's knob top, the bottom's centre).
bool rowCollapsed(const Control& control, int r) {
    for (int c = 1; c < 4; ++c)
        if (control[4 * r + c] != control[4 * r]) return false;
    return true;
}
bool columnCollapsed(const Control& control, int c) {
    for (int r = 1; r < 4; ++r)
        if (control[4 * r + c] != control[c]) return false;
    return true;
}

struct Sample {
    glm::dvec3 point, du, dv, duv;
};

Sample evaluate(const Control& control, double u, double v) {
    const Basis bu{u}, bv{v};
    Sample s{};
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
            const glm::dvec3& p = control[4 * r + c];
            s.point += bu.value[r] * bv.value[c] * p;
            s.du += bu.slope[r] * bv.value[c] * p;
            s.dv += bu.value[r] * bv.slope[c] * p;
            s.duv += bu.slope[r] * bv.slope[c] * p;
        }
    }
    return s;
}

/// The outward unit normal at (u, v). With Newell's patch orientation outward is ∂P/∂v × ∂P/∂u.
/// Where a collapsed edge makes one derivative vanish, the surface near it is
/// P ≈ P₀ + ε·∂P/∂u + uε·∂²P/∂u∂v (or the same with u and v swapped), whose normal is the
/// limit ∂²P/∂u∂v × ∂P/∂u (or ∂P/∂v × ∂²P/∂u∂v); the last resort is the normal a little
/// inside the patch.
glm::dvec3 outwardNormal(const Control& control, double u, double v) {
    const Sample s = evaluate(control, u, v);
    const double scale = glm::dot(s.du, s.du) + glm::dot(s.dv, s.dv);
    const double tiny = 1e-12 * std::max(scale, 1e-30);
    glm::dvec3 n = glm::cross(s.dv, s.du);
    if (glm::dot(n, n) > tiny * tiny) return glm::normalize(n);
    if (glm::dot(s.dv, s.dv) <= glm::dot(s.du, s.du)) n = glm::cross(s.duv, s.du);
    else n = glm::cross(s.dv, s.duv);
    if (glm::dot(n, n) > tiny * tiny) return glm::normalize(n);
    const Sample inside = evaluate(control, u + (0.5 - u) * 1e-3, v + (0.5 - v) * 1e-3);
    n = glm::cross(inside.dv, inside.du);
    return glm::dot(n, n) > 0.0 ? glm::normalize(n) : glm::dvec3{0.0, 1.0, 0.0};
}

}  // namespace

MeshData buildTeapot(const BuildContext& context) {
    const glm::vec3 size = context.field<nodes::SFVec3f>("size", glm::vec3{3.0f});
    if (!positiveField(context, "size.x", size.x) || !positiveField(context, "size.y", size.y) ||
        !positiveField(context, "size.z", size.z))
        return {};
    if (context.field<nodes::SFBool>("manifold", false))
        context.warning("'manifold' TRUE is not supported; the open patch surface is drawn");

    constexpr int kRow = kSegments + 1;
    constexpr std::size_t kPatchPoints = std::size_t{kRow} * kRow;
    PolygonSoup soup;
    soup.pointStorage.reserve(32 * kPatchPoints);
    std::vector<glm::vec3> normals;
    normals.reserve(32 * kPatchPoints);
    soup.reserveCorners(32 * kSegments * kSegments * 6);
    for (int patch = 0; patch < 32; ++patch) {
        const Control control = controlPoints(patch);
        const bool collapsedU0 = rowCollapsed(control, 0), collapsedU1 = rowCollapsed(control, 3);
        const bool collapsedV0 = columnCollapsed(control, 0), collapsedV1 = columnCollapsed(control, 3);
        const auto first = static_cast<std::uint32_t>(soup.pointStorage.size());
        for (int i = 0; i <= kSegments; ++i) {
            for (int j = 0; j <= kSegments; ++j) {
                const double u = double(i) / kSegments, v = double(j) / kSegments;
                glm::dvec3 p = evaluate(control, u, v).point;
                // A collapsed edge's samples are that one control point, bit for bit.
                if ((i == 0 && collapsedU0) || (j == 0 && collapsedV0)) p = control[0];
                else if (i == kSegments && collapsedU1) p = control[12];
                else if (j == kSegments && collapsedV1) p = control[3];
                soup.pointStorage.emplace_back(p);
                normals.emplace_back(outwardNormal(control, u, v));
            }
        }
        // Quad (i, j) → (i, j+1) → (i+1, j+1) → (i+1, j) is counter-clockwise from outside
        // (its normal is ∂P/∂v × ∂P/∂u); triangles that would span a collapsed edge are left out.
        auto index = [&](int i, int j) { return first + static_cast<std::uint32_t>(i * kRow + j); };
        auto addTriangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            soup.cornerPoint.insert(soup.cornerPoint.end(), {a, b, c});
            soup.endFace();
        };
        for (int i = 0; i < kSegments; ++i) {
            for (int j = 0; j < kSegments; ++j) {
                const bool firstRow = i == 0 && collapsedU0, lastRow = i + 1 == kSegments && collapsedU1;
                const bool firstColumn = j == 0 && collapsedV0, lastColumn = j + 1 == kSegments && collapsedV1;
                // Triangle (a, d, c) uses the edge a–d (u = i) and the corner c; (a, c, b) the edge b–c.
                if (!(firstRow || lastColumn)) addTriangle(index(i, j), index(i, j + 1), index(i + 1, j + 1));
                if (!(lastRow || firstColumn)) addTriangle(index(i, j), index(i + 1, j + 1), index(i + 1, j));
            }
        }
    }

    // Castle's placement: the bounding box centred on the origin, its longest side (X, the
    // handle to the spout) size.x long and the others scaled alike (size / 3 scales the default).
    glm::vec3 low{std::numeric_limits<float>::max()}, high{std::numeric_limits<float>::lowest()};
    for (const glm::vec3& p : soup.pointStorage) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    const glm::vec3 centre = 0.5f * (low + high);
    const glm::vec3 scale = size / (high.x - low.x);
    for (glm::vec3& p : soup.pointStorage) p = (p - centre) * scale;
    // A non-uniform size turns normals by the inverse transpose.
    for (glm::vec3& n : normals) n = glm::normalize(n / scale);
    soup.points = soup.pointStorage;
    soup.normals = normals;
    soup.normalsByPoint = true;
    if (context.texCoordSets > 0) {
        soup.texCoordSets = readTexCoordSets(context, context.child("texCoord"), soup.points, true,
                                             [&soup] { return boundingBoxTexCoords(soup.points); });
        if (soup.texCoordSets.empty()) soup.texCoordSets.emplace_back(boundingBoxTexCoords(soup.points), true);
    }
    soup.solid = context.field<nodes::SFBool>("solid", true);
    return assembleSoup(soup, {context.normals, false, context.texCoordSets}, context.node.loc(), context.name(),
                        context.sink);
}

}  // namespace bumpview::geometry::detail
