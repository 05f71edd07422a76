// IndexedFaceSet (ISO/IEC 19775-1 §13.3.6) and the composed sets of §11
// (TriangleSet, TriangleFanSet, TriangleStripSet and their indexed forms) and of
// the CAD geometry component (QuadSet, IndexedQuadSet).

#include <algorithm>
#include <span>

#include "geometry/build_context.h"

namespace bumpview::geometry::detail {

namespace {

/// Checks faces' point indices and remembers the first problem of each kind.
class FaceChecker {
public:
    FaceChecker(const BuildContext& context, const Points& points, std::string indexField)
        : context_{context}, points_{points}, indexField_{std::move(indexField)} {}

    /// True when the face can be used. `positions[k]` is where corner k came from
    /// in the index field (for messages).
    bool accept(std::span<const std::int32_t> corners, std::size_t firstPosition) {
        if (corners.size() < 3) {
            if (tooFew_++ == 0) tooFewExample_ = corners.size();
            return false;
        }
        for (std::size_t k = 0; k < corners.size(); ++k) {
            const std::int32_t i = corners[k];
            if (i < 0 || static_cast<std::size_t>(i) >= points_.values.size()) {
                if (outOfRange_++ == 0) {
                    outOfRangeValue_ = i;
                    outOfRangePosition_ = firstPosition + k;
                }
                return false;
            }
            if (!points_.isValid(static_cast<std::size_t>(i))) {
                ++nonFinite_;
                return false;
            }
        }
        return true;
    }

    void report() const {
        if (tooFew_ > 0)
            context_.warning(std::to_string(tooFew_) + " face" + (tooFew_ == 1 ? " has" : "s have") +
                             " fewer than 3 vertices (the first has " + std::to_string(tooFewExample_) +
                             "); skipped");
        if (outOfRange_ > 0)
            context_.warning("'" + indexField_ + "' value " + std::to_string(outOfRangeValue_) + " at position " +
                             std::to_string(outOfRangePosition_) + " is out of range: the 'coord' node has " +
                             std::to_string(points_.values.size()) + " points; " + std::to_string(outOfRange_) +
                             " face" + (outOfRange_ == 1 ? "" : "s") + " skipped");
        if (nonFinite_ > 0)
            context_.warning(std::to_string(nonFinite_) + " face" + (nonFinite_ == 1 ? " uses" : "s use") +
                             " non-finite points; skipped");
    }

private:
    const BuildContext& context_;
    const Points& points_;
    std::string indexField_;
    std::size_t tooFew_ = 0, tooFewExample_ = 0;
    std::size_t outOfRange_ = 0, outOfRangePosition_ = 0;
    std::int32_t outOfRangeValue_ = 0;
    std::size_t nonFinite_ = 0;
};

/// The attribute nodes of a composed geometry node, read once.
struct Attributes {
    bool normals = false, tangents = false, colors = false;
    bool normalPerVertex = true, colorPerVertex = true;
};

/// Moves the points into the soup.
Attributes readAttributesInto(const BuildContext& context, PolygonSoup& soup, Points& points,
                              bool explicitTexCoordsByPoint) {
    Attributes a;
    a.normalPerVertex = context.field<nodes::SFBool>("normalPerVertex", true);
    a.colorPerVertex = context.field<nodes::SFBool>("colorPerVertex", true);
    if (context.normals) {
        if (const nodes::Node* normal = context.child("normal")) {
            soup.normals = readNormals(normal);
            a.normals = true;
        }
    }
    if (context.requirements.tangents) {
        if (const nodes::Node* tangent = context.child("tangent")) {
            soup.tangents = readTangents(tangent);
            a.tangents = true;
        }
    }
    if (context.requirements.colors) {
        if (const nodes::Node* color = context.child("color")) {
            soup.colors = readColors(color);
            a.colors = true;
        }
    }
    if (context.texCoordSets > 0) {
        // The default mapping is computed only when something falls back to it.
        const auto fallback = [&points] { return boundingBoxTexCoords(points.values); };
        soup.texCoordSets =
            readTexCoordSets(context, context.child("texCoord"), points.values, explicitTexCoordsByPoint, fallback);
        if (soup.texCoordSets.empty()) soup.texCoordSets.emplace_back(fallback(), true);
    }
    soup.points = points.values;
    soup.pointStorage = std::move(points.storage);  // keeps the buffer `values` may view
    soup.ccw = context.field<nodes::SFBool>("ccw", true);
    soup.solid = context.field<nodes::SFBool>("solid", true);
    return a;
}

std::int32_t at(const nodes::MFInt32& values, std::size_t i) {
    return i < values.size() ? values[i] : -1;
}

}  // namespace

MeshData buildIndexedFaceSet(const BuildContext& context) {
    Points points = readPoints(context, context.child("coord"));
    const nodes::MFInt32& coordIndex = context.list<nodes::MFInt32>("coordIndex");
    const nodes::MFInt32& normalIndex = context.list<nodes::MFInt32>("normalIndex");
    const nodes::MFInt32& colorIndex = context.list<nodes::MFInt32>("colorIndex");
    const nodes::MFInt32& texCoordIndex = context.list<nodes::MFInt32>("texCoordIndex");

    PolygonSoup soup;
    const Attributes a = readAttributesInto(context, soup, points, texCoordIndex.empty());
    soup.convex = context.field<nodes::SFBool>("convex", true);
    soup.creaseAngle = context.field<nodes::SFFloat>("creaseAngle", 0.0f);
    soup.normalMode = a.normalPerVertex ? NormalMode::Crease : NormalMode::Flat;
    const bool indexedTexCoords =
        std::any_of(soup.texCoordSets.begin(), soup.texCoordSets.end(), [](const TexCoordSet& s) { return !s.byPoint; });
    // Per-vertex attributes without their own index field are indexed by point: no corner lists.
    const bool normalsByPoint = a.normalPerVertex && normalIndex.empty();
    const bool colorsByPoint = a.colorPerVertex && colorIndex.empty();
    soup.normalsByPoint = a.normals && normalsByPoint;
    soup.tangentsByPoint = a.tangents && normalsByPoint;
    soup.colorsByPoint = a.colors && colorsByPoint;
    soup.reserveCorners(coordIndex.size());
    if (a.normals && !normalsByPoint) soup.cornerNormal.reserve(coordIndex.size());
    if (a.tangents && !normalsByPoint) soup.cornerTangent.reserve(coordIndex.size());
    if (a.colors && !colorsByPoint) soup.cornerColor.reserve(coordIndex.size());
    if (indexedTexCoords) soup.cornerTexCoord.reserve(coordIndex.size());

    const bool cornerLists = ((a.normals || a.tangents) && !normalsByPoint) || (a.colors && !colorsByPoint) || indexedTexCoords;
    FaceChecker checker{context, points, "coordIndex"};
    std::size_t face = 0;
    for (std::size_t start = 0; start < coordIndex.size();) {
        std::size_t end = start;
        while (end < coordIndex.size() && coordIndex[end] != -1) ++end;
        if (end == start) {  // an empty polygon ("-1 -1") is not a face
            ++start;
            continue;
        }
        if (checker.accept(std::span{coordIndex}.subspan(start, end - start), start)) {
            // Checked above: every index is a point, so it converts to uint32 as it is.
            soup.cornerPoint.insert(soup.cornerPoint.end(), coordIndex.begin() + static_cast<std::ptrdiff_t>(start),
                                    coordIndex.begin() + static_cast<std::ptrdiff_t>(end));
            for (std::size_t k = start; k < end && cornerLists; ++k) {
                // §13.3.6: per-vertex indices follow coordIndex's layout (or are
                // coordIndex); per-face ones count faces (or are the face number).
                const auto faceNumber = static_cast<std::int32_t>(face);
                if ((a.normals || a.tangents) && !normalsByPoint) {
                    const std::int32_t n = a.normalPerVertex
                                               ? (normalIndex.empty() ? coordIndex[k] : at(normalIndex, k))
                                               : (normalIndex.empty() ? faceNumber : at(normalIndex, face));
                    if (a.normals) soup.cornerNormal.push_back(n);
                    if (a.tangents) soup.cornerTangent.push_back(n);
                }
                if (a.colors && !colorsByPoint)
                    soup.cornerColor.push_back(a.colorPerVertex
                                                   ? (colorIndex.empty() ? coordIndex[k] : at(colorIndex, k))
                                                   : (colorIndex.empty() ? faceNumber : at(colorIndex, face)));
                if (indexedTexCoords) soup.cornerTexCoord.push_back(at(texCoordIndex, k));
            }
            soup.endFace();
        }
        ++face;
        start = end + 1;
    }
    checker.report();
    return assembleSoup(soup, {context.normals, context.requirements.colors, context.texCoordSets}, context.node.loc(),
                        context.name(), context.sink);
}

MeshData buildComposedSet(const BuildContext& context) {
    const std::string& type = context.name();
    Points points = readPoints(context, context.child("coord"));
    PolygonSoup soup;
    const Attributes a = readAttributesInto(context, soup, points, true);
    soup.convex = true;
    // §11.4: without a Normal node, normalPerVertex TRUE averages the normals of
    // all faces sharing a vertex; FALSE gives each face its own.
    soup.normalMode = a.normalPerVertex ? NormalMode::Smooth : NormalMode::Flat;

    const bool indexed = type.starts_with("Indexed");
    const nodes::MFInt32& index = context.list<nodes::MFInt32>("index");
    // The vertex stream: point indices (a view of `index`, or 0, 1, 2, … in `storage`).
    std::vector<std::int32_t> storage;
    if (!indexed) {
        storage.resize(soup.points.size());
        for (std::size_t i = 0; i < storage.size(); ++i) storage[i] = static_cast<std::int32_t>(i);
    }
    std::span<const std::int32_t> vertices = indexed ? std::span<const std::int32_t>{index} : storage;
    soup.reserveCorners(vertices.size());

    FaceChecker checker{context, points, indexed ? "index" : "coord"};
    std::size_t face = 0;
    std::int32_t corners[3];
    auto addFace = [&](std::span<const std::int32_t> polygon, std::size_t position) {
        if (checker.accept(polygon, position)) {
            for (std::int32_t v : polygon) {
                soup.cornerPoint.push_back(static_cast<std::uint32_t>(v));
                const std::int32_t perFace = static_cast<std::int32_t>(face);
                if (a.normals) soup.cornerNormal.push_back(a.normalPerVertex ? v : perFace);
                if (a.tangents) soup.cornerTangent.push_back(a.normalPerVertex ? v : perFace);
                if (a.colors) soup.cornerColor.push_back(a.colorPerVertex ? v : perFace);
            }
            soup.endFace();
        }
        ++face;
    };
    auto leftover = [&](std::size_t count, const char* unit) {
        if (count > 0)
            context.warning(std::to_string(count) + " trailing vertices do not make a whole " + unit + "; ignored");
    };

    if (type == "TriangleSet" || type == "IndexedTriangleSet" || type == "QuadSet" || type == "IndexedQuadSet") {
        const std::size_t size = type.ends_with("QuadSet") ? 4 : 3;
        std::size_t i = 0;
        for (; i + size <= vertices.size(); i += size) addFace(vertices.subspan(i, size), i);
        leftover(vertices.size() - i, size == 4 ? "quad" : "triangle");
    } else {
        // Fans and strips: runs given by fanCount/stripCount, or separated by -1.
        const bool fan = type.find("Fan") != std::string::npos;
        std::vector<std::pair<std::size_t, std::size_t>> runs;  // start, length
        if (indexed) {
            for (std::size_t start = 0; start < vertices.size();) {
                std::size_t end = start;
                while (end < vertices.size() && vertices[end] != -1) ++end;
                if (end > start) runs.emplace_back(start, end - start);
                start = end + 1;
            }
        } else {
            const nodes::MFInt32& counts = context.list<nodes::MFInt32>(fan ? "fanCount" : "stripCount");
            std::size_t start = 0;
            for (std::int32_t count : counts) {
                if (count < 3) {
                    context.warning(std::string{"'"} + (fan ? "fanCount" : "stripCount") + "' value " +
                                    std::to_string(count) + " is less than 3; that run is skipped");
                    start += static_cast<std::size_t>(std::max(count, 0));
                    continue;
                }
                runs.emplace_back(start, static_cast<std::size_t>(count));
                start += static_cast<std::size_t>(count);
            }
            if (start > vertices.size()) {
                context.warning(std::string{"'"} + (fan ? "fanCount" : "stripCount") + "' needs " +
                                std::to_string(start) + " vertices but the 'coord' node has " +
                                std::to_string(vertices.size()) + "; the missing part is skipped");
                storage.resize(start, -1);
                vertices = storage;
            }
        }
        for (const auto& [start, length] : runs) {
            if (length < 3) {
                context.warning("a run of " + std::to_string(length) + " vertices at position " +
                                std::to_string(start) + " makes no triangle; skipped");
                continue;
            }
            for (std::size_t k = 0; k + 2 < length; ++k) {
                if (fan) {
                    corners[0] = vertices[start];
                    corners[1] = vertices[start + k + 1];
                    corners[2] = vertices[start + k + 2];
                } else {
                    // Every other strip triangle is reversed to keep one winding.
                    corners[0] = vertices[start + k + (k % 2)];
                    corners[1] = vertices[start + k + 1 - (k % 2)];
                    corners[2] = vertices[start + k + 2];
                }
                addFace(std::span{corners, 3}, start + k);
            }
        }
    }
    checker.report();
    return assembleSoup(soup, {context.normals, context.requirements.colors, context.texCoordSets}, context.node.loc(),
                        context.name(), context.sink);
}

}  // namespace bumpview::geometry::detail
