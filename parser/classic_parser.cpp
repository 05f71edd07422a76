#include "parser/classic_parser.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <system_error>
#include <thread>
#include <vector>

#include "parser/value_parser.h"

namespace bumpview::parser {

using nodes::FieldSpec;
using nodes::FieldType;

namespace {

std::string quote(std::string_view s) { return "'" + std::string{s} + "'"; }

// word == keyword, with the length known at compile time so the comparison is inlined (these
// run for every node and statement).
template <std::size_t N>
bool is(std::string_view word, const char (&keyword)[N]) {
    return word.size() == N - 1 && std::memcmp(word.data(), keyword, N - 1) == 0;
}

// The sink of a part of a file read on its own thread (parseClassic): the part is given up,
// and read again serially, at its first diagnostic, at a statement only the file's own parse
// can give meaning to (abandon()), or when the part before it turns out to end elsewhere
// (cancel(), from another thread).
class PartSink final : public core::DiagnosticSink {
public:
    void report(core::Diagnostic) override { stop(); }
    void abandon() { stop(); }
    void cancel() { stop(); }
    bool failed() const { return shouldStop(); }
};

class ClassicParser {
public:
    /// `part`: the sink of a part read on its own thread (the builder's sink), else nullptr.
    ClassicParser(Lexer& lexer, SceneBuilder& builder, PartSink* part = nullptr)
        : lexer_{lexer},
          builder_{builder},
          sink_{builder.sink()},
          values_{lexer, builder.sink(), ValueSyntax::Classic},
          part_{part} {
        values_.setParallel(builder.options().parallelPieceBytes, builder.options().parseThreadCount());
    }

    /// Reads top-level statements to the end of the text, or while they start before `limit`:
    /// then true when the next one starts exactly at `limit` (a top-level statement boundary).
    /// Reading on later is the same as never having stopped.
    bool parseScene(const char* limit = nullptr) {
        while (!builder_.shouldStop() && !lexer_.atEnd()) {
            if (limit != nullptr && lexer_.position() >= limit) return lexer_.position() == limit;
            const core::SourceLoc loc = tokenLoc();
            const std::string_view word = lexer_.identifier();
            if (word.empty()) {
                sink_.error(loc, "expected a node or a statement, found " + lexer_.describeToken());
                lexer_.skipToken();
                continue;
            }
            if (part_ != nullptr && (is(word, "PROFILE") || is(word, "COMPONENT") || is(word, "META") ||
                                     is(word, "UNIT") || is(word, "IMPORT") || is(word, "EXPORT"))) {
                part_->abandon();  // the header and the IMPORT/EXPORT tables belong to the file's own parse
                return false;
            }
            if (is(word, "PROFILE")) profile();
            else if (is(word, "COMPONENT")) component();
            else if (is(word, "META")) meta();
            else if (is(word, "UNIT")) unit();
            else if (is(word, "IMPORT")) importStatement(loc);
            else if (is(word, "EXPORT")) exportStatement(loc);
            else statementAfter(word, loc, "a node or a statement");
        }
        return false;
    }

private:
    // Statements allowed in the file, in PROTO bodies and in node bodies (§6.2 of 19776-2).
    bool protoOrRoute(std::string_view word, core::SourceLoc loc) {
        if (part_ != nullptr && (is(word, "PROTO") || is(word, "EXTERNPROTO"))) {
            part_->abandon();  // its scope and (for EXTERNPROTO) the files it reads belong to the file's parse
            return true;
        }
        if (is(word, "PROTO")) proto(loc);
        else if (is(word, "EXTERNPROTO")) externProto(loc);
        else if (is(word, "ROUTE")) route(loc);
        else return false;
        return true;
    }

    void statementAfter(std::string_view word, core::SourceLoc loc, const char* expected) {
        if (protoOrRoute(word, loc)) return;
        nodeAfter(word, loc, expected);
    }

    // A node statement whose first word has been read: DEF, USE or a node type.
    void nodeAfter(std::string_view word, core::SourceLoc loc, const char* expected) {
        if (is(word, "USE")) {
            const core::SourceLoc nameLoc = tokenLoc();
            const std::string_view name = lexer_.identifier();
            if (name.empty()) {
                sink_.error(nameLoc, "expected a node name after 'USE', found " + lexer_.describeToken());
                return;
            }
            builder_.useNode(name, nameLoc);
            return;
        }
        std::string_view defName;
        if (is(word, "DEF")) {
            const core::SourceLoc nameLoc = tokenLoc();
            defName = lexer_.identifier();
            if (defName.empty()) {
                sink_.error(nameLoc, "expected a node name after 'DEF', found " + lexer_.describeToken());
                return;
            }
            loc = tokenLoc();
            word = lexer_.identifier();
            if (word.empty()) {
                sink_.error(loc, "expected a node type after 'DEF " + std::string{defName} + "', found " +
                                     lexer_.describeToken());
                return;
            }
        }
        if (is(word, "NULL") || is(word, "TRUE") || is(word, "FALSE") || is(word, "IS")) {
            sink_.error(loc, std::string{"expected "} + expected + ", found " + quote(word));
            return;
        }
        node(word, defName, loc);
    }

    void node(std::string_view type, std::string_view defName, core::SourceLoc loc) {
        if (!lexer_.consume('{')) {
            sink_.error(lexer_.loc(), "expected '{' after node type " + quote(type) + ", found " +
                                          lexer_.describeToken());
            return;
        }
        if (!builder_.beginNode(type, defName, loc)) {
            if (!builder_.shouldStop()) skipBalanced(type, loc);
            return;
        }
        nodeBody(type, loc);
        if (builder_.shouldStop()) return;
        builder_.endNode();
    }

    void reportUnclosed(std::string_view type, core::SourceLoc loc) {
        if (eofReported_) return;
        eofReported_ = true;
        sink_.error(lexer_.loc(), "expected '}' to close node " + quote(type) + ", found end of file");
        sink_.note(loc, quote(type) + " starts here");
    }

    void nodeBody(std::string_view type, core::SourceLoc nodeLoc) {
        for (;;) {
            if (builder_.shouldStop()) return;
            const char c = lexer_.peek();
            if (c == '}') {
                lexer_.consume('}');
                return;
            }
            if (c == '\0') {
                reportUnclosed(type, nodeLoc);
                return;
            }
            lexer_.releaseConsumed();
            const core::SourceLoc loc = tokenLoc();
            const std::string_view name = lexer_.identifier();
            if (name.empty()) {
                sink_.error(loc, "expected a field name or '}' in node " + quote(type) + ", found " +
                                     lexer_.describeToken());
                lexer_.skipToken();
                continue;
            }
            if (protoOrRoute(name, loc)) continue;
            nodes::AccessType access{};
            if (nodes::accessTypeFromName(name, access)) {
                sink_.warning(loc, "user-defined fields are not supported (node " + quote(type) +
                                       "); declaration skipped");
                lexer_.identifier();
                lexer_.identifier();
                if (access == nodes::AccessType::InitializeOnly || access == nodes::AccessType::InputOutput ||
                    lexer_.peek() == 'I')
                    skipUnknownValue();
                continue;
            }
            const FieldSpec* spec = builder_.beginField(name, loc);
            if (spec == nullptr) {
                skipUnknownValue();
                continue;
            }
            fieldValue(*spec, true);
            if (builder_.shouldStop()) return;
            builder_.endField();
        }
    }

    void fieldValue(const FieldSpec& spec, bool allowIs) {
        if (allowIs && lexer_.keyword("IS")) {
            const core::SourceLoc loc = tokenLoc();
            const std::string_view name = lexer_.identifier();
            if (name.empty()) {
                sink_.error(loc, "expected a PROTO field name after 'IS', found " + lexer_.describeToken());
                return;
            }
            builder_.connectIs(name, loc);
            return;
        }
        if (spec.type == FieldType::SFNode) {
            if (lexer_.keyword("NULL")) {
                builder_.setFieldValue(nodes::SFNode{nullptr});
                return;
            }
            nodeStatement();
            return;
        }
        if (spec.type == FieldType::MFNode) {
            if (!lexer_.consume('[')) {
                if (!lexer_.keyword("NULL")) nodeStatement();
                return;
            }
            for (;;) {
                if (builder_.shouldStop()) return;
                const char c = lexer_.peek();
                if (c == ']') {
                    lexer_.consume(']');
                    return;
                }
                if (c == '\0' || c == '}') {
                    if (c == '\0' && eofReported_) return;
                    sink_.error(lexer_.loc(), "expected ']' to close field " + quote(spec.name) + ", found " +
                                                  lexer_.describeToken());
                    if (c == '\0') eofReported_ = true;
                    return;
                }
                nodeStatement();
            }
        }
        nodes::FieldValue value;
        if (values_.parse(spec.type, spec.name, value)) builder_.setFieldValue(std::move(value));
    }

    void nodeStatement() {
        const core::SourceLoc loc = tokenLoc();
        const std::string_view word = lexer_.identifier();
        if (word.empty()) {
            sink_.error(loc, "expected a node, found " + lexer_.describeToken());
            const char c = lexer_.peek();
            if (c != '}' && c != ']') lexer_.skipToken();
            return;
        }
        nodeAfter(word, loc, "a node");
    }

    // Skips to the '}' matching an already consumed '{'; no recursion, so any depth is fine.
    void skipBalanced(std::string_view type, core::SourceLoc loc) {
        std::size_t depth = 1;
        while (depth > 0) {
            const char c = lexer_.peek();
            if (c == '\0') {
                reportUnclosed(type, loc);
                return;
            }
            if (c == '{') ++depth;
            if (c == '}') --depth;
            lexer_.skipToken();
        }
    }

    // The value of a field that does not exist: skipped by its shape, without knowing its type.
    void skipUnknownValue() {
        if (lexer_.keyword("IS")) {
            lexer_.identifier();
            return;
        }
        const char c = lexer_.peek();
        if (c == '[') {
            std::size_t depth = 0;
            do {
                const char d = lexer_.peek();
                if (d == '\0') return;
                if (d == '[' || d == '{') ++depth;
                if (d == ']' || d == '}') --depth;
                lexer_.skipToken();
            } while (depth > 0);
            return;
        }
        if (c == '"') {
            lexer_.skipToken();
            return;
        }
        const char* saved = lexer_.position();
        const std::string_view word = lexer_.identifier();
        if (is(word, "TRUE") || is(word, "FALSE") || is(word, "NULL")) return;
        if (is(word, "USE")) {
            lexer_.identifier();
            return;
        }
        if (is(word, "DEF")) {
            lexer_.identifier();
            const std::string_view type = lexer_.identifier();
            if (lexer_.consume('{')) skipBalanced(type, lexer_.loc());
            return;
        }
        if (!word.empty()) {
            if (lexer_.consume('{')) skipBalanced(word, lexer_.loc());
            else lexer_.setPosition(saved);  // the next field's name
            return;
        }
        for (char d = lexer_.peek(); d != '\0' && d != '{' && d != '}' && d != '[' && d != ']' && d != '"' &&
                                     (Lexer::isDelimiter(d) || (d >= '0' && d <= '9') || d == '+' || d == '-' ||
                                      d == '.');
             d = lexer_.peek())
            lexer_.skipToken();
    }

    bool expect(char c, const std::string& what) {
        if (lexer_.consume(c)) return true;
        sink_.error(lexer_.loc(), "expected '" + std::string(1, c) + "' " + what + ", found " + lexer_.describeToken());
        return false;
    }

    void interfaceDeclarations(std::string_view protoName, bool external) {
        for (;;) {
            if (builder_.shouldStop()) return;
            const char c = lexer_.peek();
            if (c == ']') {
                lexer_.consume(']');
                return;
            }
            if (c == '\0' || c == '{' || c == '}') {
                sink_.error(lexer_.loc(), "expected ']' to end the interface of " + quote(protoName) + ", found " +
                                              lexer_.describeToken());
                return;
            }
            const core::SourceLoc accessLoc = tokenLoc();
            const std::string_view accessWord = lexer_.identifier();
            nodes::AccessType access{};
            if (!nodes::accessTypeFromName(accessWord, access)) {
                sink_.error(accessLoc, "expected an access type (inputOutput, initializeOnly, inputOnly, outputOnly), "
                                       "found " +
                                           (accessWord.empty() ? lexer_.describeToken() : quote(accessWord)));
                if (accessWord.empty()) lexer_.skipToken();
                continue;
            }
            const core::SourceLoc typeLoc = tokenLoc();
            const std::string_view typeWord = lexer_.identifier();
            FieldType type{};
            if (!nodes::fieldTypeFromName(typeWord, type)) {
                sink_.error(typeLoc, "unknown field type " +
                                         (typeWord.empty() ? lexer_.describeToken() : quote(typeWord)));
                continue;
            }
            const core::SourceLoc nameLoc = tokenLoc();
            const std::string_view name = lexer_.identifier();
            if (name.empty()) {
                sink_.error(nameLoc, "expected a field name, found " + lexer_.describeToken());
                continue;
            }
            const FieldSpec* spec = builder_.beginInterfaceField(access, type, name, nameLoc);
            const bool hasValue = access == nodes::AccessType::InitializeOnly || access == nodes::AccessType::InputOutput;
            if (!external && hasValue) fieldValue(*spec, false);
            if (builder_.shouldStop()) return;
            builder_.endField();
        }
    }

    void proto(core::SourceLoc loc) {
        const core::SourceLoc nameLoc = tokenLoc();
        const std::string_view name = lexer_.identifier();
        if (name.empty()) {
            sink_.error(nameLoc, "expected a PROTO name, found " + lexer_.describeToken());
            return;
        }
        builder_.beginProto(name, loc, false);
        if (expect('[', "after PROTO " + quote(name))) interfaceDeclarations(name, false);
        if (builder_.shouldStop()) return;
        builder_.beginProtoBody();
        if (expect('{', "to start the body of PROTO " + quote(name))) {
            for (;;) {
                if (builder_.shouldStop()) return;
                const char c = lexer_.peek();
                if (c == '}') {
                    lexer_.consume('}');
                    break;
                }
                if (c == '\0') {
                    reportUnclosed(name, loc);
                    break;
                }
                const core::SourceLoc wordLoc = tokenLoc();
                const std::string_view word = lexer_.identifier();
                if (word.empty()) {
                    sink_.error(wordLoc, "expected a node or a statement in PROTO " + quote(name) + ", found " +
                                             lexer_.describeToken());
                    lexer_.skipToken();
                    continue;
                }
                statementAfter(word, wordLoc, "a node or a statement");
            }
        }
        builder_.endProto();
    }

    void externProto(core::SourceLoc loc) {
        const core::SourceLoc nameLoc = tokenLoc();
        const std::string_view name = lexer_.identifier();
        if (name.empty()) {
            sink_.error(nameLoc, "expected an EXTERNPROTO name, found " + lexer_.describeToken());
            return;
        }
        builder_.beginProto(name, loc, true);
        if (expect('[', "after EXTERNPROTO " + quote(name))) interfaceDeclarations(name, true);
        if (builder_.shouldStop()) return;
        const core::SourceLoc urlLoc = tokenLoc();
        nodes::FieldValue urls;
        if (!values_.parse(FieldType::MFString, "url", urls)) urls = nodes::MFString{};
        builder_.endExternProto(std::get<nodes::MFString>(std::move(urls)), urlLoc);
    }

    // Reads "Name.field"; false after an error.
    bool dottedName(std::string_view& node, std::string_view& field, const char* statement) {
        const core::SourceLoc loc = tokenLoc();
        node = lexer_.identifier();
        if (node.empty() || !lexer_.consume('.') || (field = lexer_.identifier()).empty()) {
            sink_.error(loc, std::string{"expected 'NodeName.fieldName' in "} + statement + ", found " +
                                 lexer_.describeToken());
            return false;
        }
        return true;
    }

    void route(core::SourceLoc loc) {
        std::string_view fromNode, fromField, toNode, toField;
        if (!dottedName(fromNode, fromField, "ROUTE")) return;
        if (!lexer_.keyword("TO")) {
            sink_.error(lexer_.loc(), "expected 'TO' in ROUTE, found " + lexer_.describeToken());
            return;
        }
        if (!dottedName(toNode, toField, "ROUTE")) return;
        builder_.addRoute(fromNode, fromField, toNode, toField, loc);
    }

    void importStatement(core::SourceLoc loc) {
        std::string_view inlineDef, exported, asName;
        if (!dottedName(inlineDef, exported, "IMPORT")) return;
        if (lexer_.keyword("AS")) asName = lexer_.identifier();
        builder_.addImport(inlineDef, exported, asName, loc);
    }

    void exportStatement(core::SourceLoc loc) {
        const std::string_view localDef = lexer_.identifier();
        if (localDef.empty()) {
            sink_.error(lexer_.loc(), "expected a node name after 'EXPORT', found " + lexer_.describeToken());
            return;
        }
        std::string_view asName;
        if (lexer_.keyword("AS")) asName = lexer_.identifier();
        builder_.addExport(localDef, asName, loc);
    }

    void profile() {
        const std::string_view name = lexer_.identifier();
        if (name.empty()) sink_.error(lexer_.loc(), "expected a profile name, found " + lexer_.describeToken());
        else builder_.header().profile = std::string{name};
    }

    void component() {
        const core::SourceLoc loc = tokenLoc();
        std::string_view name = lexer_.identifier();
        std::int32_t level = 0;
        bool ok = !name.empty();
        if (ok) {
            const std::size_t colon = name.find(':');
            if (colon != std::string_view::npos) {
                // The lexer keeps ':' in names, so "Shaders:1" arrives whole.
                const Lexer levelLexer{name.substr(colon + 1), lexer_.file(),
                                       loc.offset + static_cast<std::uint32_t>(colon + 1)};
                Lexer copy = levelLexer;
                ValueParser parser{copy, sink_, ValueSyntax::Classic};
                nodes::FieldValue value;
                ok = parser.parse(FieldType::SFInt32, "COMPONENT", value);
                if (ok) level = std::get<std::int32_t>(value);
                name = name.substr(0, colon);
            } else if (lexer_.consume(':')) {
                nodes::FieldValue value;
                ok = values_.parse(FieldType::SFInt32, "COMPONENT", value);
                if (ok) level = std::get<std::int32_t>(value);
            } else {
                ok = false;
            }
        }
        if (!ok) {
            sink_.error(loc, "expected 'COMPONENT name:level'");
            return;
        }
        builder_.header().components.emplace_back(std::string{name}, level);
    }

    void meta() {
        std::string key, value;
        if (lexer_.peek() != '"' || !lexer_.quotedString(key, sink_) || lexer_.peek() != '"' ||
            !lexer_.quotedString(value, sink_)) {
            sink_.error(lexer_.loc(), "expected two strings after 'META', found " + lexer_.describeToken());
            return;
        }
        builder_.header().meta.emplace_back(std::move(key), std::move(value));
    }

    void unit() {
        const std::string_view category = lexer_.identifier();
        const std::string_view name = lexer_.identifier();
        double factor = 1.0;
        if (category.empty() || name.empty() || !values_.readDouble(factor)) {
            sink_.error(lexer_.loc(), "expected 'UNIT category name conversionFactor'");
            return;
        }
        builder_.header().units.push_back({std::string{category}, std::string{name}, factor});
    }

    // Where the next token starts (after whitespace and comments).
    core::SourceLoc tokenLoc() {
        lexer_.skipSpace();
        return lexer_.loc();
    }

    Lexer& lexer_;
    SceneBuilder& builder_;
    core::DiagnosticSink& sink_;
    ValueParser values_;
    PartSink* part_;
    bool eofReported_ = false;
};

// Where a part may start in [from, to): the first line that begins with an identifier right
// after a line holding only a '}' (a top-level node closed at the left margin, as writers lay out
// files), or nullptr. Only a guess: the part before it has to end exactly there.
const char* partStart(const char* from, const char* to) {
    const std::string_view text{from, static_cast<std::size_t>(to - from)};
    for (std::size_t at = text.find("\n}"); at != std::string_view::npos; at = text.find("\n}", at + 1)) {
        std::size_t p = at + 2;
        while (p < text.size() && (text[p] == ' ' || text[p] == '\t' || text[p] == '\r')) ++p;
        if (p + 1 < text.size() && text[p] == '\n' && character::is(text[p + 1], character::kIdFirst))
            return from + p + 1;
    }
    return nullptr;
}

// A part of the file after the first, read on its own thread into its own scene.
struct Part {
    Part(LoadContext& file, const SceneBuilder& fileBuilder, const char* start)
        : begin{start},
          context{file.sources, sink, file.options, {}, {}, {}, {}, 0, false, {}},
          builder{fileBuilder, context, *scene} {}

    const char* begin;
    const char* end = nullptr;  ///< Where the next part begins; nullptr for the last.
    std::unique_ptr<nodes::Scene> scene = std::make_unique<nodes::Scene>();
    PartSink sink;
    LoadContext context;
    SceneBuilder builder;
    bool endsAtNext = false;  ///< It stopped at a top-level statement boundary exactly at `end`.
};

}  // namespace

void parseClassic(LoadContext& context, Lexer& lexer, SceneBuilder& builder) {
    ClassicParser file{lexer, builder};
    const LoadOptions& options = context.options;
    const char* const first = lexer.position();
    const auto bytes = static_cast<std::size_t>(lexer.end() - first);
    const std::size_t wanted =
        options.parallelPartBytes > 0 ? std::min(options.parseThreadCount(), bytes / options.parallelPartBytes) : 1;
    std::vector<std::unique_ptr<Part>> parts;
    // A part starts close after its cut or not at all: a file whose statements are that long
    // (one big mesh) would gain nothing, and scanning on would fault in its text ahead of the parse.
    constexpr std::size_t kPartSearchBytes = std::size_t{16} << 10;
    for (std::size_t k = 1; k < wanted && builder.acceptsPart(); ++k) {
        const std::size_t cut = bytes * k / wanted;
        const char* start = partStart(first + cut, first + std::min(bytes * (k + 1) / wanted, cut + kPartSearchBytes));
        if (start != nullptr) parts.push_back(std::make_unique<Part>(context, builder, start));
    }
    if (parts.empty()) {
        file.parseScene();
        return;
    }
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) parts[k]->end = parts[k + 1]->begin;
    const auto cancelFrom = [&](std::size_t k) {
        for (; k < parts.size(); ++k) parts[k]->sink.cancel();
    };
    const auto readPart = [&](std::size_t k) {
        Part& part = *parts[k];
        Lexer partLexer{std::string_view{part.begin, static_cast<std::size_t>(lexer.end() - part.begin)},
                        lexer.file(), lexer.locAt(part.begin).offset};
        ClassicParser parser{partLexer, part.builder, &part.sink};
        part.endsAtNext = parser.parseScene(part.end);
        if (part.endsAtNext) return;
        // It ran past the next part's start: it reads to the end, the later parts are not needed.
        cancelFrom(k + 1);
        parser.parseScene();
    };
    std::vector<std::thread> threads;
    threads.reserve(parts.size());
    for (std::size_t k = 0; k < parts.size(); ++k) {
        try {
            threads.emplace_back(readPart, k);
        } catch (const std::system_error&) {
            cancelFrom(k);  // no thread for it: the file's parse reads from there itself
            break;
        }
    }
    const bool endsAtPart = file.parseScene(parts.front()->begin);
    if (!endsAtPart) cancelFrom(0);
    for (std::thread& thread : threads) thread.join();
    if (!endsAtPart) {
        file.parseScene();
        return;
    }
    // Take the parts in order while each is independent of what precedes it; read the rest here.
    for (const std::unique_ptr<Part>& part : parts) {
        if (part->sink.failed() || !builder.acceptsPart()) {
            lexer.setPosition(part->begin);
            file.parseScene();
            return;
        }
        builder.absorbPart(std::move(part->scene), part->context);
        if (!part->endsAtNext) return;
    }
}

}  // namespace bumpview::parser
