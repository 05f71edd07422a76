#include "parser/scene_builder.h"

#include <algorithm>
#include <vector>

#include "core/assert.h"
#include "parser/writer.h"

namespace bumpview::parser {

using nodes::FieldSpec;
using nodes::FieldType;
using nodes::FieldValue;
using nodes::Node;
using nodes::NodeRegistry;
using nodes::NodeType;
using nodes::ProtoDeclaration;

namespace {
std::string quote(std::string_view s) { return "'" + std::string{s} + "'"; }

std::string didYouMean(std::string_view name, const std::vector<std::string_view>& candidates) {
    const std::string match = core::closestMatch(name, candidates);
    return match.empty() ? std::string{} : "; did you mean '" + match + "'?";
}

bool isNodeField(FieldType type) { return type == FieldType::SFNode || type == FieldType::MFNode; }

// VRML 2.0 names that X3D renamed (ISO/IEC 14772-1 §6.46 Switch.choice, §6.26 LOD.level).
// Castle accepts them in X3D files too, and the corpus relies on that.
/// VRML 2.0 spellings of renamed X3D fields (Switch.choice, LOD.level, Collision.collide), from
/// the one alias table the writer also uses.
const FieldSpec* findVrml97Alias(const NodeType& type, std::string_view name) {
    const std::string_view x3dName = x3dFieldNameFromVrml2(type.name(), name);
    return x3dName != name ? type.findField(x3dName) : nullptr;
}
}  // namespace

SceneBuilder::SceneBuilder(LoadContext& context, nodes::Scene& scene, std::uint32_t fileId,
                           std::vector<std::unique_ptr<ProtoDeclaration>>* library, std::uint32_t baseDepth,
                           std::vector<std::string> inlineChain)
    : context_{context},
      scene_{scene},
      fileId_{fileId},
      library_{library},
      baseDepth_{baseDepth},
      inlineChain_{std::move(inlineChain)},
      inlineType_{NodeRegistry::standard().find("Inline")} {
    frames_.reserve(64);
    frames_.push_back(Frame{});
    scopes_.emplace_back();
}

SceneBuilder::SceneBuilder(const SceneBuilder& file, LoadContext& partContext, nodes::Scene& partScene)
    : SceneBuilder{partContext, partScene, file.fileId_, nullptr, file.baseDepth_, file.inlineChain_} {}

bool SceneBuilder::acceptsPart() const {
    return !shouldStop() && library_ == nullptr && frames_.size() == 1 && scopes_.size() == 1 &&
           scopes_.front().protos.empty();
}

void SceneBuilder::absorbPart(std::unique_ptr<nodes::Scene> part, LoadContext& partContext) {
    BUMPVIEW_ASSERT(acceptsPart(), "parser::SceneBuilder::absorbPart(): the file's parse cannot take a part");
    for (const auto& [name, node] : part->defs()) scopes_.front().defs[name] = node;
    for (PendingInline& pending : partContext.pendingInlines) {
        pending.owner = &scene_;
        context_.pendingInlines.push_back(std::move(pending));
    }
    partContext.pendingInlines.clear();
    scene_.absorb(std::move(part));
}

const ProtoDeclaration* SceneBuilder::findProto(std::string_view name) const {
    for (auto scope = scopes_.rbegin(); scope != scopes_.rend(); ++scope) {
        if (scope->protos.empty()) continue;
        const auto it = scope->protos.find(std::string{name});
        if (it != scope->protos.end()) return it->second;
    }
    return nullptr;
}

Node* SceneBuilder::findDef(std::string_view name) const {
    // PROTO bodies have their own DEF namespace (ISO/IEC 19775-1 §4.4.4.3): look in the innermost scope only.
    const auto& defs = scopes_.back().defs;
    const auto it = defs.find(std::string{name});
    return it == defs.end() ? nullptr : it->second;
}

bool SceneBuilder::beginNode(std::string_view typeName, std::string_view defName, core::SourceLoc loc) {
    if (shouldStop()) return false;
    if (baseDepth_ + frames_.size() > context_.options.maxNestingDepth) {
        context_.sink.error(loc, "nesting deeper than the limit of " +
                                     std::to_string(context_.options.maxNestingDepth) + " levels");
        stopped_ = true;
        return false;
    }
    const ProtoDeclaration* proto = findProto(typeName);
    const ProtoDeclaration* boundExtern = nullptr;
    const NodeType* type = nullptr;
    if (proto != nullptr) {
        type = proto->type.get();
        if (proto->builtin != nullptr) {
            // A node of the built-in type; its fields are still checked against the interface (beginField).
            type = proto->builtin;
            boundExtern = proto;
            proto = nullptr;
        }
    } else {
        type = NodeRegistry::standard().find(typeName);
        if (type == nullptr || type->isAbstract()) {
            std::vector<std::string_view> candidates = NodeRegistry::standard().concreteNames();
            for (const Scope& scope : scopes_)
                for (const auto& entry : scope.protos) candidates.push_back(entry.first);
            context_.sink.warning(loc, "unknown node type " + quote(typeName) + didYouMean(typeName, candidates));
            return false;
        }
    }
    Node& node = scene_.createNode(*type, loc);
    FieldCountHint& hint = fieldCountHints_[hintSlot(*type)];
    if (hint.type == type) node.reserveFields(hint.count);
    if (proto != nullptr) node.setProto(proto);
    if (!defName.empty()) {
        node.setDefName(std::string{defName});
        scopes_.back().defs[node.defName()] = &node;
        if (scopes_.size() == 1 && library_ == nullptr) scene_.define(node.defName(), &node);
    }
    Frame& frame = frames_.emplace_back();
    frame.kind = FrameKind::Node;
    frame.node = &node;
    frame.boundExtern = boundExtern;
    return true;
}

void SceneBuilder::useNode(std::string_view defName, core::SourceLoc loc) {
    if (shouldStop()) return;
    Node* node = findDef(defName);
    if (node == nullptr) {
        context_.sink.error(loc, "USE of undefined node " + quote(defName));
        return;
    }
    for (const Frame& frame : frames_) {
        if (frame.node == node) {
            context_.sink.error(loc, "node " + quote(defName) + " is USEd inside its own definition");
            context_.sink.note(node->loc(), quote(defName) + " is defined here");
            return;
        }
    }
    attach(*node, loc);
}

std::string_view SceneBuilder::defaultContainerField(std::string_view typeName) const {
    if (findProto(typeName) != nullptr) return "children";
    const NodeType* type = NodeRegistry::standard().find(typeName);
    if (type == nullptr || type->isAbstract()) return {};
    return type->containerField().empty() ? std::string_view{"children"} : std::string_view{type->containerField()};
}

std::string_view SceneBuilder::defaultContainerFieldOfDef(std::string_view defName) const {
    const Node* node = findDef(defName);
    if (node == nullptr) return {};
    return node->type().containerField().empty() ? std::string_view{"children"}
                                                 : std::string_view{node->type().containerField()};
}

const FieldSpec* SceneBuilder::beginField(std::string_view name, core::SourceLoc loc, bool append) {
    Frame& frame = frames_.back();
    BUMPVIEW_ASSERT(frame.kind == FrameKind::Node, "parser::SceneBuilder::beginField(): no open node");
    Node& node = *frame.node;
    // An EXTERNPROTO bound to a built-in type accepts only the fields its interface declares.
    const NodeType& accepted = frame.boundExtern != nullptr ? *frame.boundExtern->type : node.type();
    const FieldSpec* spec = accepted.findField(name);
    if (spec == nullptr) spec = findVrml97Alias(accepted, name);
    if (spec == nullptr) {
        const std::string owner = frame.boundExtern != nullptr ? "EXTERNPROTO " : "node ";
        context_.sink.warning(loc, "field " + quote(name) + " does not exist in " + owner + quote(accepted.name()) +
                                       didYouMean(name, accepted.fieldNames()));
        return nullptr;
    }
    if (frame.boundExtern != nullptr) {
        const FieldSpec* own = node.type().findField(spec->name);
        if (own == nullptr || own->type != spec->type) {
            context_.sink.warning(loc, "field " + quote(name) + " of EXTERNPROTO " + quote(accepted.name()) +
                                           " does not match the built-in node; ignored");
            return nullptr;
        }
        spec = own;
    }
    if (spec->type == FieldType::MFNode && !append) std::get<nodes::MFNode>(node.value(spec->index)).clear();
    frame.field = spec;
    frame.fieldLoc = loc;
    return spec;
}

void SceneBuilder::setFieldValue(FieldValue value) {
    Frame& frame = frames_.back();
    if (frame.kind == FrameKind::ProtoInterface) {
        BUMPVIEW_ASSERT(frame.pending != nullptr && value.index() == static_cast<std::size_t>(frame.pending->type),
                        "parser::SceneBuilder::setFieldValue(): value does not match the interface field");
        frame.pending->defaultValue = std::move(value);
        return;
    }
    BUMPVIEW_ASSERT(frame.kind == FrameKind::Node && frame.field != nullptr &&
                        value.index() == static_cast<std::size_t>(frame.field->type),
                    "parser::SceneBuilder::setFieldValue(): value does not match the open field");
    frame.node->setValue(frame.field->index, std::move(value));
}

void SceneBuilder::connectIs(std::string_view protoField, core::SourceLoc loc) {
    Frame& frame = frames_.back();
    BUMPVIEW_ASSERT(frame.kind == FrameKind::Node && frame.field != nullptr,
                    "parser::SceneBuilder::connectIs(): no open field");
    ProtoDeclaration* proto = scopes_.back().proto;
    if (proto == nullptr) {
        context_.sink.error(loc, "'IS' is only allowed inside a PROTO body");
        return;
    }
    const FieldSpec* interfaceField = proto->type->findField(protoField);
    if (interfaceField == nullptr) {
        context_.sink.error(loc, "PROTO " + quote(proto->name) + " has no field " + quote(protoField) +
                                     didYouMean(protoField, proto->type->fieldNames()));
        return;
    }
    if (interfaceField->type != frame.field->type) {
        context_.sink.error(loc, "cannot connect field " + quote(frame.field->name) + " (" +
                                     std::string{nodes::fieldTypeName(frame.field->type)} + ") to PROTO field " +
                                     quote(protoField) + " (" +
                                     std::string{nodes::fieldTypeName(interfaceField->type)} + ")");
        return;
    }
    proto->links.push_back({frame.node, frame.field->index, interfaceField->index});
}

void SceneBuilder::endField() {
    Frame& frame = frames_.back();
    if (frame.kind == FrameKind::Node) {
        frame.field = nullptr;
        return;
    }
    BUMPVIEW_ASSERT(frame.kind == FrameKind::ProtoInterface && frame.pending != nullptr,
                    "parser::SceneBuilder::endField(): no open field");
    const std::unique_ptr<FieldSpec> spec = std::move(frame.pending);
    NodeType& type = *frame.proto->type;
    if (type.findField(spec->name) != nullptr) {
        context_.sink.error(frame.fieldLoc, "field " + quote(spec->name) + " is declared twice in PROTO " +
                                                quote(frame.proto->name));
        return;
    }
    if (type.fields().size() == NodeType::kMaxFields) {
        if (!frame.interfaceFull)
            context_.sink.error(frame.fieldLoc, "PROTO " + quote(frame.proto->name) + " declares more than the limit of " +
                                                    std::to_string(NodeType::kMaxFields) + " fields; " +
                                                    quote(spec->name) + " and the fields after it are ignored");
        frame.interfaceFull = true;
        return;
    }
    type.addField(std::move(*spec));
}

namespace {
// Fibonacci hashing of an address: the top `bits` bits of the product are well mixed.
std::size_t addressSlot(const void* p, int bits) {
    return static_cast<std::size_t>((reinterpret_cast<std::uintptr_t>(p) * 0x9E3779B97F4A7C15ull) >> (64 - bits));
}
}  // namespace

std::size_t SceneBuilder::hintSlot(const nodes::NodeType& type) { return addressSlot(&type, kFieldCountHintBits); }

bool SceneBuilder::fits(const NodeType& type, const FieldSpec& field) {
    // fitsInto() walks the type's ancestors and interfaces by name; a world puts the same few
    // types into the same few fields, so the answers are cached. Only fields with a type list
    // get here, and only the built-in types have those: immutable specs that live as long as
    // the program, so an address never comes to mean another field (a PROTO's pending
    // interface field, whose address is reused, accepts every node).
    if (field.allowedTypes.empty()) return true;
    const auto key = reinterpret_cast<std::uintptr_t>(&type) ^ (reinterpret_cast<std::uintptr_t>(&field) * 31);
    FitCacheEntry& entry = fitCache_[addressSlot(reinterpret_cast<const void*>(key), kFitCacheBits)];
    if (entry.type != &type || entry.field != &field) entry = {&type, &field, type.fitsInto(field.allowedTypes)};
    return entry.fits;
}

bool SceneBuilder::isInline(const nodes::NodeType& type) const {
    for (const nodes::NodeType* t = &type; t != nullptr; t = t->parent())
        if (t == inlineType_) return true;
    return false;
}

void SceneBuilder::endNode() {
    BUMPVIEW_ASSERT(frames_.back().kind == FrameKind::Node, "parser::SceneBuilder::endNode(): no open node");
    Node& node = *frames_.back().node;
    frames_.pop_back();
    fieldCountHints_[hintSlot(node.type())] = {&node.type(), node.storedFieldCount()};
    if (node.proto() != nullptr) expand(node);
    if (isInline(node.type())) context_.pendingInlines.push_back({&node, &scene_, inlineChain_});
    attach(node, node.loc());
}

bool SceneBuilder::checkFits(const Node& node, const FieldSpec& field, std::string_view owner, core::SourceLoc loc) {
    if (!isNodeField(field.type)) {
        context_.sink.warning(loc, "field " + quote(field.name) + " of " + quote(owner) + " does not hold nodes (" +
                                       std::string{nodes::fieldTypeName(field.type)} + "); node " +
                                       quote(node.type().name()) + " dropped");
        return false;
    }
    const Node* effective = node.effective();
    if (effective == nullptr || fits(effective->type(), field)) return true;
    std::string expected = field.allowedTypes;
    for (std::size_t at = expected.find(' '); at != std::string::npos; at = expected.find(' ', at + 4))
        expected.replace(at, 1, " or ");
    context_.sink.warning(loc, "node " + quote(node.type().name()) + " cannot be used in field " + quote(field.name) +
                                   " of " + quote(owner) + " (expected " + expected + "); dropped");
    return false;
}

void SceneBuilder::attach(Node& node, core::SourceLoc loc) {
    Frame& parent = frames_.back();
    switch (parent.kind) {
        case FrameKind::Root:
            if (library_ == nullptr) scene_.roots().push_back(&node);
            return;
        case FrameKind::ProtoBody:
            parent.proto->body.push_back(&node);
            return;
        case FrameKind::ProtoInterface: {
            BUMPVIEW_ASSERT(parent.pending != nullptr, "parser::SceneBuilder: node outside an interface field");
            FieldSpec& spec = *parent.pending;
            if (!checkFits(node, spec, parent.proto->name, loc)) return;
            if (spec.type == FieldType::SFNode) spec.defaultValue = nodes::SFNode{&node};
            else std::get<nodes::MFNode>(spec.defaultValue).push_back(&node);
            return;
        }
        case FrameKind::Node: {
            BUMPVIEW_ASSERT(parent.field != nullptr, "parser::SceneBuilder: node outside a field");
            const FieldSpec& spec = *parent.field;
            if (!checkFits(node, spec, parent.node->type().name(), loc)) return;
            FieldValue& value = parent.node->value(spec.index);
            if (spec.type == FieldType::SFNode) value = nodes::SFNode{&node};
            else std::get<nodes::MFNode>(value).push_back(&node);
            parent.node->markSet(spec.index);
            return;
        }
    }
}

void SceneBuilder::beginProto(std::string_view name, core::SourceLoc loc, bool external) {
    auto proto = std::make_unique<ProtoDeclaration>();
    proto->name = std::string{name};
    proto->external = external;
    proto->loc = loc;
    proto->type = std::make_unique<NodeType>(std::string{name}, nullptr, "", "children", false);
    Frame& frame = frames_.emplace_back();
    frame.kind = FrameKind::ProtoInterface;
    frame.proto = proto.get();
    protosInProgress_.push_back(std::move(proto));
}

const FieldSpec* SceneBuilder::beginInterfaceField(nodes::AccessType access, FieldType type, std::string_view name,
                                                   core::SourceLoc loc) {
    Frame& frame = frames_.back();
    BUMPVIEW_ASSERT(frame.kind == FrameKind::ProtoInterface && frame.pending == nullptr,
                    "parser::SceneBuilder::beginInterfaceField(): not in a PROTO interface");
    frame.pending =
        std::make_unique<FieldSpec>(FieldSpec{std::string{name}, type, access, nodes::defaultFieldValue(type), "", 0});
    frame.fieldLoc = loc;
    return frame.pending.get();
}

void SceneBuilder::beginProtoBody() {
    BUMPVIEW_ASSERT(frames_.back().kind == FrameKind::ProtoInterface,
                    "parser::SceneBuilder::beginProtoBody(): not after a PROTO interface");
    ProtoDeclaration* proto = frames_.back().proto;
    Frame& frame = frames_.emplace_back();
    frame.kind = FrameKind::ProtoBody;
    frame.proto = proto;
    scopes_.emplace_back().proto = proto;
}

void SceneBuilder::registerProto(std::unique_ptr<ProtoDeclaration> proto) {
    // Registered only now, so a PROTO cannot instantiate itself (which would expand forever).
    Scope& scope = scopes_.back();
    scope.protos[proto->name] = proto.get();
    if (scope.proto != nullptr) scope.proto->nested.push_back(std::move(proto));
    else if (library_ != nullptr) library_->push_back(std::move(proto));
    else scene_.protos().push_back(std::move(proto));
}

void SceneBuilder::endProto() {
    BUMPVIEW_ASSERT(frames_.back().kind == FrameKind::ProtoBody, "parser::SceneBuilder::endProto(): no PROTO body");
    frames_.pop_back();
    frames_.pop_back();
    scopes_.pop_back();
    std::unique_ptr<ProtoDeclaration> proto = std::move(protosInProgress_.back());
    protosInProgress_.pop_back();
    registerProto(std::move(proto));
}

void SceneBuilder::endExternProto(nodes::MFString urls, core::SourceLoc urlLoc) {
    BUMPVIEW_ASSERT(frames_.back().kind == FrameKind::ProtoInterface,
                    "parser::SceneBuilder::endExternProto(): no EXTERNPROTO interface");
    frames_.pop_back();
    std::unique_ptr<ProtoDeclaration> proto = std::move(protosInProgress_.back());
    protosInProgress_.pop_back();
    proto->urls = std::move(urls);
    resolveExternProto(*proto, urlLoc);
    registerProto(std::move(proto));
}

void SceneBuilder::resolveExternProto(ProtoDeclaration& proto, core::SourceLoc urlLoc) {
    const std::string& here = context_.sources.file(fileId_).path();
    // Network URLs are reported only when no built-in type stands in: Castle's worlds list a
    // fallback URL for browsers that lack the node, and the built-in node is what they intend.
    std::vector<const std::string*> networkUrls;
    for (const std::string& url : proto.urls) {
        if (url.empty()) continue;
        if (isNetworkUrl(url)) {
            networkUrls.push_back(&url);
            continue;
        }
        const std::size_t hash = url.find('#');
        const std::string fragment = hash == std::string::npos ? std::string{} : url.substr(hash + 1);
        const std::string path = resolveLocalUrl(here, url.substr(0, hash));
        if (path.empty()) continue;
        const auto* protos = loadLibrary(context_, path, scene_, proto.nested, urlLoc,
                                         baseDepth_ + static_cast<std::uint32_t>(frames_.size()), inlineChain_);
        if (protos == nullptr) continue;
        for (const ProtoDeclaration* candidate : *protos) {
            if (fragment.empty() ? candidate == protos->front() : candidate->name == fragment) {
                proto.resolved = candidate;
                return;
            }
        }
        context_.sink.warning(urlLoc, quote(url) + " does not declare PROTO " +
                                          quote(fragment.empty() ? proto.name : fragment));
    }
    // No URL gave the PROTO: as browsers do for urn:web3d / urn:castle-engine extensions
    // (KambiAppearance), a built-in node type of that name stands in (spec/extension.md 1.2).
    const NodeType* builtin = NodeRegistry::standard().find(proto.name);
    if (builtin == nullptr || builtin->isAbstract()) {
        for (const std::string* url : networkUrls)
            context_.sink.warning(urlLoc, "network URLs are not supported: " + quote(*url));
        context_.sink.warning(proto.loc, "EXTERNPROTO " + quote(proto.name) +
                                             " could not be resolved from any of its URLs; its instances stay empty");
        return;
    }
    proto.builtin = builtin;
    context_.sink.warning(proto.loc, "EXTERNPROTO " + quote(proto.name) +
                                         " could not be resolved from any of its URLs; using the built-in node " +
                                         quote(proto.name));
    for (const FieldSpec& field : proto.type->fields()) {
        const FieldSpec* own = builtin->findField(field.name);
        if (own != nullptr && own->type == field.type) continue;
        context_.sink.warning(proto.loc, "EXTERNPROTO " + quote(proto.name) + " field " + quote(field.name) + " (" +
                                             std::string(fieldTypeName(field.type)) +
                                             ") does not match the built-in node, which has " +
                                             (own == nullptr ? std::string("no such field")
                                                             : std::string(fieldTypeName(own->type))) +
                                             "; instances ignore it");
    }
}

void SceneBuilder::expand(Node& instance) {
    // Iterative, so PROTOs used inside PROTOs cannot exhaust the stack.
    std::vector<Node*> work{&instance};
    std::unordered_map<const Node*, Node*> copies;
    std::vector<Node*> nested;
    while (!work.empty()) {
        Node& current = *work.back();
        work.pop_back();
        const ProtoDeclaration* declaration = current.proto();
        const ProtoDeclaration* source = declaration->external ? declaration->resolved : declaration;
        if (source == nullptr) continue;
        current.expansion().clear();
        copies.clear();
        nested.clear();
        for (const Node* bodyNode : source->body) {
            Node* copy = copyNode(*bodyNode, copies, nested);
            if (copy == nullptr) break;
            current.expansion().push_back(copy);
        }
        for (const ProtoDeclaration::IsLink& link : source->links) {
            const auto it = copies.find(link.node);
            if (it == copies.end()) continue;
            const FieldSpec& interfaceField = source->type->fields()[link.protoField];
            const FieldValue* argument = &interfaceField.defaultValue;
            if (declaration == source) {
                argument = &current.value(link.protoField);
            } else {
                // An EXTERNPROTO instance: match the resolved PROTO's fields by name.
                const int index = current.type().fieldIndex(interfaceField.name);
                if (index >= 0 && current.isSet(static_cast<std::size_t>(index)) &&
                    current.value(static_cast<std::size_t>(index)).index() == interfaceField.defaultValue.index())
                    argument = &current.value(static_cast<std::size_t>(index));
            }
            it->second->setValue(link.nodeField, *argument);
        }
        work.insert(work.end(), nested.begin(), nested.end());
    }
}

Node* SceneBuilder::copyNode(const Node& source, std::unordered_map<const Node*, Node*>& copies,
                             std::vector<Node*>& nestedInstances) {
    if (const auto it = copies.find(&source); it != copies.end()) return it->second;
    if (context_.expandedNodes >= context_.options.maxProtoExpansionNodes) {
        if (!context_.expansionLimitReported) {
            context_.sink.error(source.loc(), "PROTO expansion exceeds the limit of " +
                                                  std::to_string(context_.options.maxProtoExpansionNodes) + " nodes");
            context_.expansionLimitReported = true;
        }
        return nullptr;
    }
    ++context_.expandedNodes;
    Node& copy = scene_.createNode(source.type(), source.loc());
    copies.emplace(&source, &copy);
    copy.setDefName(source.defName());
    copy.setProto(source.proto());
    copy.reserveFields(source.storedFieldCount());
    const std::size_t fieldCount = source.type().fields().size();
    for (std::size_t i = 0; i < fieldCount; ++i) {
        if (!source.isSet(i)) continue;  // unset fields read the type's default in the copy too
        const FieldValue& value = source.value(i);
        if (const auto* single = std::get_if<nodes::SFNode>(&value)) {
            copy.value(i) = nodes::SFNode{*single != nullptr ? copyNode(**single, copies, nestedInstances) : nullptr};
        } else if (const auto* multiple = std::get_if<nodes::MFNode>(&value)) {
            nodes::MFNode children;
            children.reserve(multiple->size());
            for (const Node* child : *multiple)
                if (Node* c = copyNode(*child, copies, nestedInstances)) children.push_back(c);
            copy.value(i) = std::move(children);
        } else {
            copy.value(i) = value;
        }
        copy.markSet(i);
    }
    if (copy.proto() != nullptr) nestedInstances.push_back(&copy);
    if (isInline(copy.type())) context_.pendingInlines.push_back({&copy, &scene_, inlineChain_});
    return &copy;
}

bool SceneBuilder::routeFieldExists(const Node& node, std::string_view field, core::SourceLoc loc) {
    const NodeType& type = node.type();
    if (type.findField(field) != nullptr) return true;
    // inputOutput fields are also reachable as set_<name> and <name>_changed (§4.4.2.2).
    if (field.starts_with("set_") && type.findField(field.substr(4)) != nullptr) return true;
    if (field.ends_with("_changed") && type.findField(field.substr(0, field.size() - 8)) != nullptr) return true;
    // Suggest with the same set_/_changed decoration the file used.
    std::string_view prefix, suffix, core = field;
    if (core.starts_with("set_")) prefix = "set_", core.remove_prefix(4);
    else if (core.ends_with("_changed")) suffix = "_changed", core.remove_suffix(8);
    const std::string match = core::closestMatch(core, type.fieldNames());
    context_.sink.warning(loc, "ROUTE refers to field " + quote(field) + " which does not exist in node " +
                                   quote(type.name()) +
                                   (match.empty() ? std::string{}
                                                  : "; did you mean '" + std::string{prefix} + match +
                                                        std::string{suffix} + "'?") +
                                   "; route dropped");
    return false;
}

void SceneBuilder::addRoute(std::string_view fromDef, std::string_view fromField, std::string_view toDef,
                            std::string_view toField, core::SourceLoc loc) {
    Node* from = findDef(fromDef);
    Node* to = findDef(toDef);
    if (from == nullptr) context_.sink.error(loc, "ROUTE from undefined node " + quote(fromDef));
    if (to == nullptr) context_.sink.error(loc, "ROUTE to undefined node " + quote(toDef));
    if (from == nullptr || to == nullptr) return;
    if (!routeFieldExists(*from, fromField, loc) || !routeFieldExists(*to, toField, loc)) return;
    nodes::Route route{from, std::string{fromField}, to, std::string{toField}, loc};
    if (nodes::ProtoDeclaration* proto = scopes_.back().proto) {
        proto->routes.push_back(std::move(route));
        return;
    }
    if (library_ != nullptr) return;
    scene_.routes().push_back(std::move(route));
}

void SceneBuilder::addImport(std::string_view inlineDef, std::string_view exportedName, std::string_view asName,
                             core::SourceLoc loc) {
    if (scopes_.size() > 1 || library_ != nullptr) return;
    scene_.imports().push_back({std::string{inlineDef}, std::string{exportedName}, std::string{asName}, loc});
}

void SceneBuilder::addExport(std::string_view localDef, std::string_view asName, core::SourceLoc loc) {
    if (findDef(localDef) == nullptr) {
        context_.sink.error(loc, "EXPORT of undefined node " + quote(localDef));
        return;
    }
    if (scopes_.size() > 1 || library_ != nullptr) return;
    scene_.exports().push_back({std::string{localDef}, std::string{asName}, loc});
}

}  // namespace bumpview::parser
