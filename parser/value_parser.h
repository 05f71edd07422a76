#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "core/diagnostics.h"
#include "nodes/field_types.h"
#include "parser/lexer.h"

namespace bumpview::parser {

/// Spelling rules that differ between the encodings (ISO/IEC 19776-1 §5 vs 19776-2 §5).
enum class ValueSyntax : std::uint8_t {
    Classic,  ///< MF values in [ ] (or one bare value), TRUE/FALSE, quoted strings.
    Xml,      ///< The whole attribute is the value: no brackets, true/false, bare SFString.
};

/// The largest SFImage accepted, in pixels (spec/limits.md).
inline constexpr std::uint64_t kMaxImagePixels = 1ull << 28;

/// Parses field values of every non-node type, for both encodings. Internal to the parser
/// module; the XML reader runs it over attribute values with the attribute's file offset.
class ValueParser {
public:
    ValueParser(Lexer& lexer, core::DiagnosticSink& sink, ValueSyntax syntax)
        : lexer_{lexer}, sink_{sink}, syntax_{syntax} {}

    /// Parses one value of `type` into `out`. On bad input reports an error naming
    /// `fieldName`, skips the rest of the value and returns false (`out` is then unspecified).
    /// Expects: type is neither SFNode nor MFNode.
    bool parse(nodes::FieldType type, std::string_view fieldName, nodes::FieldValue& out);

    /// Lets classic numeric MF values of at least 2 x `minPieceBytes` be parsed in pieces on up
    /// to `threads` threads (spec/limits.md, "Big numeric values"). The default is serial.
    /// Expects: minPieceBytes > 0.
    void setParallel(std::size_t minPieceBytes, std::size_t threads);
    /// How many values were parsed in pieces so far (the others, and every value whose pieces
    /// met anything but numbers and separators, went the serial way).
    std::size_t parallelValueCount() const { return parallelValues_; }

    // Element readers, public for the unit tests. Each reports its own error.
    bool readFloat(float& out);
    bool readDouble(double& out);
    bool readInt32(std::int32_t& out);
    bool readPixel(std::uint32_t& out);
    bool readBool(bool& out);
    bool readString(std::string& out);

private:
    template <class T>
    bool readReal(T& out);  ///< float or double: the short-decimal fast path, else from_chars.
    template <class T>
    bool readValue(T& out);
    template <class T>
    bool readMulti(std::vector<T>& out);
    template <class T>
    const char* readRestInParallel(const char* here, std::vector<T>& out);
    template <std::size_t I>
    bool parseAlternative(nodes::FieldValue& out);
    bool readImage(nodes::Image& out);
    void expected(std::string_view what);
    void skipRestOfMulti();

    Lexer& lexer_;
    core::DiagnosticSink& sink_;
    ValueSyntax syntax_;
    std::string_view fieldName_;
    nodes::FieldType fieldType_ = nodes::FieldType::SFBool;
    std::size_t minPieceBytes_ = 1;
    std::size_t threads_ = 1;
    std::size_t parallelValues_ = 0;
    /// readRestInParallel's copies of a mapped text, one per thread, kept from value to value.
    std::vector<std::unique_ptr<char[]>> windows_;
    std::size_t windowBytes_ = 0;
};

}  // namespace bumpview::parser
