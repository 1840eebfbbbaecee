#include "core/io/e57/E57Schema.h"

#include "core/io/IoSupport.h"
#include "core/io/e57/E57PagedFile.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <limits>

namespace scantag::io::e57 {

namespace fs = std::filesystem;

bool Field::declaredRange(double& lo, double& hi) const {
    if (isInteger()) {
        const double a = double(minimum) * scale + offset, b = double(maximum) * scale + offset;
        lo = std::min(a, b);
        hi = std::max(a, b);
        return true;
    }
    if (floatMinimum && floatMaximum) {
        lo = *floatMinimum;
        hi = *floatMaximum;
        return true;
    }
    return false;
}

int ScanDesc::fieldIndex(std::string_view fieldName) const {
    for (std::size_t i = 0; i < fields.size(); ++i)
        if (fields[i].name == fieldName) return int(i);
    return -1;
}

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r' || s.front() == '\n')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n')) s.remove_suffix(1);
    return s;
}

template <typename T>
bool parseNumber(std::string_view s, T& out) {
    s = trim(s);
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    if (s.empty()) return false;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && p == s.data() + s.size();
}

class Interpreter {
public:
    explicit Interpreter(const fs::path& file) : file_(file) {}

    Error bad(const XmlElement& e, std::string_view what, ErrorCode code = ErrorCode::MalformedFile) const {
        return detail::fileError(code, kReader, file_, "XML byte " + std::to_string(e.offset) + " (" + e.name + ")", what);
    }
    static std::string_view typeOf(const XmlElement& e) {
        const std::string* t = e.attribute("type");
        return t ? std::string_view(*t) : std::string_view();
    }

    // The value of an Integer, ScaledInteger or Float element (E57: empty means 0).
    Result<double> number(const XmlElement& e) const {
        const std::string_view type = typeOf(e);
        const std::string_view text = trim(e.text);
        if (type == "Integer" || type == "ScaledInteger") {
            std::int64_t raw = 0;
            if (!text.empty() && !parseNumber(text, raw)) return bad(e, "'" + std::string(text.substr(0, 40)) + "' is not an integer");
            if (type == "Integer") return double(raw);
            double scale = 1, offset = 0;
            if (auto s = attrDouble(e, "scale", scale); !s) return s.error();
            if (auto s = attrDouble(e, "offset", offset); !s) return s.error();
            return double(raw) * scale + offset;
        }
        if (type == "Float") {
            double v = 0;
            if (!text.empty() && !parseNumber(text, v)) return bad(e, "'" + std::string(text.substr(0, 40)) + "' is not a number");
            return v;
        }
        return bad(e, "expected a number element, found type '" + std::string(type) + "'");
    }
    // A child's numeric value, or `fallback` if the child is absent.
    Result<double> childNumber(const XmlElement& parent, std::string_view name, double fallback) const {
        const XmlElement* c = parent.child(name);
        if (!c) return fallback;
        return number(*c);
    }
    static std::string childString(const XmlElement& parent, std::string_view name) {
        const XmlElement* c = parent.child(name);
        return c && typeOf(*c) == "String" ? c->text : std::string();
    }

    Status attrDouble(const XmlElement& e, std::string_view key, double& out) const {
        const std::string* a = e.attribute(key);
        if (!a) return {};
        if (!parseNumber(*a, out) || !std::isfinite(out))
            return bad(e, "attribute " + std::string(key) + "='" + a->substr(0, 40) + "' is not a finite number");
        return {};
    }
    Status attrInt(const XmlElement& e, std::string_view key, std::int64_t& out) const {
        const std::string* a = e.attribute(key);
        if (!a) return {};
        if (!parseNumber(*a, out)) return bad(e, "attribute " + std::string(key) + "='" + a->substr(0, 40) + "' is not a 64-bit integer");
        return {};
    }
    Status attrUnsigned(const XmlElement& e, std::string_view key, std::uint64_t& out, bool required) const {
        const std::string* a = e.attribute(key);
        if (!a) return required ? Status(bad(e, "attribute '" + std::string(key) + "' is missing")) : Status();
        if (!parseNumber(*a, out)) return bad(e, "attribute " + std::string(key) + "='" + a->substr(0, 40) + "' is not an unsigned integer");
        return {};
    }

    Status prototypeFields(const XmlElement& node, const std::string& prefix, std::vector<Field>& out) const {
        for (const XmlElement& c : node.children) {
            const std::string name = prefix.empty() ? c.name : prefix + "/" + c.name;
            const std::string_view type = typeOf(c);
            if (type == "Structure") {
                if (auto s = prototypeFields(c, name, out); !s) return s;
                continue;
            }
            Field f;
            f.name = name;
            if (type == "Integer" || type == "ScaledInteger") {
                f.type = type == "Integer" ? FieldType::Integer : FieldType::ScaledInteger;
                f.minimum = std::numeric_limits<std::int64_t>::min();
                f.maximum = std::numeric_limits<std::int64_t>::max();
                if (auto s = attrInt(c, "minimum", f.minimum); !s) return s;
                if (auto s = attrInt(c, "maximum", f.maximum); !s) return s;
                if (f.maximum < f.minimum) return bad(c, "prototype field '" + name + "' has maximum < minimum");
                if (f.type == FieldType::ScaledInteger) {
                    if (auto s = attrDouble(c, "scale", f.scale); !s) return s;
                    if (auto s = attrDouble(c, "offset", f.offset); !s) return s;
                }
                // Unsigned arithmetic: max - min of two int64 always fits in uint64.
                f.bits = int(std::bit_width(std::uint64_t(f.maximum) - std::uint64_t(f.minimum)));
            } else if (type == "Float") {
                const std::string* precision = c.attribute("precision");
                if (!precision || *precision == "double") f.type = FieldType::Float64;
                else if (*precision == "single") f.type = FieldType::Float32;
                else return bad(c, "precision='" + precision->substr(0, 20) + "' is neither 'single' nor 'double'");
                double v = 0;
                if (c.attribute("minimum")) {
                    if (auto s = attrDouble(c, "minimum", v); !s) return s;
                    f.floatMinimum = v;
                }
                if (c.attribute("maximum")) {
                    if (auto s = attrDouble(c, "maximum", v); !s) return s;
                    f.floatMaximum = v;
                }
            } else {
                return bad(c, "prototype field '" + name + "' has type '" + std::string(type.substr(0, 20)) +
                                  "', which point records cannot be read with (only Integer, ScaledInteger, Float)",
                           ErrorCode::UnsupportedFormat);
            }
            out.push_back(std::move(f));
        }
        return {};
    }

    Status limits(const XmlElement& scan, std::string_view group, std::string_view minName, std::string_view maxName, Limits& out) const {
        const XmlElement* g = scan.child(group);
        if (!g) return {};
        const XmlElement* lo = g->child(minName);
        const XmlElement* hi = g->child(maxName);
        if (!lo || !hi) return {};
        auto a = number(*lo);
        if (!a) return a.error();
        auto b = number(*hi);
        if (!b) return b.error();
        out.present = true;
        out.minimum = *a;
        out.maximum = *b;
        return {};
    }

    Status pose(const XmlElement& scan, Eigen::Isometry3d& out) const {
        const XmlElement* p = scan.child("pose");
        if (!p) return {};
        if (const XmlElement* r = p->child("rotation")) {
            double q[4];
            const char* names[4] = {"w", "x", "y", "z"};
            for (int i = 0; i < 4; ++i) {
                auto v = childNumber(*r, names[i], 0.0);
                if (!v) return v.error();
                q[i] = *v;
            }
            const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            if (!std::isfinite(norm) || norm < 1e-12) return bad(*r, "rotation quaternion is zero or not finite");
            // Writers round the quaternion (and some store non-unit ones); the rotation is its direction.
            out.linear() = Eigen::Quaterniond(q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm).toRotationMatrix();
        }
        if (const XmlElement* t = p->child("translation")) {
            Eigen::Vector3d v;
            const char* names[3] = {"x", "y", "z"};
            for (int i = 0; i < 3; ++i) {
                auto n = childNumber(*t, names[i], 0.0);
                if (!n) return n.error();
                v[i] = *n;
            }
            if (!v.allFinite()) return bad(*t, "translation is not finite");
            out.translation() = v;
        }
        return {};
    }

    Result<ScanDesc> scan(const XmlElement& e) const {
        if (typeOf(e) != "Structure") return bad(e, "data3D entry is not a Structure");
        ScanDesc d;
        d.xmlOffset = e.offset;
        d.name = childString(e, "name");
        d.guid = childString(e, "guid");
        d.description = childString(e, "description");
        const XmlElement* points = e.child("points");
        if (!points || typeOf(*points) != "CompressedVector") return bad(e, "scan has no 'points' CompressedVector");
        if (auto s = attrUnsigned(*points, "fileOffset", d.sectionPhysicalOffset, true); !s) return s.error();
        if (auto s = attrUnsigned(*points, "recordCount", d.recordCount, true); !s) return s.error();
        const XmlElement* proto = points->child("prototype");
        if (!proto || typeOf(*proto) != "Structure")
            return bad(*points, "'points' has no Structure prototype", proto ? ErrorCode::UnsupportedFormat : ErrorCode::MalformedFile);
        if (auto s = prototypeFields(*proto, {}, d.fields); !s) return s.error();
        if (d.fields.size() > 65535) return bad(*proto, "more than 65535 prototype fields");
        if (const XmlElement* codecs = points->child("codecs"); codecs && !codecs->children.empty())
            return bad(*codecs, "compression codecs other than the default bit-pack codec are not supported", ErrorCode::UnsupportedFormat);
        if (auto s = pose(e, d.pose); !s) return s.error();
        if (const XmlElement* ib = e.child("indexBounds")) {
            double v[4];
            const char* names[4] = {"rowMinimum", "rowMaximum", "columnMinimum", "columnMaximum"};
            for (int i = 0; i < 4; ++i) {
                auto n = childNumber(*ib, names[i], 0.0);
                if (!n) return n.error();
                v[i] = *n;
            }
            // Beyond 2^31 a grid could never be allocated anyway; such bounds are treated as absent.
            if (v[1] >= v[0] && v[3] >= v[2] && std::abs(v[0]) < 2e9 && std::abs(v[1]) < 2e9 && std::abs(v[2]) < 2e9 &&
                std::abs(v[3]) < 2e9) {
                d.indexBounds = {true, std::int64_t(v[0]), std::int64_t(v[1]), std::int64_t(v[2]), std::int64_t(v[3])};
            }
        }
        if (auto s = limits(e, "intensityLimits", "intensityMinimum", "intensityMaximum", d.intensity); !s) return s.error();
        if (auto s = limits(e, "colorLimits", "colorRedMinimum", "colorRedMaximum", d.red); !s) return s.error();
        if (auto s = limits(e, "colorLimits", "colorGreenMinimum", "colorGreenMaximum", d.green); !s) return s.error();
        if (auto s = limits(e, "colorLimits", "colorBlueMinimum", "colorBlueMaximum", d.blue); !s) return s.error();
        return d;
    }

    Result<ImageDesc> image(const XmlElement& e) const {
        if (typeOf(e) != "Structure") return bad(e, "images2D entry is not a Structure");
        ImageDesc d;
        d.name = childString(e, "name");
        d.guid = childString(e, "guid");
        d.associatedData3DGuid = childString(e, "associatedData3DGuid");
        for (const char* rep : {"visualReferenceRepresentation", "pinholeRepresentation", "sphericalRepresentation",
                                "cylindricalRepresentation"}) {
            const XmlElement* r = e.child(rep);
            if (!r) continue;
            d.representation = rep;
            auto w = childNumber(*r, "imageWidth", 0.0);
            if (!w) return w.error();
            auto h = childNumber(*r, "imageHeight", 0.0);
            if (!h) return h.error();
            if (*w < 0 || *h < 0 || *w > 1e9 || *h > 1e9) return bad(*r, "image size is negative or absurd");
            d.width = std::int64_t(*w);
            d.height = std::int64_t(*h);
            for (const char* fmt : {"jpegImage", "pngImage"})
                if (const XmlElement* blob = r->child(fmt)) {
                    d.imageFormat = fmt;
                    if (auto s = attrUnsigned(*blob, "length", d.blobBytes, false); !s) return s.error();
                }
            break;
        }
        return d;
    }

    Result<Document> document(const XmlElement& root) const {
        if (typeOf(root) != "Structure") return bad(root, "the root element is not a Structure");
        Document doc;
        doc.guid = childString(root, "guid");
        doc.libraryVersion = childString(root, "e57LibraryVersion");
        auto major = childNumber(root, "versionMajor", 0.0);
        if (!major) return major.error();
        auto minor = childNumber(root, "versionMinor", 0.0);
        if (!minor) return minor.error();
        doc.versionMajor = std::int64_t(std::clamp(*major, -1e9, 1e9));
        doc.versionMinor = std::int64_t(std::clamp(*minor, -1e9, 1e9));
        if (const XmlElement* d3 = root.child("data3D")) {
            if (typeOf(*d3) != "Vector") return bad(*d3, "data3D is not a Vector");
            for (const XmlElement& c : d3->children) {
                auto s = scan(c);
                if (!s) return s.error();
                doc.scans.push_back(std::move(s.value()));
            }
        }
        if (const XmlElement* im = root.child("images2D")) {
            if (typeOf(*im) != "Vector") return bad(*im, "images2D is not a Vector");
            for (const XmlElement& c : im->children) {
                auto s = image(c);
                if (!s) return s.error();
                doc.images.push_back(std::move(s.value()));
            }
        }
        return doc;
    }

private:
    const fs::path& file_;
};

} // namespace

Result<Document> interpretXml(const XmlElement& root, const fs::path& file) { return Interpreter(file).document(root); }

} // namespace scantag::io::e57
