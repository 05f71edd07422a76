#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <memory_resource>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/huge_pages.h"
#include "core/source_file.h"
#include "nodes/field_types.h"
#include "nodes/node.h"
#include "nodes/node_type.h"

namespace bumpview::nodes {

/// Which encoding a scene was read from (and how a writer will write it by default).
enum class Encoding : std::uint8_t { Vrml2, X3dClassic, X3dXml };

/// PROTO or EXTERNPROTO declaration. The body nodes belong to the Scene but are
/// not roots; instances are expanded copies. The declaration is kept for writing.
struct Route {
    Node* fromNode = nullptr;
    std::string fromField;
    Node* toNode = nullptr;
    std::string toField;
    core::SourceLoc loc;
};

struct ProtoDeclaration {
    /// `IS` link: body node field <- interface field.
    struct IsLink {
        Node* node = nullptr;
        std::uint16_t nodeField = 0;
        std::uint16_t protoField = 0;
    };
    std::string name;
    bool external = false;
    MFString urls;                    ///< EXTERNPROTO only.
    std::unique_ptr<NodeType> type;   ///< The interface, as a node type.
    MFNode body;                      ///< PROTO only.
    std::vector<IsLink> links;
    /// PROTO only: the ROUTEs of the body, between body nodes, kept for writing. Expansions
    /// do not copy them: bumpview has no event runtime that would use them.
    std::vector<Route> routes;
    std::vector<std::unique_ptr<ProtoDeclaration>> nested;  ///< PROTOs declared inside the body.
    /// EXTERNPROTO: the PROTO its URL resolved to, or nullptr.
    const ProtoDeclaration* resolved = nullptr;
    /// EXTERNPROTO that no URL resolved: the built-in node type of the same name when it has
    /// every interface field with the same type (its instances are nodes of that type), else nullptr.
    const NodeType* builtin = nullptr;
    core::SourceLoc loc;
};

/// For a URL field (FieldSpec::isUrl) of `node`, the node whose file its relative URLs are
/// resolved against: `node` itself, or for a field of a PROTO instance the body node that the
/// field reaches through IS (through nested instances, and in the resolved PROTO of an
/// EXTERNPROTO): the loader gives the value to that node's copy in the expansion, which keeps
/// the body node's location. nullptr when the field holds no URLs.
const Node* urlFieldOwner(const Node& node, std::size_t index);
/// The same for field `index` of a PROTO or EXTERNPROTO interface (its default and the values
/// of its instances). nullptr also for an EXTERNPROTO that no URL resolved.
const Node* urlFieldOwner(const ProtoDeclaration& proto, std::size_t index);

struct Import {
    std::string inlineDef;
    std::string exportedName;
    std::string asName;  ///< Empty when no AS.
    core::SourceLoc loc;
};

struct Export {
    std::string localDef;
    std::string asName;  ///< Empty when no AS.
    core::SourceLoc loc;
};

/// Header and statements that are not nodes.
struct SceneHeader {
    Encoding encoding = Encoding::X3dClassic;
    std::string version;  ///< "2.0", "3.3", "4.0", …
    std::string profile;  ///< Empty for VRML 2.0.
    std::vector<std::pair<std::string, std::int32_t>> components;
    std::vector<std::pair<std::string, std::string>> meta;
    struct Unit {
        std::string category;
        std::string name;
        double conversionFactor = 1.0;
    };
    std::vector<Unit> units;
};

/// One loaded file: header, nodes, prototypes, routes, and the scenes of its Inlines.
/// Owns every node it holds; node pointers stay valid for its lifetime.
class Scene {
public:
    Scene() = default;
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;
    ~Scene();

    /// A new node with default field values, owned by this scene.
    Node& createNode(const NodeType& type, core::SourceLoc loc);
    std::size_t nodeCount() const { return nodeCount_; }

    SceneHeader& header() { return header_; }
    const SceneHeader& header() const { return header_; }
    MFNode& roots() { return roots_; }
    const MFNode& roots() const { return roots_; }
    std::vector<std::unique_ptr<ProtoDeclaration>>& protos() { return protos_; }
    const std::vector<std::unique_ptr<ProtoDeclaration>>& protos() const { return protos_; }
    std::vector<Route>& routes() { return routes_; }
    const std::vector<Route>& routes() const { return routes_; }
    std::vector<Import>& imports() { return imports_; }
    const std::vector<Import>& imports() const { return imports_; }
    std::vector<Export>& exports() { return exports_; }
    const std::vector<Export>& exports() const { return exports_; }

    /// The file-level DEF table (a later DEF of the same name replaces an earlier one).
    void define(const std::string& name, Node* node) { defs_[name] = node; }
    Node* findDef(std::string_view name) const;
    const std::unordered_map<std::string, Node*>& defs() const { return defs_; }

    /// Scenes of Inline nodes, owned here. The Inline node's expansion() holds the child's roots.
    Scene& addInlineScene(std::unique_ptr<Scene> scene);
    const std::vector<std::unique_ptr<Scene>>& inlineScenes() const { return inlines_; }

    /// Takes in what a scene read from a later part of the same file (the parser reads parts of a
    /// big file on several threads, spec/limits.md) after everything this one holds: its roots,
    /// routes and DEF names (the part's replace this one's, as a later DEF does) and its node count.
    /// The part's nodes stay where they are, now owned by this scene. Expects: the part has no
    /// PROTOs, imports, exports or Inline scenes.
    void absorb(std::unique_ptr<Scene> part);
    /// How many parts absorb() has taken in.
    std::size_t absorbedParts() const { return parts_.size(); }

    /// The file this scene was read from ("" for a string).
    const std::string& url() const { return url_; }
    void setUrl(std::string url) { url_ = std::move(url); }

private:
    /// Nodes live in blocks that double in size from 16 nodes up to 1024, then hold about 65536
    /// each, so a big world costs a few allocations instead of one per few nodes; they never move.
    /// Blocks of 2 MiB and more are whole huge pages (core::allocateHugePageBlock).
    struct NodeBlock {
        std::unique_ptr<std::byte[], core::HugePageBlockDeleter> bytes;
        std::size_t capacity = 0;
        std::size_t used = 0;
    };
    /// The nodes' stored fields, Rare parts and MFNode lists (and the roots list), packed one after
    /// the other in chunks that double from 4 KiB to 64 KiB, then from 2 MiB to 32 MiB, instead of
    /// one heap allocation per node or list. Chunks of 1 MiB and more are whole huge pages, all of
    /// which the arena uses. Nothing is freed before the scene: a node's fields are reserved once
    /// from what the last node of its type stored, so regrowth is rare; a growing list leaves its
    /// old storage behind (at most as much again as the list).
    /// A size-class pool raised a 100k-node world's peak by 15 MB (56-byte entries rounded to 64,
    /// a partly used chunk per size); bench/RESULTS.md. Declared before the node blocks, so it
    /// outlives the nodes.
    class FieldArena : public std::pmr::memory_resource {
    public:
        FieldArena() = default;
        FieldArena(const FieldArena&) = delete;
        FieldArena& operator=(const FieldArena&) = delete;
        ~FieldArena() override;

    private:
        void* do_allocate(std::size_t bytes, std::size_t alignment) override;
        void do_deallocate(void*, std::size_t, std::size_t) override {}
        bool do_is_equal(const std::pmr::memory_resource& other) const noexcept override { return this == &other; }
        struct Chunk {
            std::byte* bytes = nullptr;
            std::size_t size = 0;
        };
        std::vector<Chunk> chunks_;
        void* next_ = nullptr;
        std::size_t left_ = 0;
    };
    FieldArena fieldMemory_;
    std::vector<NodeBlock> blocks_;
    std::size_t nodeCount_ = 0;
    SceneHeader header_;
    MFNode roots_{&fieldMemory_};
    std::vector<std::unique_ptr<ProtoDeclaration>> protos_;
    std::vector<Route> routes_;
    std::vector<Import> imports_;
    std::vector<Export> exports_;
    std::unordered_map<std::string, Node*> defs_;
    std::vector<std::unique_ptr<Scene>> inlines_;
    std::vector<std::unique_ptr<Scene>> parts_;  ///< Absorbed parts: they hold their nodes' memory.
    std::string url_;
};

}  // namespace bumpview::nodes
