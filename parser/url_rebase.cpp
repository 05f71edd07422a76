#include "parser/url_rebase.h"

#include <algorithm>
#include <utility>

#include "core/assert.h"

namespace bumpview::parser {

namespace {

// The folder `file` lies in, absolute, with the symbolic links of its existing part resolved:
// the loader joins a URL to the file's folder and the system resolves the links, so `..`
// climbs out of where the folder really is.
std::filesystem::path realFolder(const std::string& file) {
    const std::filesystem::path folder = std::filesystem::absolute(file).parent_path();
    std::error_code error;
    std::filesystem::path real = std::filesystem::weakly_canonical(folder, error);
    return error ? folder : real;
}

}  // namespace

std::string rebaseUrl(const std::string& url, const std::filesystem::path& fromFolder,
                      const std::filesystem::path& toFolder) {
    BUMPVIEW_ASSERT(fromFolder.is_absolute() && toFolder.is_absolute(), "parser::rebaseUrl(): folders must be absolute");
    // RFC 3986 §3.1: a scheme ends at the first ':' before any '/', '?' or '#'.
    const std::size_t delimiter = url.find_first_of(":/?#");
    if (delimiter != std::string::npos && url[delimiter] == ':') return url;
    const std::size_t pathEnd = std::min(url.find_first_of("?#"), url.size());
    const std::filesystem::path path{url.substr(0, pathEnd)};
    if (path.empty() || path.is_absolute()) return url;
    const std::filesystem::path target = (fromFolder / path).lexically_normal();
    return target.lexically_relative(toFolder).generic_string() + url.substr(pathEnd);
}

UrlRebase::UrlRebase(const core::SourceManager& sources, std::string fromFile, const std::string& toFile)
    : sources_{&sources}, fromFile_{std::move(fromFile)}, fromFolder_{realFolder(fromFile_)},
      toFolder_{realFolder(toFile)} {}

bool UrlRebase::readFromConvertedFile(core::SourceLoc loc) const {
    return loc.valid() && sources_->file(loc.file).path() == fromFile_;
}

nodes::MFString UrlRebase::rebased(const nodes::MFString& urls) const {
    nodes::MFString out;
    out.reserve(urls.size());
    for (const std::string& url : urls) out.push_back(rebaseUrl(url, fromFolder_, toFolder_));
    return out;
}

const nodes::FieldValue& UrlRebase::rebasedFor(const nodes::Node* owner, const nodes::FieldValue& value,
                                               nodes::FieldValue& storage) const {
    const auto* urls = std::get_if<nodes::MFString>(&value);
    if (owner == nullptr || urls == nullptr || !readFromConvertedFile(owner->loc())) return value;
    storage = rebased(*urls);
    return storage;
}

const nodes::FieldValue& UrlRebase::fieldValue(const nodes::Node& node, std::size_t index,
                                               nodes::FieldValue& storage) const {
    const nodes::FieldValue& value = node.value(index);
    if (!active() || node.type().fields()[index].type != nodes::FieldType::MFString) return value;
    return rebasedFor(nodes::urlFieldOwner(node, index), value, storage);
}

const nodes::FieldValue& UrlRebase::interfaceDefault(const nodes::ProtoDeclaration& proto, std::size_t index,
                                                     nodes::FieldValue& storage) const {
    const nodes::FieldSpec& spec = proto.type->fields()[index];
    if (!active() || spec.type != nodes::FieldType::MFString) return spec.defaultValue;
    return rebasedFor(nodes::urlFieldOwner(proto, index), spec.defaultValue, storage);
}

nodes::MFString UrlRebase::externProtoUrls(const nodes::ProtoDeclaration& proto) const {
    return active() && readFromConvertedFile(proto.loc) ? rebased(proto.urls) : proto.urls;
}

}  // namespace bumpview::parser
