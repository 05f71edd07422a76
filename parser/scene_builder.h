#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/diagnostics.h"
#include "core/source_file.h"
#include "nodes/scene.h"
#include "parser/load_context.h"

namespace bumpview::parser {

/// The one place that gives meaning to what the classic parser and the XML reader read:
/// DEF/USE, PROTO/EXTERNPROTO with IS and expansion, field checks and their diagnostics,
/// ROUTE/IMPORT/EXPORT. Both front ends drive it with the same calls. Internal to the
/// parser module.
class SceneBuilder {
public:
    /// `library`: when not null, the file is read for its PROTOs only (EXTERNPROTO).
    SceneBuilder(LoadContext& context, nodes::Scene& scene, std::uint32_t fileId,
                 std::vector<std::unique_ptr<nodes::ProtoDeclaration>>* library, std::uint32_t baseDepth,
                 std::vector<std::string> inlineChain);

    /// A builder for a later part of `file`'s text read on its own thread (parseClassic): the same
    /// file, nesting depth and Inline chain, with its own context (which shares `file`'s sources
    /// and options) and scene.
    SceneBuilder(const SceneBuilder& file, LoadContext& partContext, nodes::Scene& partScene);
    /// Whether a part read on its own (by a part builder, without diagnostics) can stand for the
    /// rest of the file after what this builder has read: nothing stopped it, and no PROTO or
    /// EXTERNPROTO was declared at the top (the part would not have known the type).
    bool acceptsPart() const;
    /// Takes in a part's scene and the Inlines it found (from `partContext`), after everything read
    /// so far; its DEF names are in scope for what this builder reads next.
    void absorbPart(std::unique_ptr<nodes::Scene> part, LoadContext& partContext);

    nodes::SceneHeader& header() { return library_ != nullptr ? libraryHeader_ : scene_.header(); }
    core::DiagnosticSink& sink() { return context_.sink; }
    const LoadOptions& options() const { return context_.options; }
    /// True after a fatal problem (depth limit) or when the sink asks to stop.
    bool shouldStop() const { return stopped_ || context_.sink.shouldStop(); }

    /// Starts a node of type `typeName` (a built-in type or a PROTO in scope). Returns false
    /// after a warning for an unknown type, or after the depth-limit error: the caller then
    /// skips the node's body and does not call endNode().
    bool beginNode(std::string_view typeName, std::string_view defName, core::SourceLoc loc);
    /// Puts a DEFed node into the open field (or the roots). Reports an undefined name.
    void useNode(std::string_view defName, core::SourceLoc loc);
    /// The X3D XML containerField a node of that type goes into by default; "" for an unknown type.
    std::string_view defaultContainerField(std::string_view typeName) const;
    /// Same, for the node a USE refers to; "" when undefined.
    std::string_view defaultContainerFieldOfDef(std::string_view defName) const;
    /// Opens field `name` of the current node. Returns its spec, or nullptr after a warning;
    /// the caller then skips the value. With `append`, nodes are added to an MFNode field's
    /// current value (XML children) instead of replacing it.
    const nodes::FieldSpec* beginField(std::string_view name, core::SourceLoc loc, bool append = false);
    /// Sets the open field's value. Expects: an open field of the value's type.
    void setFieldValue(nodes::FieldValue value);
    /// Links the open field of a PROTO body node to the PROTO's interface field `protoField`.
    void connectIs(std::string_view protoField, core::SourceLoc loc);
    void endField();
    void endNode();

    /// PROTO: beginProto, then interface fields (beginInterfaceField ... endField), then
    /// beginProtoBody, body nodes, endProto. EXTERNPROTO: beginProto(external), interface
    /// fields, endExternProto.
    void beginProto(std::string_view name, core::SourceLoc loc, bool external);
    /// Declares an interface field; the value (if any) follows as for beginField().
    /// Returns nullptr after an error (the caller skips the value).
    const nodes::FieldSpec* beginInterfaceField(nodes::AccessType access, nodes::FieldType type,
                                                std::string_view name, core::SourceLoc loc);
    void beginProtoBody();
    void endProto();
    void endExternProto(nodes::MFString urls, core::SourceLoc urlLoc);

    void addRoute(std::string_view fromDef, std::string_view fromField, std::string_view toDef,
                  std::string_view toField, core::SourceLoc loc);
    void addImport(std::string_view inlineDef, std::string_view exportedName, std::string_view asName,
                   core::SourceLoc loc);
    void addExport(std::string_view localDef, std::string_view asName, core::SourceLoc loc);

private:
    enum class FrameKind : std::uint8_t { Root, Node, ProtoInterface, ProtoBody };
    struct Frame {
        FrameKind kind = FrameKind::Root;
        nodes::Node* node = nullptr;
        const nodes::FieldSpec* field = nullptr;
        nodes::ProtoDeclaration* proto = nullptr;
        /// Node: the unresolved EXTERNPROTO whose built-in type it is (its interface limits the fields).
        const nodes::ProtoDeclaration* boundExtern = nullptr;
        /// ProtoInterface: the field being declared, while it is open. Not inline: every node
        /// pushes a frame, and few frames declare a field.
        std::unique_ptr<nodes::FieldSpec> pending;
        core::SourceLoc fieldLoc;
        /// ProtoInterface: NodeType::kMaxFields were declared (reported once, the rest ignored).
        bool interfaceFull = false;
    };
    struct Scope {
        nodes::ProtoDeclaration* proto = nullptr;  ///< The PROTO whose body this is; nullptr for the file.
        std::unordered_map<std::string, nodes::Node*> defs;
        std::unordered_map<std::string, const nodes::ProtoDeclaration*> protos;
    };

    const nodes::ProtoDeclaration* findProto(std::string_view name) const;
    nodes::Node* findDef(std::string_view name) const;
    void attach(nodes::Node& node, core::SourceLoc loc);
    /// Inline or a type derived from it (KambiInline, InlineLoadControl): loaded after the file.
    bool isInline(const nodes::NodeType& type) const;
    bool checkFits(const nodes::Node& node, const nodes::FieldSpec& field, std::string_view owner,
                   core::SourceLoc loc);
    void registerProto(std::unique_ptr<nodes::ProtoDeclaration> proto);
    void expand(nodes::Node& instance);
    nodes::Node* copyNode(const nodes::Node& source, std::unordered_map<const nodes::Node*, nodes::Node*>& copies,
                          std::vector<nodes::Node*>& nestedInstances);
    bool routeFieldExists(const nodes::Node& node, std::string_view field, core::SourceLoc loc);
    void resolveExternProto(nodes::ProtoDeclaration& proto, core::SourceLoc urlLoc);

    LoadContext& context_;
    nodes::Scene& scene_;
    std::uint32_t fileId_;
    std::vector<std::unique_ptr<nodes::ProtoDeclaration>>* library_;
    std::uint32_t baseDepth_;
    std::vector<std::string> inlineChain_;
    nodes::SceneHeader libraryHeader_;
    std::vector<Frame> frames_;
    std::vector<Scope> scopes_;
    std::vector<std::unique_ptr<nodes::ProtoDeclaration>> protosInProgress_;
    const nodes::NodeType* inlineType_;
    /// How many fields the last ended node of a type stored, so the next one of that type
    /// reserves them at once; a direct-mapped cache by type address (a collision only costs
    /// a regrowth).
    struct FieldCountHint {
        const nodes::NodeType* type = nullptr;
        std::size_t count = 0;
    };
    static constexpr int kFieldCountHintBits = 6;
    static std::size_t hintSlot(const nodes::NodeType& type);
    std::array<FieldCountHint, std::size_t{1} << kFieldCountHintBits> fieldCountHints_{};
    /// type.fitsInto(field.allowedTypes), through a direct-mapped cache.
    bool fits(const nodes::NodeType& type, const nodes::FieldSpec& field);
    struct FitCacheEntry {
        const nodes::NodeType* type = nullptr;
        const nodes::FieldSpec* field = nullptr;
        bool fits = false;
    };
    static constexpr int kFitCacheBits = 6;
    std::array<FitCacheEntry, std::size_t{1} << kFitCacheBits> fitCache_{};
    bool stopped_ = false;
};

}  // namespace bumpview::parser
