#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/shortest_decimal.h"
#include "parser/writer.h"

namespace bumpview::parser {

using nodes::AccessType;
using nodes::FieldSpec;
using nodes::FieldType;
using nodes::FieldValue;
using nodes::Node;
using nodes::ProtoDeclaration;

namespace {

// Attributes are written in single quotes, so MFString's double quotes stay as they are.
std::string escapeAttribute(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '\'': out += "&apos;"; break;
            case '\n': out += "&#10;"; break;
            case '\r': out += "&#13;"; break;
            case '\t': out += "&#9;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string attribute(std::string_view name, std::string_view value) {
    return ' ' + std::string(name) + "='" + escapeAttribute(value) + '\'';
}

bool isNodeField(FieldType type) { return type == FieldType::SFNode || type == FieldType::MFNode; }

std::vector<const Node*> childNodes(const FieldValue& value) {
    if (const auto* single = std::get_if<nodes::SFNode>(&value))
        return *single != nullptr ? std::vector<const Node*>{*single} : std::vector<const Node*>{};
    const auto& multi = std::get<nodes::MFNode>(value);
    return {multi.begin(), multi.end()};
}

struct XmlWriter {
    const UrlRebase& urls;
    std::string out;
    std::unordered_set<const Node*> written;
    std::unordered_set<const Node*> inProgress;
    struct Link {
        std::uint16_t nodeField;
        const std::string* protoField;
    };
    std::unordered_map<const Node*, std::vector<Link>> links;
    // Names of the PROTOs in scope: the XML reader takes an element of that name for the
    // PROTO (default containerField "children") even when it falls back to a built-in type.
    std::unordered_set<std::string> protoNames;

    void line(int indent, const std::string& text) {
        out.append(static_cast<std::size_t>(indent), ' ');
        out += text;
        out += '\n';
    }

    void collectLinks(const ProtoDeclaration& proto) {
        for (const ProtoDeclaration::IsLink& link : proto.links)
            links[link.node].push_back({link.nodeField, &proto.type->fields()[link.protoField].name});
        if (!proto.external)
            for (const auto& nested : proto.nested) collectLinks(*nested);
    }

    // `field` is the field the node sits in ("" at the top of a scene, a PROTO body or a
    // PROTO interface default); containerField is written only where it differs from the
    // type's default.
    void writeNode(const Node& node, std::string_view field, int indent) {
        const bool instance = node.proto() != nullptr;
        const std::string& typeName = node.type().name();
        std::string open = instance ? "<ProtoInstance" + attribute("name", typeName) : '<' + typeName;
        const std::string close = instance ? "</ProtoInstance>" : "</" + typeName + '>';
        const std::string defaultContainer =
            instance || protoNames.count(typeName) != 0 ? std::string{"children"} : node.type().containerField();
        const std::string container =
            !field.empty() && field != defaultContainer ? attribute("containerField", field) : std::string{};

        if (!node.defName().empty() && written.count(&node) != 0) {
            line(indent, open + attribute("USE", node.defName()) + container + "/>");
            return;
        }
        if (inProgress.count(&node) != 0) return;  // a cycle without a DEF name cannot be written
        if (!node.defName().empty()) {
            open += attribute("DEF", node.defName());
            written.insert(&node);
        }
        open += container;
        inProgress.insert(&node);

        const auto nodeLinks = links.find(&node);
        const auto isLinked = [&](std::uint16_t index) {
            if (nodeLinks == links.end()) return false;
            for (const Link& link : nodeLinks->second)
                if (link.nodeField == index) return true;
            return false;
        };
        std::string body;
        std::swap(body, out);
        if (nodeLinks != links.end()) {
            line(indent + 2, "<IS>");
            for (const FieldSpec& spec : node.type().fields())
                for (const Link& link : nodeLinks->second)
                    if (link.nodeField == spec.index)
                        line(indent + 4, "<connect" + attribute("nodeField", spec.name) +
                                             attribute("protoField", *link.protoField) + "/>");
            line(indent + 2, "</IS>");
        }
        for (const FieldSpec& spec : node.type().fields()) {
            if (!node.isSet(spec.index) || isLinked(spec.index)) continue;
            FieldValue rebased;
            const FieldValue& value = urls.fieldValue(node, spec.index, rebased);
            if (instance) {
                writeFieldValue(spec, value, indent + 2);
            } else if (isNodeField(spec.type)) {
                for (const Node* child : childNodes(value)) writeNode(*child, spec.name, indent + 2);
            } else {
                open += attribute(spec.name, formatFieldValue(value, nodes::Encoding::X3dXml));
            }
        }
        std::swap(body, out);
        if (body.empty()) {
            line(indent, open + "/>");
        } else {
            line(indent, open + '>');
            out += body;
            line(indent, close);
        }
        inProgress.erase(&node);
    }

    void writeFieldValue(const FieldSpec& spec, const FieldValue& value, int indent) {
        const std::string open = "<fieldValue" + attribute("name", spec.name);
        if (!isNodeField(spec.type)) {
            line(indent, open + attribute("value", formatFieldValue(value, nodes::Encoding::X3dXml)) + "/>");
            return;
        }
        const std::vector<const Node*> children = childNodes(value);
        if (children.empty()) {
            line(indent, open + "/>");
            return;
        }
        line(indent, open + '>');
        for (const Node* child : children) writeNode(*child, "", indent + 2);
        line(indent, "</fieldValue>");
    }

    void writeProto(const ProtoDeclaration& proto, int indent) {
        if (proto.external) {
            const std::string open = "<ExternProtoDeclare" + attribute("name", proto.name) +
                                     attribute("url", formatFieldValue(FieldValue{urls.externProtoUrls(proto)},
                                                                      nodes::Encoding::X3dXml));
            if (proto.type->fields().empty()) {
                line(indent, open + "/>");
                return;
            }
            line(indent, open + '>');
            for (const FieldSpec& spec : proto.type->fields()) line(indent + 2, "<field" + declaration(spec) + "/>");
            line(indent, "</ExternProtoDeclare>");
            return;
        }
        line(indent, "<ProtoDeclare" + attribute("name", proto.name) + '>');
        if (!proto.type->fields().empty()) {
            line(indent + 2, "<ProtoInterface>");
            for (const FieldSpec& spec : proto.type->fields()) writeInterfaceField(proto, spec, indent + 4);
            line(indent + 2, "</ProtoInterface>");
        }
        line(indent + 2, "<ProtoBody>");
        // A PROTO body is its own DEF scope.
        std::unordered_set<const Node*> outerWritten;
        outerWritten.swap(written);
        const std::unordered_set<std::string> outerNames = protoNames;
        for (const auto& nested : proto.nested) {
            writeProto(*nested, indent + 4);
            protoNames.insert(nested->name);
        }
        for (const Node* node : proto.body) writeNode(*node, "", indent + 4);
        for (const nodes::Route& route : proto.routes) writeRoute(route, indent + 4);
        protoNames = outerNames;
        written.swap(outerWritten);
        line(indent + 2, "</ProtoBody>");
        line(indent, "</ProtoDeclare>");
    }

    void writeRoute(const nodes::Route& route, int indent) {
        if (route.fromNode == nullptr || route.toNode == nullptr) return;
        line(indent, "<ROUTE" + attribute("fromNode", route.fromNode->defName()) + attribute("fromField", route.fromField) +
                         attribute("toNode", route.toNode->defName()) + attribute("toField", route.toField) + "/>");
    }

    static std::string declaration(const FieldSpec& spec) {
        return attribute("accessType", nodes::accessTypeName(spec.access)) +
               attribute("type", nodes::fieldTypeName(spec.type)) + attribute("name", spec.name);
    }

    void writeInterfaceField(const ProtoDeclaration& proto, const FieldSpec& spec, int indent) {
        const bool hasValue = spec.access == AccessType::InitializeOnly || spec.access == AccessType::InputOutput;
        if (!hasValue) {
            line(indent, "<field" + declaration(spec) + "/>");
            return;
        }
        if (!isNodeField(spec.type)) {
            FieldValue rebased;
            line(indent, "<field" + declaration(spec) +
                             attribute("value", formatFieldValue(urls.interfaceDefault(proto, spec.index, rebased),
                                                                 nodes::Encoding::X3dXml)) +
                             "/>");
            return;
        }
        const std::vector<const Node*> children = childNodes(spec.defaultValue);
        if (children.empty()) {
            line(indent, "<field" + declaration(spec) + "/>");
            return;
        }
        line(indent, "<field" + declaration(spec) + '>');
        for (const Node* child : children) writeNode(*child, "", indent + 2);
        line(indent, "</field>");
    }

    void writeScene(const nodes::Scene& scene) {
        const nodes::SceneHeader& header = scene.header();
        // A scene without an X3D version (VRML 2.0 content) is written as X3D 3.3, whose rules it
        // follows: X3D 4 changed how an RGB texture combines with diffuseColor (spec/rendering.md).
        const bool x3dVersion = header.version.starts_with("3.") || header.version.starts_with("4.");
        out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
        line(0, "<X3D" + attribute("profile", header.profile.empty() ? std::string{"Full"} : header.profile) +
                    attribute("version", x3dVersion ? header.version : std::string{"3.3"}) + '>');
        if (!header.components.empty() || !header.units.empty() || !header.meta.empty()) {
            line(2, "<head>");
            for (const auto& [name, level] : header.components)
                line(4, "<component" + attribute("name", name) + attribute("level", std::to_string(level)) + "/>");
            for (const nodes::SceneHeader::Unit& unit : header.units)
                line(4, "<unit" + attribute("category", unit.category) + attribute("name", unit.name) +
                            attribute("conversionFactor", core::shortestDecimal(unit.conversionFactor)) + "/>");
            for (const auto& [name, content] : header.meta)
                line(4, "<meta" + attribute("name", name) + attribute("content", content) + "/>");
            line(2, "</head>");
        }
        for (const auto& proto : scene.protos()) collectLinks(*proto);
        const bool empty = scene.protos().empty() && scene.roots().empty() && scene.routes().empty() &&
                           scene.imports().empty() && scene.exports().empty();
        if (empty) {
            line(2, "<Scene/>");
            line(0, "</X3D>");
            return;
        }
        line(2, "<Scene>");
        for (const auto& proto : scene.protos()) {
            writeProto(*proto, 4);
            protoNames.insert(proto->name);
        }
        for (const Node* root : scene.roots())
            if (root != nullptr) writeNode(*root, "", 4);
        for (const nodes::Import& import : scene.imports())
            line(4, "<IMPORT" + attribute("inlineDEF", import.inlineDef) + attribute("importedDEF", import.exportedName) +
                        (import.asName.empty() ? std::string{} : attribute("AS", import.asName)) + "/>");
        for (const nodes::Export& exported : scene.exports())
            line(4, "<EXPORT" + attribute("localDEF", exported.localDef) +
                        (exported.asName.empty() ? std::string{} : attribute("AS", exported.asName)) + "/>");
        for (const nodes::Route& route : scene.routes()) writeRoute(route, 4);
        line(2, "</Scene>");
        line(0, "</X3D>");
    }
};

}  // namespace

std::string writeXml(const nodes::Scene& scene, const UrlRebase& urls) {
    XmlWriter writer{urls, {}, {}, {}, {}, {}};
    writer.writeScene(scene);
    return std::move(writer.out);
}

}  // namespace bumpview::parser
