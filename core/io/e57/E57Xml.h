#pragma once
// Private to the E57 reader: a small, strict XML parser for the E57 XML section.
// Supports elements, attributes, character data, CDATA, comments, processing instructions and the
// predefined and numeric character references. A DOCTYPE (DTD) is refused, so there is no entity
// expansion to abuse. Nesting deeper than kMaxDepth is refused, so input cannot exhaust the stack.
// Names keep their namespace prefix ("nor:normalX"); namespaces are not resolved.
#include "core/base/Result.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace scantag::io::e57 {

struct XmlElement {
    std::string name;
    std::vector<std::pair<std::string, std::string>> attributes;
    std::string text; // all character data and CDATA directly inside this element, references decoded
    std::vector<XmlElement> children;
    std::size_t offset = 0; // byte offset of '<' within the XML text

    const std::string* attribute(std::string_view key) const;
    const XmlElement* child(std::string_view childName) const; // the first with that name
};

inline constexpr int kMaxXmlDepth = 64;

// On failure the error's message is "<position>: <problem>" relative to the XML text, e.g.
// "XML byte 120: element 'points' is closed by '</point>'"; the caller adds reader and file.
struct XmlFailure {
    std::size_t offset = 0;
    std::string what;
};

// Parses one document; `root` receives its root element.
bool parseXml(std::string_view text, XmlElement& root, XmlFailure& failure);

} // namespace scantag::io::e57
