#include "core/io/e57/E57Xml.h"

#include <algorithm>
#include <charconv>

namespace scantag::io::e57 {

const std::string* XmlElement::attribute(std::string_view key) const {
    for (const auto& [k, v] : attributes)
        if (k == key) return &v;
    return nullptr;
}

const XmlElement* XmlElement::child(std::string_view childName) const {
    for (const auto& c : children)
        if (c.name == childName) return &c;
    return nullptr;
}

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
bool isNameChar(char c) {
    const auto u = static_cast<unsigned char>(c);
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == ':' || c == '-' ||
           c == '.' || u >= 0x80;
}

void appendUtf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
        out += char(cp);
    } else if (cp < 0x800) {
        out += char(0xC0 | (cp >> 6));
        out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += char(0xE0 | (cp >> 12));
        out += char(0x80 | ((cp >> 6) & 0x3F));
        out += char(0x80 | (cp & 0x3F));
    } else {
        out += char(0xF0 | (cp >> 18));
        out += char(0x80 | ((cp >> 12) & 0x3F));
        out += char(0x80 | ((cp >> 6) & 0x3F));
        out += char(0x80 | (cp & 0x3F));
    }
}

class Parser {
public:
    Parser(std::string_view t, XmlFailure& f) : t_(t), fail_(f) {}

    bool document(XmlElement& root) {
        if (t_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
        if (!misc()) return false;
        if (pos_ >= t_.size() || t_[pos_] != '<') return failAt(pos_, "no root element");
        if (!element(root, 1)) return false;
        if (!misc()) return false;
        if (pos_ < t_.size()) return failAt(pos_, "content after the root element");
        return true;
    }

private:
    bool failAt(std::size_t at, std::string what) {
        fail_.offset = at;
        fail_.what = std::move(what);
        return false;
    }
    bool starts(std::string_view s) const { return t_.substr(pos_, s.size()) == s; }
    void skipSpace() {
        while (pos_ < t_.size() && isSpace(t_[pos_])) ++pos_;
    }
    // Skips past `terminator`; false if the text ends first.
    bool skipPast(std::string_view terminator, std::string_view construct) {
        const std::size_t at = pos_;
        const std::size_t e = t_.find(terminator, pos_);
        if (e == std::string_view::npos) return failAt(at, "unterminated " + std::string(construct));
        pos_ = e + terminator.size();
        return true;
    }
    // Whitespace, comments and processing instructions around the root element.
    bool misc() {
        for (;;) {
            skipSpace();
            if (starts("<?")) {
                if (!skipPast("?>", "processing instruction")) return false;
            } else if (starts("<!--")) {
                if (!skipPast("-->", "comment")) return false;
            } else if (starts("<!DOCTYPE") || starts("<!doctype")) {
                return failAt(pos_, "DOCTYPE declarations are not supported in E57 XML");
            } else {
                return true;
            }
        }
    }
    bool name(std::string& out) {
        const std::size_t b = pos_;
        while (pos_ < t_.size() && isNameChar(t_[pos_])) ++pos_;
        if (pos_ == b) return failAt(b, "expected a name");
        out.assign(t_.substr(b, pos_ - b));
        return true;
    }
    // Decodes character data in [b, e) into out.
    bool decode(std::size_t b, std::size_t e, std::string& out) {
        while (b < e) {
            // Searches stay inside [b, e): scanning to the end of the document for every text run
            // would make a large XML section quadratic.
            const std::size_t rel = t_.substr(b, e - b).find('&');
            if (rel == std::string_view::npos) {
                out.append(t_.substr(b, e - b));
                return true;
            }
            const std::size_t amp = b + rel;
            out.append(t_.substr(b, amp - b));
            const std::size_t semiRel = t_.substr(amp, std::min<std::size_t>(e - amp, 16)).find(';');
            if (semiRel == std::string_view::npos) return failAt(amp, "unterminated character reference");
            const std::size_t semi = amp + semiRel;
            const std::string_view ref = t_.substr(amp + 1, semi - amp - 1);
            if (ref == "lt") out += '<';
            else if (ref == "gt") out += '>';
            else if (ref == "amp") out += '&';
            else if (ref == "quot") out += '"';
            else if (ref == "apos") out += '\'';
            else if (ref.size() >= 2 && ref[0] == '#') {
                const bool hex = ref[1] == 'x' || ref[1] == 'X';
                const std::string_view digits = ref.substr(hex ? 2 : 1);
                std::uint32_t cp = 0;
                auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), cp, hex ? 16 : 10);
                if (digits.empty() || ec != std::errc() || p != digits.data() + digits.size() || cp == 0 || cp > 0x10FFFF ||
                    (cp >= 0xD800 && cp <= 0xDFFF))
                    return failAt(amp, "bad character reference '&" + std::string(ref) + ";'");
                appendUtf8(out, cp);
            } else {
                return failAt(amp, "unknown entity '&" + std::string(ref.substr(0, 20)) + ";' (no DTD entities in E57)");
            }
            b = semi + 1;
        }
        return true;
    }
    bool attributes(XmlElement& el) {
        for (;;) {
            const std::size_t before = pos_;
            skipSpace();
            if (pos_ >= t_.size()) return failAt(el.offset, "file ends inside the start tag of '" + el.name + "'");
            const char c = t_[pos_];
            if (c == '>' || c == '/') return true;
            if (pos_ == before) return failAt(pos_, "expected whitespace before an attribute in '" + el.name + "'");
            std::string key;
            if (!name(key)) return false;
            skipSpace();
            if (pos_ >= t_.size() || t_[pos_] != '=') return failAt(pos_, "attribute '" + key + "' has no '='");
            ++pos_;
            skipSpace();
            if (pos_ >= t_.size() || (t_[pos_] != '"' && t_[pos_] != '\'')) return failAt(pos_, "attribute '" + key + "' is not quoted");
            const char q = t_[pos_++];
            const std::size_t e = t_.find(q, pos_);
            if (e == std::string_view::npos) return failAt(pos_, "unterminated value of attribute '" + key + "'");
            if (t_.substr(pos_, e - pos_).find('<') != std::string_view::npos) return failAt(pos_, "'<' inside attribute '" + key + "'");
            if (el.attribute(key)) return failAt(pos_, "attribute '" + key + "' repeated in '" + el.name + "'");
            std::string value;
            if (!decode(pos_, e, value)) return false;
            el.attributes.emplace_back(std::move(key), std::move(value));
            pos_ = e + 1;
        }
    }
    bool element(XmlElement& el, int depth) {
        if (depth > kMaxXmlDepth) return failAt(pos_, "elements nested deeper than " + std::to_string(kMaxXmlDepth) + " levels");
        el.offset = pos_;
        ++pos_; // '<'
        if (!name(el.name)) return false;
        if (!attributes(el)) return false;
        if (t_[pos_] == '/') {
            if (pos_ + 1 >= t_.size() || t_[pos_ + 1] != '>') return failAt(pos_, "expected '/>'");
            pos_ += 2;
            return true;
        }
        ++pos_; // '>'
        for (;;) {
            const std::size_t lt = t_.find('<', pos_);
            if (lt == std::string_view::npos) return failAt(el.offset, "element '" + el.name + "' is never closed");
            if (!decode(pos_, lt, el.text)) return false;
            pos_ = lt;
            if (starts("</")) {
                pos_ += 2;
                std::string closing;
                if (!name(closing)) return false;
                if (closing != el.name)
                    return failAt(lt, "element '" + el.name + "' (byte " + std::to_string(el.offset) + ") is closed by '</" + closing + ">'");
                skipSpace();
                if (pos_ >= t_.size() || t_[pos_] != '>') return failAt(pos_, "expected '>' after '</" + closing + "'");
                ++pos_;
                return true;
            }
            if (starts("<![CDATA[")) {
                const std::size_t b = pos_ + 9;
                const std::size_t e = t_.find("]]>", b);
                if (e == std::string_view::npos) return failAt(pos_, "unterminated CDATA section");
                el.text.append(t_.substr(b, e - b));
                pos_ = e + 3;
            } else if (starts("<!--")) {
                if (!skipPast("-->", "comment")) return false;
            } else if (starts("<?")) {
                if (!skipPast("?>", "processing instruction")) return false;
            } else if (starts("<!")) {
                return failAt(pos_, "unsupported markup declaration inside '" + el.name + "'");
            } else {
                el.children.emplace_back();
                if (!element(el.children.back(), depth + 1)) return false;
            }
        }
    }

    std::string_view t_;
    XmlFailure& fail_;
    std::size_t pos_ = 0;
};

} // namespace

bool parseXml(std::string_view text, XmlElement& root, XmlFailure& failure) { return Parser(text, failure).document(root); }

} // namespace scantag::io::e57
