#pragma once

#include <string>
#include <string_view>

#include "nodes/scene.h"
#include "parser/url_rebase.h"

namespace bumpview::parser {

/// Writes `scene` in the classic encoding: VRML 2.0 (`#VRML V2.0 utf8`, VRML
/// access and field spellings) or X3D classic (ISO/IEC 19776-2). The output is
/// canonical (spec/nodes.md, "Conversion"): header, PROTOs, root nodes, IMPORT/EXPORT,
/// ROUTEs; 2-space indentation, one field per line, fields in declaration
/// order, only the fields the file set (Node::isSet), DEF on first occurrence
/// and USE after, floats in their shortest round-trip form. PROTO instances
/// and Inlines are written as themselves, never as their expansion. `urls` rewrites relative
/// URLs for a file written into another folder (the default keeps them).
/// Expects: encoding is Vrml2 or X3dClassic.
std::string writeClassic(const nodes::Scene& scene, nodes::Encoding encoding, const UrlRebase& urls = {});

/// Writes `scene` in the X3D XML encoding (ISO/IEC 19776-1), with the same
/// canonical rules; containerField only where it differs from the node type's.
std::string writeXml(const nodes::Scene& scene, const UrlRebase& urls = {});

/// writeClassic or writeXml, by encoding.
std::string writeScene(const nodes::Scene& scene, nodes::Encoding encoding, const UrlRebase& urls = {});

/// The encoding a file name asks for: `.wrl` VRML 2.0, `.x3dv` X3D classic,
/// `.x3d` X3D XML, each optionally followed by `.gz`; `.x3dz`/`.x3dvz` are the
/// gzip forms of `.x3d`/`.x3dv`. Returns false for any other name.
bool encodingForPath(std::string_view path, nodes::Encoding& encoding, bool& gzip);

/// `bytes` as a gzip stream (RFC 1952) with a zero timestamp, so equal input
/// gives equal output.
std::string gzipCompress(std::string_view bytes);

/// One non-node field value as written after its field name. Classic: MF values in
/// `[ ]` (several values one per line, or ten numbers per line, indented by
/// `indent` + 2 spaces), quoted strings, TRUE/FALSE. XML: the attribute text
/// before XML escaping (MFString quoted, SFString bare, true/false).
/// Expects: the value is neither SFNode nor MFNode.
std::string formatFieldValue(const nodes::FieldValue& value, nodes::Encoding encoding, int indent = 0);


/// The VRML 2.0 name of a field where it differs from X3D (Switch 'children'
/// is 'choice', LOD 'children' is 'level', Collision 'enabled' is 'collide');
/// otherwise `x3dName`.
std::string_view vrml2FieldName(std::string_view nodeType, std::string_view x3dName);
/// The X3D name of a VRML 2.0 field name (the inverse of vrml2FieldName).
std::string_view x3dFieldNameFromVrml2(std::string_view nodeType, std::string_view vrml2Name);

}  // namespace bumpview::parser
