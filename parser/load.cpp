#include "parser/load.h"

#include <algorithm>
#include <filesystem>

#include "core/parallel.h"
#include "parser/classic_parser.h"
#include "parser/gzip.h"
#include "parser/lexer.h"
#include "parser/load_context.h"
#include "parser/mapped_file.h"
#include "parser/scene_builder.h"
#include "parser/xml_reader.h"

namespace bumpview::parser {

std::size_t LoadOptions::parseThreadCount() const { return parseThreads > 0 ? parseThreads : core::hardwareThreads(); }

namespace {

enum class Format { Vrml2, X3dClassic, X3dXml, Vrml1, Unknown };

struct Detected {
    Format format = Format::Unknown;
    std::string version;
    std::size_t bodyStart = 0;  ///< Classic: offset after the header line.
};

Detected detect(std::string_view text) {
    Detected d;
    std::size_t start = 0;
    if (text.substr(0, 3) == "\xEF\xBB\xBF") start = 3;
    const std::string_view rest = text.substr(start);
    const std::size_t lineEnd = std::min(rest.find_first_of("\r\n"), rest.size());
    const std::string_view line = rest.substr(0, lineEnd);
    d.bodyStart = start + lineEnd;
    if (line.starts_with("#VRML V2.0")) {
        d.format = Format::Vrml2;
        d.version = "2.0";
    } else if (line.starts_with("#VRML V1.0")) {
        d.format = Format::Vrml1;
    } else if (line.starts_with("#X3D V")) {
        const std::string_view version = line.substr(6, line.find(' ', 6) == std::string_view::npos
                                                            ? std::string_view::npos
                                                            : line.find(' ', 6) - 6);
        if (!version.empty() && (version[0] == '3' || version[0] == '4')) {
            d.format = Format::X3dClassic;
            d.version = std::string{version};
        }
    } else {
        const std::size_t first = rest.find_first_not_of(" \t\r\n");
        if (first != std::string_view::npos && rest[first] == '<') d.format = Format::X3dXml;
    }
    return d;
}

std::string canonicalPath(const std::string& path) {
    std::error_code error;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);
    return error ? path : canonical.string();
}

std::string quote(std::string_view s) { return "'" + std::string{s} + "'"; }

// Registers the file's text (inflated when it is gzip) and returns its id; on a gzip
// problem the error is reported at the file's start and `ok` is false. Plain text from a
// mapping is used in place, without a copy.
std::uint32_t addSource(LoadContext& context, const std::string& path, std::string_view bytes,
                        const std::shared_ptr<MappedFile>& mapping, bool& ok) {
    ok = true;
    if (!isGzip(bytes)) {
        if (bytes.size() > core::kMaxSourceBytes) {
            // Offsets past 4 GiB would wrap: the wrong lines in messages, or parts cut in the wrong places.
            const std::uint32_t id = context.sources.add(path, "");
            context.sink.error({id, 0}, "file size of " + std::to_string(bytes.size()) + " bytes exceeds the limit of " +
                                            std::to_string(core::kMaxSourceBytes) + " bytes; nothing of it is parsed");
            ok = false;
            return id;
        }
        if (mapping == nullptr) return context.sources.add(path, std::string{bytes});
        const std::uint32_t id = context.sources.add(path, bytes, mapping);
        context.mappings.emplace(id, mapping.get());
        return id;
    }
    std::string text;
    const std::string error = gunzip(bytes, text, std::min(context.options.maxDecompressedBytes, core::kMaxSourceBytes),
                                     context.options.maxDecompressionRatio);
    if (mapping != nullptr) mapping->releaseBefore(bytes.size());  // only the inflated text is read from here on
    const std::uint32_t id = context.sources.add(path, std::move(text));
    if (!error.empty()) {
        context.sink.error({id, 0}, error);
        ok = false;
    }
    return id;
}

void loadInline(LoadContext& context, const PendingInline& pending) {
    nodes::Node& node = *pending.node;
    const bool* load = node.find<bool>("load");
    const nodes::MFString* urls = node.find<nodes::MFString>("url");
    if ((load != nullptr && !*load) || urls == nullptr || !node.loc().valid()) return;
    const std::string& here = context.sources.file(node.loc().file).path();
    for (const std::string& url : *urls) {
        if (url.empty()) continue;
        if (isNetworkUrl(url)) {
            context.sink.warning(node.loc(), "network URLs are not supported: " + quote(url));
            continue;
        }
        const std::string path = resolveLocalUrl(here, url.substr(0, url.find('#')));
        if (path.empty()) continue;
        const std::string canonical = canonicalPath(path);
        if (std::find(pending.chain.begin(), pending.chain.end(), canonical) != pending.chain.end()) {
            context.sink.warning(node.loc(), "inline " + quote(url) + " includes itself; not loaded");
            return;
        }
        if (const auto cached = context.inlineCache.find(canonical); cached != context.inlineCache.end()) {
            node.expansion() = cached->second->roots();
            return;
        }
        if (pending.chain.size() > context.options.maxInlineDepth) {
            context.sink.warning(node.loc(), "inline nesting deeper than the limit of " +
                                                 std::to_string(context.options.maxInlineDepth) + " files; " +
                                                 quote(url) + " not loaded");
            return;
        }
        const std::shared_ptr<MappedFile> mapping = MappedFile::open(path, context.options.parseThreadCount());
        if (mapping == nullptr) {
            context.sink.warning(node.loc(), "cannot open inline " + quote(url) + " (" + path + ")");
            continue;
        }
        bool ok = true;
        const std::uint32_t id = addSource(context, path, mapping->text(), mapping, ok);
        if (!ok) return;
        const Detected detected = detect(context.sources.file(id).text());
        if (detected.format == Format::Vrml1) {
            context.sink.warning(node.loc(), "VRML 1.0 is not supported; inline " + quote(url) + " not loaded");
            return;
        }
        if (detected.format == Format::Unknown) {
            context.sink.warning(node.loc(), "inline " + quote(url) + " is not a VRML 2.0 or X3D file; not loaded");
            return;
        }
        auto child = std::make_unique<nodes::Scene>();
        child->setUrl(path);
        nodes::Scene& scene = pending.owner->addInlineScene(std::move(child));
        std::vector<std::string> chain = pending.chain;
        chain.push_back(canonical);
        parseSourceInto(context, id, scene, nullptr, 0, chain);
        context.inlineCache.emplace(canonical, &scene);
        node.expansion() = scene.roots();
        return;
    }
}

std::unique_ptr<nodes::Scene> loadTop(std::string_view bytes, const std::shared_ptr<MappedFile>& mapping,
                                      const std::string& displayPath, core::SourceManager& sources,
                                      core::DiagnosticSink& sink, const LoadOptions& options) {
    auto scene = std::make_unique<nodes::Scene>();
    scene->setUrl(displayPath);
    LoadContext context{sources, sink, options, {}, {}, {}, {}, 0, false, {}};
    bool ok = true;
    const std::uint32_t id = addSource(context, displayPath, bytes, mapping, ok);
    if (!ok) return scene;
    const Detected detected = detect(sources.file(id).text());
    if (detected.format == Format::Vrml1) {
        sink.error({id, 0}, "VRML 1.0 is not supported");
        return scene;
    }
    if (detected.format == Format::Unknown) {
        sink.error({id, 0}, "unrecognized file format: expected '#VRML V2.0 utf8', '#X3D V3.x utf8' or an X3D "
                            "XML document");
        return scene;
    }
    parseSourceInto(context, id, *scene, nullptr, 0, {canonicalPath(displayPath)});
    // Inlines load breadth-first after their file, so a chain of them never nests parser calls.
    for (std::size_t i = 0; i < context.pendingInlines.size() && options.loadInlines && !sink.shouldStop(); ++i) {
        const PendingInline pending = context.pendingInlines[i];
        loadInline(context, pending);
    }
    return scene;
}

}  // namespace

bool isNetworkUrl(const std::string& url) {
    const auto hasScheme = [&](std::string_view scheme) {
        return url.size() >= scheme.size() &&
               std::equal(scheme.begin(), scheme.end(), url.begin(),
                          [](char a, char b) { return a == (b >= 'A' && b <= 'Z' ? char(b - 'A' + 'a') : b); });
    };
    return hasScheme("http:") || hasScheme("https:") || hasScheme("ftp:");
}

std::string resolveLocalUrl(const std::string& fromFile, const std::string& url) {
    std::string path = url;
    if (path.starts_with("file://")) path = path.substr(7);
    else if (path.starts_with("file:")) path = path.substr(5);
    else {
        // Any other scheme (urn:, data:, …) names nothing on disk; a one-letter "scheme" is a drive.
        const std::size_t colon = path.find(':');
        const std::size_t slash = path.find('/');
        if (colon != std::string::npos && colon > 1 && (slash == std::string::npos || colon < slash)) return {};
    }
    // %XX escapes (RFC 3986 §2.1), as in "my%20file.wrl".
    std::string decoded;
    decoded.reserve(path.size());
    for (std::size_t i = 0; i < path.size(); ++i) {
        const auto hex = [](char c) {
            return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
        };
        if (path[i] == '%' && i + 2 < path.size() && hex(path[i + 1]) >= 0 && hex(path[i + 2]) >= 0) {
            decoded.push_back(static_cast<char>(hex(path[i + 1]) * 16 + hex(path[i + 2])));
            i += 2;
        } else {
            decoded.push_back(path[i]);
        }
    }
    if (decoded.empty()) return {};
    if (decoded.front() == '/') return decoded;
    const std::size_t slash = fromFile.find_last_of('/');
    return slash == std::string::npos ? decoded : fromFile.substr(0, slash + 1) + decoded;
}

void parseSourceInto(LoadContext& context, std::uint32_t fileId, nodes::Scene& scene,
                     std::vector<std::unique_ptr<nodes::ProtoDeclaration>>* library, std::uint32_t baseDepth,
                     const std::vector<std::string>& inlineChain) {
    const std::string_view text = context.sources.file(fileId).text();
    const Detected detected = detect(text);
    const auto found = context.mappings.find(fileId);
    const MappedFile* mapping = found != context.mappings.end() ? found->second : nullptr;
    SceneBuilder builder{context, scene, fileId, library, baseDepth, inlineChain};
    switch (detected.format) {
        case Format::Vrml2:
        case Format::X3dClassic: {
            builder.header().encoding =
                detected.format == Format::Vrml2 ? nodes::Encoding::Vrml2 : nodes::Encoding::X3dClassic;
            builder.header().version = detected.version;
            Lexer lexer{text, fileId};
            lexer.setPosition(text.data() + detected.bodyStart);
            lexer.setMapping(mapping);
            parseClassic(context, lexer, builder);
            break;
        }
        case Format::X3dXml:
            builder.header().encoding = nodes::Encoding::X3dXml;
            parseXml(text, fileId, builder);
            break;
        case Format::Vrml1:
        case Format::Unknown:
            context.sink.error({fileId, 0}, "not a VRML 2.0 or X3D file");
            break;
    }
    // The nodes hold copies of everything they need: the text stays mapped for diagnostics
    // (which fault it back in) but no longer resident.
    if (mapping != nullptr) mapping->releaseBefore(text.size());
}

const std::vector<const nodes::ProtoDeclaration*>* loadLibrary(
    LoadContext& context, const std::string& path, nodes::Scene& scene,
    std::vector<std::unique_ptr<nodes::ProtoDeclaration>>& owner, core::SourceLoc loc, std::uint32_t baseDepth,
    const std::vector<std::string>& inlineChain) {
    const std::string canonical = canonicalPath(path);
    if (const auto cached = context.libraryCache.find(canonical); cached != context.libraryCache.end())
        return &cached->second;
    if (std::find(context.libraryStack.begin(), context.libraryStack.end(), canonical) != context.libraryStack.end()) {
        context.sink.warning(loc, "EXTERNPROTO file " + quote(path) + " refers back to itself; not loaded");
        return nullptr;
    }
    if (context.libraryStack.size() >= context.options.maxInlineDepth) {
        context.sink.warning(loc, "EXTERNPROTO files nested deeper than the limit of " +
                                      std::to_string(context.options.maxInlineDepth) + "; " + quote(path) +
                                      " not loaded");
        return nullptr;
    }
    const std::shared_ptr<MappedFile> mapping = MappedFile::open(path, context.options.parseThreadCount());
    if (mapping == nullptr) {
        context.sink.warning(loc, "cannot open EXTERNPROTO file " + quote(path));
        return nullptr;
    }
    bool ok = true;
    const std::uint32_t id = addSource(context, path, mapping->text(), mapping, ok);
    if (!ok) return nullptr;
    const Format format = detect(context.sources.file(id).text()).format;
    if (format == Format::Vrml1 || format == Format::Unknown) {
        context.sink.warning(loc, "EXTERNPROTO file " + quote(path) + " is not a VRML 2.0 or X3D file");
        return nullptr;
    }
    const std::size_t first = owner.size();
    context.libraryStack.push_back(canonical);
    parseSourceInto(context, id, scene, &owner, baseDepth + 1, inlineChain);
    context.libraryStack.pop_back();
    std::vector<const nodes::ProtoDeclaration*> declared;
    for (std::size_t i = first; i < owner.size(); ++i) declared.push_back(owner[i].get());
    return &(context.libraryCache[canonical] = std::move(declared));
}

std::unique_ptr<nodes::Scene> loadFile(const std::string& path, core::SourceManager& sources,
                                       core::DiagnosticSink& sink, const LoadOptions& options) {
    const std::shared_ptr<MappedFile> mapping = MappedFile::open(path, options.parseThreadCount());
    if (mapping == nullptr) {
        const std::uint32_t id = sources.add(path, "");
        sink.error({id, 0}, "cannot open file " + quote(path));
        auto scene = std::make_unique<nodes::Scene>();
        scene->setUrl(path);
        return scene;
    }
    return loadTop(mapping->text(), mapping, path, sources, sink, options);
}

std::unique_ptr<nodes::Scene> loadString(std::string_view bytes, const std::string& displayPath,
                                         core::SourceManager& sources, core::DiagnosticSink& sink,
                                         const LoadOptions& options) {
    return loadTop(bytes, nullptr, displayPath, sources, sink, options);
}

}  // namespace bumpview::parser
