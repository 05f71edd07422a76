#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "core/source_file.h"
#include "nodes/field_types.h"
#include "nodes/node.h"
#include "nodes/scene.h"

namespace bumpview::parser {

/// `url` rewritten so that, taken relative to `toFolder`, it names the file it named relative to
/// `fromFolder`: a lexically normalised relative path ("../../corpus/a/data/x.png"), with a
/// `?query` or `#fragment` after the path kept. Absolute paths, URLs with a scheme (`http:`,
/// `file:`, `data:`, `urn:`, a drive letter …), fragment-only URLs and "" are returned as they
/// are. The text is not %-decoded (spec/nodes.md, "Conversion").
/// Expects: both folders absolute.
std::string rebaseUrl(const std::string& url, const std::filesystem::path& fromFolder,
                      const std::filesystem::path& toFolder);

/// How a writer writes the relative URLs of URL fields (nodes::FieldSpec::isUrl and the PROTO
/// fields IS-connected to them) when the file it writes is in another folder than the file the
/// scene was read from. A URL is rewritten only if the loader resolved it against that file; URLs
/// that resolve against another file (an EXTERNPROTO's library, which stays where it is) are kept.
class UrlRebase {
public:
    /// Keeps every URL as it was read.
    UrlRebase() = default;
    /// URLs read from `fromFile` (the path `sources` has for it, as node locations name it) are
    /// rewritten to resolve from `toFile`'s folder. The folders are made absolute and their
    /// symbolic links resolved; when they are the same, nothing changes.
    UrlRebase(const core::SourceManager& sources, std::string fromFile, const std::string& toFile);

    /// True when URLs are rewritten (the folders differ).
    bool active() const { return sources_ != nullptr && fromFolder_ != toFolder_; }

    /// The value a writer writes for field `index` of `node`: the node's own, or the copy with
    /// its URLs rebased, kept in `storage`.
    const nodes::FieldValue& fieldValue(const nodes::Node& node, std::size_t index, nodes::FieldValue& storage) const;
    /// The same for the default of interface field `index` of a PROTO declaration.
    const nodes::FieldValue& interfaceDefault(const nodes::ProtoDeclaration& proto, std::size_t index,
                                              nodes::FieldValue& storage) const;
    /// An EXTERNPROTO's URLs as written (they resolve against the file that declares it).
    nodes::MFString externProtoUrls(const nodes::ProtoDeclaration& proto) const;

private:
    /// `value` (an MFString) rebased if `owner` (see nodes::urlFieldOwner) was read from the
    /// converted file; else `value`.
    const nodes::FieldValue& rebasedFor(const nodes::Node* owner, const nodes::FieldValue& value,
                                        nodes::FieldValue& storage) const;
    bool readFromConvertedFile(core::SourceLoc loc) const;
    nodes::MFString rebased(const nodes::MFString& urls) const;

    const core::SourceManager* sources_ = nullptr;
    std::string fromFile_;
    std::filesystem::path fromFolder_;
    std::filesystem::path toFolder_;
};

}  // namespace bumpview::parser
