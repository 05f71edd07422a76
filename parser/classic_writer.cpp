#include "parser/writer.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <zlib.h>

#include "core/assert.h"
#include "core/shortest_decimal.h"

namespace bumpview::parser {

using nodes::AccessType;
using nodes::FieldSpec;
using nodes::FieldType;
using nodes::FieldValue;
using nodes::Node;
using nodes::ProtoDeclaration;

namespace {

struct FieldAlias {
    std::string_view node;
    std::string_view x3d;
    std::string_view vrml2;
};
// ISO/IEC 14772-1 names that X3D renamed.
constexpr std::array<FieldAlias, 3> kVrml2Aliases{{
    {"Switch", "children", "choice"},
    {"LOD", "children", "level"},
    {"Collision", "enabled", "collide"},
}};

bool isXml(nodes::Encoding encoding) { return encoding == nodes::Encoding::X3dXml; }

void appendQuoted(std::string& out, const std::string& text) {
    out += '"';
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    out += '"';
}

// Element formatting: one SF value (or one element of an MF) as text.
struct ElementWriter {
    nodes::Encoding encoding;
    bool inMulti = false;

    void write(std::string& out, bool v) const {
        out += isXml(encoding) ? (v ? "true" : "false") : (v ? "TRUE" : "FALSE");
    }
    void write(std::string& out, std::int32_t v) const { out += std::to_string(v); }
    void write(std::string& out, float v) const { out += core::shortestDecimal(v); }
    void write(std::string& out, double v) const { out += core::shortestDecimal(v); }
    void write(std::string& out, const nodes::SFTime& v) const { out += core::shortestDecimal(v.seconds); }
    void write(std::string& out, const std::string& v) const {
        if (isXml(encoding) && !inMulti) out += v;
        else appendQuoted(out, v);
    }
    template <int N, class T, glm::qualifier Q>
    void write(std::string& out, const glm::vec<N, T, Q>& v) const {
        for (int i = 0; i < N; ++i) {
            if (i > 0) out += ' ';
            write(out, v[i]);
        }
    }
    template <int C, int R, class T, glm::qualifier Q>
    void write(std::string& out, const glm::mat<C, R, T, Q>& m) const {
        // The encodings list matrices row by row (ISO/IEC 19775-1 §5.3.10); glm stores columns.
        for (int row = 0; row < R; ++row)
            for (int column = 0; column < C; ++column) {
                if (row > 0 || column > 0) out += ' ';
                write(out, m[column][row]);
            }
    }
    void write(std::string& out, const nodes::Rotation& v) const {
        write(out, v.axis);
        out += ' ';
        write(out, v.angle);
    }
    void write(std::string& out, const nodes::SFColor& v) const { write(out, v.rgb); }
    void write(std::string& out, const nodes::SFColorRGBA& v) const { write(out, v.rgba); }
    template <class T>
    void write(std::string& out, const nodes::Boxed<T>& v) const {
        write(out, v.get());
    }
    void write(std::string& out, const nodes::Image& v) const {
        out += std::to_string(v.width) + ' ' + std::to_string(v.height) + ' ' + std::to_string(v.components);
        const int digits = std::clamp(v.components, 1, 4) * 2;
        for (std::uint32_t pixel : v.pixels) {
            std::array<char, 16> hex{};
            std::snprintf(hex.data(), hex.size(), "0x%0*X", digits, static_cast<unsigned>(pixel));
            out += ' ';
            out += hex.data();
        }
    }
};

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};

template <class T>
constexpr bool kIsScalar = std::is_same_v<T, bool> || std::is_same_v<T, std::int32_t> || std::is_same_v<T, float> ||
                           std::is_same_v<T, double> || std::is_same_v<T, nodes::SFTime>;

template <class T>
void writeMulti(std::string& out, const std::vector<T>& values, nodes::Encoding encoding, int indent) {
    ElementWriter element{encoding, true};
    if (isXml(encoding)) {
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (i > 0) out += kIsScalar<T> || std::is_same_v<T, std::string> ? " " : ", ";
            element.write(out, T(values[i]));
        }
        return;
    }
    if (values.empty()) {
        out += "[]";
        return;
    }
    if (values.size() == 1) {
        out += "[ ";
        element.write(out, T(values[0]));
        out += " ]";
        return;
    }
    const std::string inner(static_cast<std::size_t>(indent) + 2, ' ');
    out += "[\n";
    std::size_t onLine = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (onLine == 0) out += inner;
        else out += ' ';
        const T value = values[i];
        element.write(out, value);
        ++onLine;
        bool endLine = !kIsScalar<T> || onLine == 10 || i + 1 == values.size();
        if constexpr (std::is_same_v<T, std::int32_t>) endLine = endLine || value == -1;
        if (endLine) {
            out += '\n';
            onLine = 0;
        }
    }
    out += std::string(static_cast<std::size_t>(indent), ' ') + ']';
}

// DEF/USE bookkeeping and IS links shared by the walk over one scope.
struct ClassicWriter {
    nodes::Encoding encoding;
    const UrlRebase& urls;
    std::string out;
    std::unordered_set<const Node*> written;
    std::unordered_set<const Node*> inProgress;
    struct Link {
        std::uint16_t nodeField;
        const std::string* protoField;
    };
    std::unordered_map<const Node*, std::vector<Link>> links;

    bool vrml2() const { return encoding == nodes::Encoding::Vrml2; }

    void indentTo(int indent) { out.append(static_cast<std::size_t>(indent), ' '); }

    std::string_view accessName(AccessType access) const {
        if (!vrml2()) return nodes::accessTypeName(access);
        switch (access) {
            case AccessType::InitializeOnly: return "field";
            case AccessType::InputOnly: return "eventIn";
            case AccessType::OutputOnly: return "eventOut";
            case AccessType::InputOutput: return "exposedField";
        }
        return "field";
    }

    std::string_view fieldName(const Node& node, const FieldSpec& spec) const {
        return vrml2() ? vrml2FieldName(node.type().name(), spec.name) : std::string_view{spec.name};
    }

    void collectLinks(const ProtoDeclaration& proto) {
        for (const ProtoDeclaration::IsLink& link : proto.links)
            links[link.node].push_back({link.nodeField, &proto.type->fields()[link.protoField].name});
        if (!proto.external)
            for (const auto& nested : proto.nested) collectLinks(*nested);
    }

    // Writes a node reference at the current position (the caller wrote the indentation).
    void writeNode(const Node* node, int indent) {
        if (node == nullptr) {
            out += "NULL";
            return;
        }
        if (!node->defName().empty() && written.count(node) != 0) {
            out += "USE " + node->defName();
            return;
        }
        if (inProgress.count(node) != 0) {
            // A cycle through a node without a DEF name cannot be expressed in a file.
            out += "NULL";
            return;
        }
        if (!node->defName().empty()) {
            out += "DEF " + node->defName() + ' ';
            written.insert(node);
        }
        inProgress.insert(node);
        out += node->type().name() + " {";
        bool any = false;
        const auto nodeLinks = links.find(node);
        for (const FieldSpec& spec : node->type().fields()) {
            bool linked = false;
            if (nodeLinks != links.end()) {
                for (const Link& link : nodeLinks->second) {
                    if (link.nodeField != spec.index) continue;
                    out += '\n';
                    indentTo(indent + 2);
                    out += std::string(fieldName(*node, spec)) + " IS " + *link.protoField;
                    linked = true;
                    any = true;
                }
            }
            if (linked || !node->isSet(spec.index)) continue;
            out += '\n';
            indentTo(indent + 2);
            out += std::string(fieldName(*node, spec)) + ' ';
            FieldValue rebased;
            writeValue(urls.fieldValue(*node, spec.index, rebased), indent + 2);
            any = true;
        }
        if (any) {
            out += '\n';
            indentTo(indent);
        }
        out += '}';
        inProgress.erase(node);
    }

    void writeValue(const FieldValue& value, int indent) {
        if (const auto* single = std::get_if<nodes::SFNode>(&value)) {
            writeNode(*single, indent);
            return;
        }
        if (const auto* multi = std::get_if<nodes::MFNode>(&value)) {
            if (multi->empty()) {
                out += "[]";
                return;
            }
            out += "[\n";
            for (const Node* child : *multi) {
                indentTo(indent + 2);
                writeNode(child, indent + 2);
                out += '\n';
            }
            indentTo(indent);
            out += ']';
            return;
        }
        out += formatFieldValue(value, encoding, indent);
    }

    void writeProto(const ProtoDeclaration& proto, int indent) {
        indentTo(indent);
        out += (proto.external ? "EXTERNPROTO " : "PROTO ") + proto.name + " [";
        const auto& fields = proto.type->fields();
        if (!fields.empty()) out += '\n';
        for (const FieldSpec& spec : fields) {
            indentTo(indent + 2);
            out += std::string(accessName(spec.access)) + ' ' + std::string(nodes::fieldTypeName(spec.type)) + ' ' +
                   spec.name;
            const bool hasValue = spec.access == AccessType::InitializeOnly || spec.access == AccessType::InputOutput;
            if (!proto.external && hasValue) {
                out += ' ';
                FieldValue rebased;
                writeValue(urls.interfaceDefault(proto, spec.index, rebased), indent + 2);
            }
            out += '\n';
        }
        if (!fields.empty()) indentTo(indent);
        out += ']';
        if (proto.external) {
            out += ' ' + formatFieldValue(FieldValue{urls.externProtoUrls(proto)}, encoding, indent) + '\n';
            return;
        }
        out += " {\n";
        // A PROTO body is its own DEF scope.
        std::unordered_set<const Node*> outerWritten;
        outerWritten.swap(written);
        for (const auto& nested : proto.nested) writeProto(*nested, indent + 2);
        for (const Node* node : proto.body) {
            indentTo(indent + 2);
            writeNode(node, indent + 2);
            out += '\n';
        }
        for (const nodes::Route& route : proto.routes) writeRoute(route, indent + 2);
        written.swap(outerWritten);
        indentTo(indent);
        out += "}\n";
    }

    void writeHeader(const nodes::SceneHeader& header) {
        if (vrml2()) {
            out += "#VRML V2.0 utf8\n";
            return;
        }
        // A scene without an X3D version (VRML 2.0 content) is written as X3D 3.3, whose rules it
        // follows: X3D 4 changed how an RGB texture combines with diffuseColor (spec/rendering.md).
        const bool x3dVersion = header.version.starts_with("3.") || header.version.starts_with("4.");
        out += "#X3D V" + (x3dVersion ? header.version : std::string{"3.3"}) + " utf8\n";
        out += "PROFILE " + (header.profile.empty() ? std::string{"Full"} : header.profile) + '\n';
        for (const auto& [name, level] : header.components) out += "COMPONENT " + name + ':' + std::to_string(level) + '\n';
        for (const nodes::SceneHeader::Unit& unit : header.units)
            out += "UNIT " + unit.category + ' ' + unit.name + ' ' + core::shortestDecimal(unit.conversionFactor) + '\n';
        for (const auto& [name, content] : header.meta) {
            out += "META ";
            appendQuoted(out, name);
            out += ' ';
            appendQuoted(out, content);
            out += '\n';
        }
    }

    void writeScene(const nodes::Scene& scene) {
        writeHeader(scene.header());
        for (const auto& proto : scene.protos()) collectLinks(*proto);
        if (!scene.protos().empty()) out += '\n';
        for (const auto& proto : scene.protos()) writeProto(*proto, 0);
        if (!scene.roots().empty()) out += '\n';
        for (const Node* root : scene.roots()) {
            writeNode(root, 0);
            out += '\n';
        }
        if (!vrml2()) {
            for (const nodes::Import& import : scene.imports())
                out += "IMPORT " + import.inlineDef + '.' + import.exportedName +
                       (import.asName.empty() ? std::string{} : " AS " + import.asName) + '\n';
            for (const nodes::Export& exported : scene.exports())
                out += "EXPORT " + exported.localDef + (exported.asName.empty() ? std::string{} : " AS " + exported.asName) +
                       '\n';
        }
        for (const nodes::Route& route : scene.routes()) writeRoute(route, 0);
    }

    void writeRoute(const nodes::Route& route, int indent) {
        if (route.fromNode == nullptr || route.toNode == nullptr) return;
        indentTo(indent);
        out += "ROUTE " + route.fromNode->defName() + '.' + route.fromField + " TO " + route.toNode->defName() + '.' +
               route.toField + '\n';
    }
};

}  // namespace


std::string formatFieldValue(const FieldValue& value, nodes::Encoding encoding, int indent) {
    BUMPVIEW_ASSERT(!std::holds_alternative<nodes::SFNode>(value) && !std::holds_alternative<nodes::MFNode>(value),
                    "parser::formatFieldValue(): node values are written by the writers");
    std::string out;
    std::visit(
        [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, nodes::SFNode> || std::is_same_v<T, nodes::MFNode>) {
                return;
            } else if constexpr (std::is_same_v<T, nodes::FieldStorageOf<nodes::MFBool>>) {
                writeMulti(out, v.get(), encoding, indent);
            } else if constexpr (IsVector<T>::value) {
                writeMulti(out, v, encoding, indent);
            } else {
                ElementWriter{encoding}.write(out, v);
            }
        },
        value);
    return out;
}

std::string_view vrml2FieldName(std::string_view nodeType, std::string_view x3dName) {
    for (const FieldAlias& alias : kVrml2Aliases)
        if (alias.node == nodeType && alias.x3d == x3dName) return alias.vrml2;
    return x3dName;
}

std::string_view x3dFieldNameFromVrml2(std::string_view nodeType, std::string_view vrml2Name) {
    for (const FieldAlias& alias : kVrml2Aliases)
        if (alias.node == nodeType && alias.vrml2 == vrml2Name) return alias.x3d;
    return vrml2Name;
}

std::string writeClassic(const nodes::Scene& scene, nodes::Encoding encoding, const UrlRebase& urls) {
    BUMPVIEW_ASSERT(encoding == nodes::Encoding::Vrml2 || encoding == nodes::Encoding::X3dClassic,
                    "parser::writeClassic(): encoding must be Vrml2 or X3dClassic");
    ClassicWriter writer{encoding, urls, {}, {}, {}, {}};
    writer.writeScene(scene);
    return std::move(writer.out);
}

std::string writeScene(const nodes::Scene& scene, nodes::Encoding encoding, const UrlRebase& urls) {
    return encoding == nodes::Encoding::X3dXml ? writeXml(scene, urls) : writeClassic(scene, encoding, urls);
}

bool encodingForPath(std::string_view path, nodes::Encoding& encoding, bool& gzip) {
    std::string lower(path);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    gzip = false;
    if (lower.ends_with(".gz")) {
        gzip = true;
        lower.resize(lower.size() - 3);
    } else if (lower.ends_with(".x3dz") || lower.ends_with(".x3dvz")) {
        gzip = true;
        lower.pop_back();
    }
    if (lower.ends_with(".wrl")) encoding = nodes::Encoding::Vrml2;
    else if (lower.ends_with(".x3dv")) encoding = nodes::Encoding::X3dClassic;
    else if (lower.ends_with(".x3d")) encoding = nodes::Encoding::X3dXml;
    else return false;
    return true;
}

std::string gzipCompress(std::string_view bytes) {
    BUMPVIEW_ASSERT(bytes.size() < (1ull << 31), "parser::gzipCompress(): input over 2 GiB");
    z_stream stream{};
    // windowBits 15 + 16 asks zlib for a gzip wrapper; its default header has mtime 0.
    const int init = deflateInit2(&stream, Z_BEST_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
    BUMPVIEW_ASSERT(init == Z_OK, "parser::gzipCompress(): deflateInit2 failed");
    std::string out(deflateBound(&stream, static_cast<uLong>(bytes.size())) + 32, '\0');
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
    stream.avail_in = static_cast<uInt>(bytes.size());
    stream.next_out = reinterpret_cast<Bytef*>(out.data());
    stream.avail_out = static_cast<uInt>(out.size());
    const int result = deflate(&stream, Z_FINISH);
    BUMPVIEW_ASSERT(result == Z_STREAM_END, "parser::gzipCompress(): output buffer too small");
    out.resize(stream.total_out);
    deflateEnd(&stream);
    return out;
}

}  // namespace bumpview::parser
