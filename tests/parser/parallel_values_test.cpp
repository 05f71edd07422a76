// Big numeric MF values parsed in pieces on several threads (parser/value_parser.cpp,
// spec/limits.md "Big numeric values"), classic fields and X3D XML attributes alike, must give
// exactly the serial result: the same value bits, the same diagnostics and the same position
// after the value.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <unistd.h>

#include "parser/lexer.h"
#include "parser/mapped_file.h"
#include "parser/value_parser.h"
#include "tests/parser/parser_test_util.h"

namespace bumpview::parser::test {
namespace {

using nodes::FieldType;
using nodes::FieldValue;

// Small pieces, so a few kilobytes already take several threads.
constexpr std::size_t kPieceBytes = 256;

struct Parsed {
    bool ok = false;
    FieldValue value;
    std::string diagnostics;
    std::uint32_t endOffset = 0;
    std::size_t parallelValues = 0;
};

// Classic text is followed by another token (the value must end at its ']'); an XML attribute
// value is the whole text. `mapped`: a classic text is written to a file and read from its
// mapping, as a file over MappedFile::kMaxReadBytes is (its pieces are copied, not read in place).
Parsed parse(const std::string& text, FieldType type, std::size_t threads, ValueSyntax syntax = ValueSyntax::Classic,
             bool mapped = false, std::size_t pieceBytes = kPieceBytes) {
    core::SourceManager sources;
    const std::string whole = syntax == ValueSyntax::Xml ? text : text + " next";
    std::shared_ptr<MappedFile> mapping;
    if (mapped) {
        const std::filesystem::path path =
            std::filesystem::temp_directory_path() / ("bumpview-mapped-value-" + std::to_string(::getpid()) + ".wrl");
        std::ofstream{path, std::ios::binary} << whole;
        mapping = MappedFile::open(path.string(), threads, 0);
        std::filesystem::remove(path);  // the mapping keeps the file
        EXPECT_TRUE(mapping != nullptr && mapping->mapped());
        if (mapping == nullptr) return {};
    }
    const std::uint32_t id = mapped ? sources.add("<in>", mapping->text(), mapping) : sources.add("<in>", whole);
    core::DiagnosticList sink;
    Lexer lexer{sources.file(id).text(), id};
    if (mapped) lexer.setMapping(mapping.get());
    if (syntax == ValueSyntax::Xml) lexer.setCommentsAllowed(false);
    ValueParser parser{lexer, sink, syntax};
    parser.setParallel(pieceBytes, threads);
    Parsed parsed;
    parsed.ok = parser.parse(type, "f", parsed.value);
    for (const core::Diagnostic& d : sink.all()) parsed.diagnostics += core::formatDiagnostic(d, sources) + "\n";
    parsed.endOffset = lexer.loc().offset;
    parsed.parallelValues = parser.parallelValueCount();
    return parsed;
}

template <class T>
bool sameBits(const FieldValue& a, const FieldValue& b) {
    const auto* x = std::get_if<std::vector<T>>(&a);
    const auto* y = std::get_if<std::vector<T>>(&b);
    return x != nullptr && y != nullptr && x->size() == y->size() &&
           (x->empty() || std::memcmp(x->data(), y->data(), x->size() * sizeof(T)) == 0);
}

// Compares the parse on `threads` threads with the serial one (of a classic text, also the
// parse of its mapped file); returns the parallel result, which the mapped one equals.
template <class T>
Parsed expectSameAsSerial(const std::string& text, FieldType type, std::size_t threads,
                          ValueSyntax syntax = ValueSyntax::Classic) {
    const Parsed serial = parse(text, type, 1, syntax);
    const Parsed parallel = parse(text, type, threads, syntax);
    EXPECT_EQ(serial.parallelValues, 0u);
    EXPECT_EQ(parallel.ok, serial.ok);
    EXPECT_EQ(parallel.diagnostics, serial.diagnostics);
    EXPECT_EQ(parallel.endOffset, serial.endOffset);
    if (serial.ok) {
        EXPECT_TRUE(sameBits<T>(parallel.value, serial.value));
    }
    if (syntax == ValueSyntax::Classic) {
        SCOPED_TRACE("mapped");
        const Parsed mapped = parse(text, type, threads, syntax, true);
        EXPECT_EQ(mapped.parallelValues, parallel.parallelValues);
        EXPECT_EQ(mapped.ok, serial.ok);
        EXPECT_EQ(mapped.diagnostics, serial.diagnostics);
        EXPECT_EQ(mapped.endOffset, serial.endOffset);
        if (serial.ok) {
            EXPECT_TRUE(sameBits<T>(mapped.value, serial.value));
        }
    }
    return parallel;
}

// Numbers in the spellings the fast path reads, and separators of every kind.
class TextMaker {
public:
    explicit TextMaker(unsigned seed) : random_{seed} {}

    std::string number(bool integer) {
        if (integer) {
            static constexpr std::int64_t kMagnitudes[] = {10, 1000, 100000, 2147483647};
            const std::int64_t m = kMagnitudes[pick(4)];
            return std::to_string(std::uniform_int_distribution<std::int64_t>{-m - (m == 2147483647), m}(random_));
        }
        static constexpr const char* kFixed[] = {"0", "-0", "0.5", ".25", "5.", "+0.125", "-12.5", "3e-4",
                                                 "1E5", "-2.5e+3", "0.00094", "1234567.875"};
        if (pick(4) == 0) return kFixed[pick(12)];
        std::string digits = std::to_string(std::uniform_int_distribution<std::int64_t>{0, 99999999999}(random_));
        digits.insert(pick(digits.size() + 1), ".");
        return (pick(2) == 0 ? "-" : "") + digits;
    }
    std::string separator() {
        static constexpr const char* kSeparators[] = {" ", ",", "\n", "\t", "  ", ", ", "\r\n", " ,\n  "};
        return kSeparators[pick(8)];
    }
    std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>{0, n - 1}(random_); }

private:
    std::mt19937 random_;
};

// `count` numbers in brackets, the k-th replaced by replacements[k] where given.
std::string field(const std::vector<std::string>& numbers, TextMaker& maker,
                  const std::vector<std::pair<std::size_t, std::string>>& replacements = {}) {
    std::string text = "[" + maker.separator();
    for (std::size_t i = 0; i < numbers.size(); ++i) {
        std::string token = numbers[i];
        for (const auto& [index, replacement] : replacements)
            if (index == i) token = replacement;
        text += token + maker.separator();
    }
    return text + "]";
}

std::vector<std::string> numbers(TextMaker& maker, std::size_t count, bool integer) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(maker.number(integer));
    return out;
}

struct NumericType {
    const char* name;
    FieldType type;
    std::size_t numbersPerValue;
    bool integer;
    Parsed (*check)(const std::string&, FieldType, std::size_t, ValueSyntax);
};

constexpr NumericType kTypes[] = {
    {"MFInt32", FieldType::MFInt32, 1, true, expectSameAsSerial<std::int32_t>},
    {"MFFloat", FieldType::MFFloat, 1, false, expectSameAsSerial<float>},
    {"MFDouble", FieldType::MFDouble, 1, false, expectSameAsSerial<double>},
    {"MFTime", FieldType::MFTime, 1, false, expectSameAsSerial<nodes::SFTime>},
    {"MFVec2f", FieldType::MFVec2f, 2, false, expectSameAsSerial<glm::vec2>},
    {"MFVec3f", FieldType::MFVec3f, 3, false, expectSameAsSerial<glm::vec3>},
    {"MFVec4f", FieldType::MFVec4f, 4, false, expectSameAsSerial<glm::vec4>},
    {"MFVec2d", FieldType::MFVec2d, 2, false, expectSameAsSerial<glm::dvec2>},
    {"MFVec3d", FieldType::MFVec3d, 3, false, expectSameAsSerial<glm::dvec3>},
    {"MFVec4d", FieldType::MFVec4d, 4, false, expectSameAsSerial<glm::dvec4>},
    {"MFColor", FieldType::MFColor, 3, false, expectSameAsSerial<nodes::SFColor>},
    {"MFColorRGBA", FieldType::MFColorRGBA, 4, false, expectSameAsSerial<nodes::SFColorRGBA>},
    {"MFRotation", FieldType::MFRotation, 4, false, expectSameAsSerial<nodes::Rotation>},
};

// The same as an X3D XML attribute value: the field's text without its brackets.
std::string attribute(const std::string& field) { return field.substr(1, field.size() - 2); }

// Random fields of every numeric type, `seeds` of each, on 2, 3, 4 and 7 threads.
void expectRandomFieldsParallel(ValueSyntax syntax, unsigned seeds) {
    for (const NumericType& t : kTypes) {
        SCOPED_TRACE(t.name);
        for (unsigned seed = 1; seed <= seeds; ++seed) {
            SCOPED_TRACE("seed " + std::to_string(seed));
            TextMaker maker{seed};
            const std::size_t values = 300 + maker.pick(1500);
            const std::string text = field(numbers(maker, values * t.numbersPerValue, t.integer), maker);
            for (const std::size_t threads : {2u, 3u, 4u, 7u}) {
                SCOPED_TRACE("threads " + std::to_string(threads));
                const Parsed parsed =
                    t.check(syntax == ValueSyntax::Xml ? attribute(text) : text, t.type, threads, syntax);
                EXPECT_TRUE(parsed.ok) << parsed.diagnostics;
                EXPECT_EQ(parsed.parallelValues, 1u);
            }
        }
    }
}

TEST(ParallelValues, RandomFieldsOfEveryNumericTypeEqualTheSerialParse) {
    expectRandomFieldsParallel(ValueSyntax::Classic, 6);
}

TEST(ParallelValues, RandomXmlAttributesOfEveryNumericTypeEqualTheSerialParse) {
    expectRandomFieldsParallel(ValueSyntax::Xml, 3);
}

// With pieces of 48 KiB, whether a value ends within two pieces is checked in place over the
// first 64 KiB of a mapped text and through a copy beyond: a value that ends there stays serial,
// a longer one is read in pieces, and both equal the serial parse.
TEST(ParallelValues, MappedValuesEndingPastTheInPlaceCheckEqualTheSerialParse) {
    constexpr std::size_t kBigPieceBytes = std::size_t{48} << 10;
    // 6500 numbers take about 80 KB, 60000 about 740 KB.
    for (const auto& [count, inPieces] : {std::pair{std::size_t{6500}, 0u}, std::pair{std::size_t{60000}, 1u}}) {
        SCOPED_TRACE(count);
        TextMaker maker{11};
        const std::string text = field(numbers(maker, count, false), maker);
        ASSERT_GT(text.size(), std::size_t{64} << 10);
        ASSERT_EQ(text.size() > 2 * kBigPieceBytes, inPieces == 1u) << text.size();
        const Parsed serial = parse(text, FieldType::MFFloat, 1);
        const Parsed mapped = parse(text, FieldType::MFFloat, 2, ValueSyntax::Classic, true, kBigPieceBytes);
        EXPECT_TRUE(serial.ok) << serial.diagnostics;
        EXPECT_EQ(mapped.parallelValues, inPieces);
        EXPECT_EQ(mapped.diagnostics, serial.diagnostics);
        EXPECT_EQ(mapped.endOffset, serial.endOffset);
        EXPECT_TRUE(sameBits<float>(mapped.value, serial.value));
    }
}

TEST(ParallelValues, SmallFieldsStaySerial) {
    TextMaker maker{7};
    // Under two pieces after the first 64 values (read serially to measure the density).
    const std::string text = field(numbers(maker, 64 * 3 + 20, false), maker);
    EXPECT_EQ(expectSameAsSerial<glm::vec3>(text, FieldType::MFVec3f, 4).parallelValues, 0u);
}

TEST(ParallelValues, CountNotAMultipleOfTheComponentsGivesTheSerialError) {
    for (const NumericType& t : kTypes) {
        if (t.numbersPerValue == 1) continue;
        SCOPED_TRACE(t.name);
        TextMaker maker{11};
        const std::string text = field(numbers(maker, 1000 * t.numbersPerValue + 1, t.integer), maker);
        const Parsed parsed = t.check(text, t.type, 3, ValueSyntax::Classic);
        EXPECT_FALSE(parsed.ok);
        EXPECT_NE(parsed.diagnostics.find("found ']'"), std::string::npos) << parsed.diagnostics;
        EXPECT_EQ(parsed.parallelValues, 0u);
    }
}

// Where a replaced token lies: in the first piece, in the last one, and on every token around
// the middle of the text, so that a cut between two pieces falls among them for 2 threads.
std::vector<std::size_t> placements(std::size_t count) {
    std::vector<std::size_t> at = {64 * 4 + 3, count - 2};
    for (std::size_t i = count / 2 - 8; i <= count / 2 + 8; ++i) at.push_back(i);
    return at;
}

TEST(ParallelValues, BadNumbersInAnyPieceGiveTheSerialDiagnostics) {
    // Errors of each reader, and numbers only the general reader takes (valid for some types).
    const char* kFloatTokens[] = {"abc", "1.5x", "1e40", "1e999", "nan", "1..2", "{", "\"s\"", "0x10",
                                  "1.00000000000000000000001", "1e-50", "1e-400", "-inf"};
    const char* kIntegerTokens[] = {"abc", "12x", "2147483648", "-99999999999", "1.5", "0x1F", "007", "+5"};
    for (const NumericType& t : kTypes) {
        SCOPED_TRACE(t.name);
        TextMaker maker{21};
        const std::vector<std::string> base = numbers(maker, 600 * t.numbersPerValue, t.integer);
        const auto tokens = t.integer ? std::vector<std::string>(std::begin(kIntegerTokens), std::end(kIntegerTokens))
                                      : std::vector<std::string>(std::begin(kFloatTokens), std::end(kFloatTokens));
        for (const std::string& token : tokens) {
            for (const std::size_t at : placements(base.size())) {
                SCOPED_TRACE(token + " at number " + std::to_string(at));
                TextMaker separators{static_cast<unsigned>(at)};
                const Parsed parsed = t.check(field(base, separators, {{at, token}}), t.type, 2, ValueSyntax::Classic);
                // Pieces are kept exactly when the serial parse has nothing to say.
                EXPECT_EQ(parsed.parallelValues, parsed.diagnostics.empty() ? 1u : 0u);
                if (token == "abc") {
                    EXPECT_FALSE(parsed.ok);
                }
            }
        }
    }
}

TEST(ParallelValues, CommentsInsideTheFieldFallBack) {
    TextMaker maker{5};
    const std::vector<std::string> base = numbers(maker, 3000, false);
    for (const std::size_t at : placements(base.size())) {
        SCOPED_TRACE(at);
        const std::string text = field(base, maker, {{at, base[at] + " # a comment ] with a bracket\n"}});
        const Parsed parsed = expectSameAsSerial<glm::vec3>(text, FieldType::MFVec3f, 2);
        EXPECT_TRUE(parsed.ok) << parsed.diagnostics;
        EXPECT_EQ(parsed.parallelValues, 0u);
    }
}

TEST(ParallelValues, MissingCloseBracketGivesTheSerialError) {
    TextMaker maker{9};
    std::string text = field(numbers(maker, 3000, true), maker);
    text.erase(text.find(']'));
    const Parsed parsed = expectSameAsSerial<std::int32_t>(text, FieldType::MFInt32, 2);
    EXPECT_FALSE(parsed.ok);
    EXPECT_EQ(parsed.parallelValues, 0u);
}

TEST(ParallelValues, BadTokensInXmlAttributesGiveTheSerialDiagnostics) {
    TextMaker maker{31};
    const std::vector<std::string> base = numbers(maker, 3 * 900, false);
    // '#' is no comment in XML and ']' no end: both are bad numbers there.
    for (const char* token : {"abc", "1e40", "#", "]", "[", "1..2"}) {
        for (const std::size_t at : placements(base.size())) {
            SCOPED_TRACE(std::string{token} + " at number " + std::to_string(at));
            TextMaker separators{static_cast<unsigned>(at)};
            const Parsed parsed = expectSameAsSerial<glm::vec3>(attribute(field(base, separators, {{at, token}})),
                                                                FieldType::MFVec3f, 2, ValueSyntax::Xml);
            EXPECT_FALSE(parsed.diagnostics.empty());
            EXPECT_EQ(parsed.parallelValues, 0u);
        }
    }
}

// A whole world: the same node tree and the same diagnostics, including one after the big
// fields (their end must be found exactly) and a bad value that keeps the field's default.
const nodes::Node* geometryOf(const Loaded& loaded) {
    const nodes::Node* shape = loaded.scene->roots().empty() ? nullptr : loaded.scene->roots()[0];
    const nodes::SFNode* geometry = shape != nullptr ? shape->find<nodes::SFNode>("geometry") : nullptr;
    return geometry != nullptr ? *geometry : nullptr;
}

TEST(ParallelValues, WorldsLoadTheSameOnSeveralThreads) {
    TextMaker maker{3};
    const std::vector<std::string> points = numbers(maker, 3 * 4000, false);
    const std::vector<std::string> indices = numbers(maker, 6000, true);
    for (const std::size_t broken : {std::size_t{0}, std::size_t{6001}}) {
        SCOPED_TRACE(broken);
        std::vector<std::pair<std::size_t, std::string>> replacements;
        if (broken != 0) replacements.emplace_back(broken, "x");
        const std::string world = "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet {\n  coord Coordinate { point " +
                                  field(points, maker, replacements) + " }\n  coordIndex " + field(indices, maker) +
                                  "\n  bogus 1\n} }\n";
        LoadOptions serialOptions;
        serialOptions.parseThreads = 1;
        LoadOptions parallelOptions;
        parallelOptions.parallelPieceBytes = kPieceBytes;
        parallelOptions.parseThreads = 3;
        const auto serial = loadText(world, serialOptions);
        const auto parallel = loadText(world, parallelOptions);
        EXPECT_EQ(parallel->text(), serial->text());
        EXPECT_NE(serial->text().find("'bogus'"), std::string::npos) << serial->text();
        const nodes::Node* a = geometryOf(*serial);
        const nodes::Node* b = geometryOf(*parallel);
        ASSERT_TRUE(a != nullptr && b != nullptr);
        const nodes::MFInt32* serialIndices = a->find<nodes::MFInt32>("coordIndex");
        const nodes::MFInt32* parallelIndices = b->find<nodes::MFInt32>("coordIndex");
        ASSERT_TRUE(serialIndices != nullptr && parallelIndices != nullptr);
        EXPECT_EQ(serialIndices->size(), indices.size());
        EXPECT_EQ(*parallelIndices, *serialIndices);
        const nodes::SFNode* serialCoord = a->find<nodes::SFNode>("coord");
        const nodes::SFNode* parallelCoord = b->find<nodes::SFNode>("coord");
        ASSERT_TRUE(serialCoord != nullptr && parallelCoord != nullptr && *serialCoord != nullptr &&
                    *parallelCoord != nullptr);
        const nodes::MFVec3f* serialPoints = (*serialCoord)->find<nodes::MFVec3f>("point");
        const nodes::MFVec3f* parallelPoints = (*parallelCoord)->find<nodes::MFVec3f>("point");
        ASSERT_TRUE(serialPoints != nullptr && parallelPoints != nullptr);
        EXPECT_EQ(serialPoints->size(), broken != 0 ? 0u : points.size() / 3);
        EXPECT_TRUE(sameBits<glm::vec3>(nodes::FieldValue{*parallelPoints}, nodes::FieldValue{*serialPoints}));
    }
}

}  // namespace
}  // namespace bumpview::parser::test
