#include "parser/xml_reader.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

#include <pugixml.hpp>

#include "core/huge_pages.h"
#include "parser/lexer.h"
#include "parser/value_parser.h"

namespace bumpview::parser {

using nodes::FieldSpec;
using nodes::FieldType;

namespace {

std::string quote(std::string_view s) { return "'" + std::string{s} + "'"; }

bool isNodeField(FieldType type) { return type == FieldType::SFNode || type == FieldType::MFNode; }

/// Where a node element's node goes.
enum class Target {
    Statement,  ///< Scene or ProtoBody child: a root / body node.
    Container,  ///< Child of a node element: the field named by containerField.
    OpenField,  ///< Child of <fieldValue> or an interface <field>: the field already open.
};

class XmlReader {
public:
    XmlReader(std::string_view text, std::uint32_t fileId, SceneBuilder& builder)
        : text_{text}, file_{fileId}, builder_{builder}, sink_{builder.sink()} {}

    void read() {
        // pugixml parses a copy of the text in place (the text itself stays for locations and raw
        // attribute values). Its own copy came from malloc in 4 KiB pages, a page fault each (21 000
        // for the 87 MB grid mesh); this one is whole huge pages. Declared first: it outlives the
        // document.
        const std::size_t copyBytes = core::hugePageRoundUp(text_.size());
        const std::unique_ptr<char[], core::HugePageBlockDeleter> copy{
            static_cast<char*>(core::allocateHugePageBlock(copyBytes)), core::HugePageBlockDeleter{copyBytes}};
        std::memcpy(copy.get(), text_.data(), text_.size());
        pugi::xml_document document;
        const pugi::xml_parse_result result =
            document.load_buffer_inplace(copy.get(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
        if (!result) {
            // The document keeps what was read before the problem; that part is still used.
            sink_.error(at(static_cast<std::ptrdiff_t>(result.offset)),
                        std::string{"XML error: "} + result.description());
        }
        pugi::xml_node root = document.document_element();
        if (!root) return;
        if (std::string_view{root.name()} != "X3D") {
            sink_.error(locOf(root), "expected an <X3D> root element, found <" + std::string{root.name()} + ">");
            return;
        }
        nodes::SceneHeader& header = builder_.header();
        header.version = root.attribute("version").value();
        header.profile = root.attribute("profile").value();
        for (pugi::xml_node child = root.first_child(); child; child = child.next_sibling()) {
            if (child.type() != pugi::node_element) continue;
            const std::string_view name = child.name();
            if (name == "head") readHead(child);
            else if (name == "Scene") readStatements(child);
            else sink_.warning(locOf(child), "unexpected <" + std::string{name} + "> in <X3D>; ignored");
        }
    }

private:
    core::SourceLoc at(std::ptrdiff_t offset) const {
        const std::ptrdiff_t clamped = std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(text_.size()));
        return {file_, static_cast<std::uint32_t>(clamped)};
    }
    core::SourceLoc locOf(pugi::xml_node node) const { return at(node.offset_debug()); }

    // Raw attribute values, found by scanning the element's start tag in the source text
    // (pugixml gives element offsets only).
    struct RawAttribute {
        std::string_view name;
        std::size_t begin = 0;
        std::size_t end = 0;
    };
    std::vector<RawAttribute> scanAttributes(pugi::xml_node element) const {
        std::vector<RawAttribute> found;
        const std::ptrdiff_t offset = element.offset_debug();
        if (offset < 0) return found;
        const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
        std::size_t i = static_cast<std::size_t>(offset);
        const std::size_t n = text_.size();
        while (i < n && !isSpace(text_[i]) && text_[i] != '>' && text_[i] != '/') ++i;
        for (;;) {
            while (i < n && isSpace(text_[i])) ++i;
            if (i >= n || text_[i] == '>' || text_[i] == '/') return found;
            const std::size_t nameBegin = i;
            while (i < n && !isSpace(text_[i]) && text_[i] != '=' && text_[i] != '>') ++i;
            const std::string_view name = text_.substr(nameBegin, i - nameBegin);
            while (i < n && isSpace(text_[i])) ++i;
            if (i >= n || text_[i] != '=') return found;
            ++i;
            while (i < n && isSpace(text_[i])) ++i;
            if (i >= n || (text_[i] != '"' && text_[i] != '\'')) return found;
            const char quoteChar = text_[i++];
            const std::size_t valueEnd = text_.find(quoteChar, i);
            if (valueEnd == std::string_view::npos) return found;
            found.push_back({name, i, valueEnd});
            i = valueEnd + 1;
        }
    }

    // Parses an attribute's value as a field of `type` through the shared value parser.
    bool parseAttribute(pugi::xml_attribute attribute, const std::vector<RawAttribute>& raw, FieldType type,
                        std::string_view fieldName, nodes::FieldValue& out, pugi::xml_node element) {
        const auto it = std::find_if(raw.begin(), raw.end(),
                                     [&](const RawAttribute& r) { return r.name == attribute.name(); });
        std::string_view value;
        std::uint32_t base = 0;
        if (it != raw.end() && text_.substr(it->begin, it->end - it->begin).find('&') == std::string_view::npos) {
            value = text_.substr(it->begin, it->end - it->begin);
            base = static_cast<std::uint32_t>(it->begin);
        } else {
            // Entities (&quot; …) make the text differ from the value: parse pugixml's decoded
            // value; locations then count from the start of the raw value.
            value = attribute.value();
            base = it != raw.end() ? static_cast<std::uint32_t>(it->begin) : locOf(element).offset;
        }
        Lexer lexer{value, file_, base};
        lexer.setCommentsAllowed(false);
        lexer.setEndDescription("end of attribute");
        ValueParser parser{lexer, sink_, ValueSyntax::Xml};
        parser.setParallel(builder_.options().parallelPieceBytes, builder_.options().parseThreadCount());
        return parser.parse(type, fieldName, out);
    }

    core::SourceLoc attributeLoc(const std::vector<RawAttribute>& raw, std::string_view name, pugi::xml_node element) {
        for (const RawAttribute& r : raw)
            if (r.name == name) return at(static_cast<std::ptrdiff_t>(r.begin) - static_cast<std::ptrdiff_t>(name.size()) - 2);
        return locOf(element);
    }

    void readHead(pugi::xml_node head) {
        nodes::SceneHeader& header = builder_.header();
        for (pugi::xml_node child = head.first_child(); child; child = child.next_sibling()) {
            if (child.type() != pugi::node_element) continue;
            const std::string_view name = child.name();
            if (name == "meta") {
                header.meta.emplace_back(child.attribute("name").value(), child.attribute("content").value());
            } else if (name == "component") {
                header.components.emplace_back(child.attribute("name").value(), child.attribute("level").as_int());
            } else if (name == "unit") {
                header.units.push_back({child.attribute("category").value(), child.attribute("name").value(),
                                        child.attribute("conversionFactor").as_double(1.0)});
            } else {
                sink_.warning(locOf(child), "unexpected <" + std::string{name} + "> in <head>; ignored");
            }
        }
    }

    // Children of <Scene> and <ProtoBody>.
    void readStatements(pugi::xml_node parent) {
        for (pugi::xml_node child = parent.first_child(); child && !builder_.shouldStop(); child = child.next_sibling()) {
            if (child.type() != pugi::node_element) continue;
            if (!statement(child)) nodeElement(child, Target::Statement);
        }
    }

    // ROUTE, IMPORT, EXPORT, ProtoDeclare, ExternProtoDeclare; false for anything else.
    bool statement(pugi::xml_node element) {
        const std::string_view name = element.name();
        const core::SourceLoc loc = locOf(element);
        if (name == "ROUTE") {
            builder_.addRoute(element.attribute("fromNode").value(), element.attribute("fromField").value(),
                              element.attribute("toNode").value(), element.attribute("toField").value(), loc);
        } else if (name == "IMPORT") {
            builder_.addImport(element.attribute("inlineDEF").value(), element.attribute("importedDEF").value(),
                               element.attribute("AS").value(), loc);
        } else if (name == "EXPORT") {
            builder_.addExport(element.attribute("localDEF").value(), element.attribute("AS").value(), loc);
        } else if (name == "ProtoDeclare") {
            protoDeclare(element, false);
        } else if (name == "ExternProtoDeclare") {
            protoDeclare(element, true);
        } else {
            return false;
        }
        return true;
    }

    void protoDeclare(pugi::xml_node element, bool external) {
        const std::string_view name = element.attribute("name").value();
        if (name.empty()) {
            sink_.error(locOf(element), "<" + std::string{element.name()} + "> without a 'name'");
            return;
        }
        builder_.beginProto(name, locOf(element), external);
        pugi::xml_node interface = external ? element : element.child("ProtoInterface");
        for (pugi::xml_node field = interface.child("field"); field && !builder_.shouldStop();
             field = field.next_sibling("field"))
            interfaceField(field, external);
        if (builder_.shouldStop()) return;
        if (external) {
            const std::vector<RawAttribute> raw = scanAttributes(element);
            nodes::FieldValue urls = nodes::MFString{};
            if (pugi::xml_attribute url = element.attribute("url")) {
                if (!parseAttribute(url, raw, FieldType::MFString, "url", urls, element)) urls = nodes::MFString{};
            }
            builder_.endExternProto(std::get<nodes::MFString>(std::move(urls)), attributeLoc(raw, "url", element));
            return;
        }
        builder_.beginProtoBody();
        if (pugi::xml_node body = element.child("ProtoBody")) readStatements(body);
        if (builder_.shouldStop()) return;
        builder_.endProto();
    }

    void interfaceField(pugi::xml_node field, bool external) {
        const core::SourceLoc loc = locOf(field);
        nodes::AccessType access{};
        FieldType type{};
        const std::string_view name = field.attribute("name").value();
        if (!nodes::accessTypeFromName(field.attribute("accessType").value(), access)) {
            sink_.error(loc, "field " + quote(name) + " has no valid accessType (found " +
                                 quote(field.attribute("accessType").value()) + ")");
            return;
        }
        if (!nodes::fieldTypeFromName(field.attribute("type").value(), type)) {
            sink_.error(loc, "field " + quote(name) + " has an unknown type " + quote(field.attribute("type").value()));
            return;
        }
        if (name.empty()) {
            sink_.error(loc, "<field> without a 'name'");
            return;
        }
        const FieldSpec* spec = builder_.beginInterfaceField(access, type, name, loc);
        if (!external) fieldContent(field, *spec);
        if (builder_.shouldStop()) return;
        builder_.endField();
    }

    // The value of an open field given by a `value` attribute or by child node elements
    // (<field> in ProtoInterface, <fieldValue> in ProtoInstance).
    void fieldContent(pugi::xml_node element, const FieldSpec& spec) {
        if (isNodeField(spec.type)) {
            for (pugi::xml_node child = element.first_child(); child && !builder_.shouldStop();
                 child = child.next_sibling())
                if (child.type() == pugi::node_element) nodeElement(child, Target::OpenField);
            return;
        }
        if (pugi::xml_attribute value = element.attribute("value")) {
            nodes::FieldValue parsed;
            if (parseAttribute(value, scanAttributes(element), spec.type, spec.name, parsed, element))
                builder_.setFieldValue(std::move(parsed));
        }
    }

    void nodeElement(pugi::xml_node element, Target target) {
        const std::string_view elementName = element.name();
        const core::SourceLoc loc = locOf(element);
        const bool isInstance = elementName == "ProtoInstance";
        const std::string_view typeName = isInstance ? std::string_view{element.attribute("name").value()} : elementName;
        const std::string_view defName = element.attribute("DEF").value();
        const std::string_view useName = element.attribute("USE").value();
        if (typeName.empty()) {
            sink_.error(loc, "<ProtoInstance> without a 'name'");
            return;
        }
        if (target == Target::Container) {
            std::string_view container = element.attribute("containerField").value();
            if (container.empty())
                container = useName.empty() ? builder_.defaultContainerField(typeName)
                                            : builder_.defaultContainerFieldOfDef(useName);
            if (container.empty()) {
                // An unknown type or an undefined USE: let the builder report it, then skip the element.
                if (useName.empty()) builder_.beginNode(typeName, defName, loc);
                else builder_.useNode(useName, loc);
                return;
            }
            const bool append = std::find(seen_.back().begin(), seen_.back().end(), container) != seen_.back().end();
            if (builder_.beginField(container, loc, append) == nullptr) return;
            if (!append) seen_.back().push_back(container);
        }
        if (!useName.empty()) {
            builder_.useNode(useName, loc);
        } else if (builder_.beginNode(typeName, defName, loc)) {
            nodeContent(element, isInstance);
            if (builder_.shouldStop()) return;
            builder_.endNode();
        }
        if (target == Target::Container && !builder_.shouldStop()) builder_.endField();
    }

    void nodeContent(pugi::xml_node element, bool isInstance) {
        const std::vector<RawAttribute> raw = scanAttributes(element);
        for (pugi::xml_attribute attribute = element.first_attribute(); attribute; attribute = attribute.next_attribute()) {
            const std::string_view name = attribute.name();
            if (name == "DEF" || name == "USE" || name == "containerField" || name == "class" || name == "id" ||
                name == "style" || (isInstance && name == "name") || name.starts_with("xmlns") ||
                name.find(':') != std::string_view::npos)
                continue;
            const core::SourceLoc attributeAt = attributeLoc(raw, name, element);
            const FieldSpec* spec = builder_.beginField(name, attributeAt);
            if (spec == nullptr) continue;
            if (isNodeField(spec->type)) {
                sink_.warning(attributeAt, "field " + quote(name) + " holds nodes; give them as child elements");
            } else {
                nodes::FieldValue value;
                if (parseAttribute(attribute, raw, spec->type, spec->name, value, element))
                    builder_.setFieldValue(std::move(value));
            }
            builder_.endField();
        }
        seen_.emplace_back();
        for (pugi::xml_node child = element.first_child(); child && !builder_.shouldStop(); child = child.next_sibling()) {
            if (child.type() != pugi::node_element) continue;
            const std::string_view name = child.name();
            if (name == "IS") {
                for (pugi::xml_node connect = child.child("connect"); connect; connect = connect.next_sibling("connect")) {
                    const core::SourceLoc at = locOf(connect);
                    if (builder_.beginField(connect.attribute("nodeField").value(), at) == nullptr) continue;
                    builder_.connectIs(connect.attribute("protoField").value(), at);
                    builder_.endField();
                }
            } else if (name == "fieldValue" && isInstance) {
                const FieldSpec* spec = builder_.beginField(child.attribute("name").value(), locOf(child));
                if (spec == nullptr) continue;
                fieldContent(child, *spec);
                if (builder_.shouldStop()) break;
                builder_.endField();
            } else if (name == "field") {
                sink_.warning(locOf(child), "user-defined fields are not supported (node " +
                                                quote(element.name()) + "); declaration skipped");
            } else if (isInstance) {
                sink_.warning(locOf(child), "unexpected <" + std::string{name} + "> in <ProtoInstance>; ignored");
            } else if (!statement(child)) {
                nodeElement(child, Target::Container);
            }
        }
        seen_.pop_back();
    }

    std::string_view text_;
    std::uint32_t file_;
    SceneBuilder& builder_;
    core::DiagnosticSink& sink_;
    std::vector<std::vector<std::string_view>> seen_{1};  ///< Per open element: container fields already begun.
};

}  // namespace

void parseXml(std::string_view text, std::uint32_t fileId, SceneBuilder& builder) {
    XmlReader{text, fileId, builder}.read();
}

}  // namespace bumpview::parser
