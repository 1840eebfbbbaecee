#include "widgets/panels/TagFields.h"

#include "core/rfid/EpcDecoder.h"
#include "widgets/shell/TagCollection.h"

#include <QCoreApplication>
#include <QLocale>
#include <QRegularExpression>
#include <QStringList>

#include <cmath>
#include <limits>

namespace scantag::widgets {

namespace {

using rfid::Field;

QString tr(const char* s) { return QCoreApplication::translate("TagFields", s); }

constexpr double kMaxLengthM = 100.0;
constexpr double kMaxAreaM2 = 10'000.0;
constexpr double kMaxVolumeM3 = 1'000'000.0;
constexpr int kMaxOpenings = 10'000;
constexpr double kMinRssiDbm = -150.0, kMaxRssiDbm = 30.0;
constexpr int kMaxAntenna = 65'535;
constexpr double kMaxCoordM = 1e8; // georeferenced coordinates (UTM northings ~1e7) fit

std::optional<Field> dimensionField(TagColumn c) {
    switch (c) {
    case TagColumn::LengthM: return Field::LengthM;
    case TagColumn::WidthM: return Field::WidthM;
    case TagColumn::HeightM: return Field::HeightM;
    case TagColumn::DepthM: return Field::DepthM;
    case TagColumn::AreaM2: return Field::AreaM2;
    case TagColumn::VolumeM3: return Field::VolumeM3;
    case TagColumn::LegLengthM: return Field::LegLengthM;
    case TagColumn::LegSeparationM: return Field::LegSeparationM;
    default: return std::nullopt;
    }
}

QString number(double v) { return QString::number(v, 'g', QLocale::FloatingPointShortest); }

// A number with an optional unit; the factor converts to the stored unit. Units are matched
// case-sensitively where case matters (mm vs Mm is not a thing we accept anyway).
struct UnitChoice {
    const char* unit;
    double factor;
};
const UnitChoice kLengthUnits[] = {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}};
const UnitChoice kAreaUnits[] = {{"m2", 1.0}, {"m²", 1.0}, {"cm2", 1e-4}, {"cm²", 1e-4}};
const UnitChoice kVolumeUnits[] = {{"m3", 1.0}, {"m³", 1.0}, {"l", 1e-3}, {"L", 1e-3}};
const UnitChoice kRssiUnits[] = {{"dBm", 1.0}};

template <std::size_t N>
std::optional<double> parseQuantity(const QString& text, const UnitChoice (&units)[N], const QString& title, QString& error) {
    static const QRegularExpression re(QStringLiteral("^\\s*([-+]?[0-9]*\\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\\s*(\\S*)\\s*$"));
    const auto m = re.match(text);
    if (!m.hasMatch()) {
        error = tr("%1: '%2' is not a number").arg(title, text.trimmed());
        return std::nullopt;
    }
    bool ok = false;
    const double v = m.captured(1).toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        error = tr("%1: '%2' is not a finite number").arg(title, text.trimmed());
        return std::nullopt;
    }
    const QString unit = m.captured(2);
    if (unit.isEmpty()) return v;
    QStringList accepted;
    for (const UnitChoice& u : units) {
        if (unit == QString::fromUtf8(u.unit)) return v * u.factor;
        accepted << QString::fromUtf8(u.unit);
    }
    error = tr("%1: unit '%2' is not accepted (use %3)").arg(title, unit, accepted.join(QStringLiteral(", ")));
    return std::nullopt;
}

std::optional<long long> parseCount(const QString& text, const QString& title, QString& error) {
    bool ok = false;
    const long long v = text.trimmed().toLongLong(&ok);
    if (!ok) {
        error = tr("%1: '%2' is not a whole number").arg(title, text.trimmed());
        return std::nullopt;
    }
    return v;
}

// "needs X" issues are the only ones a record may keep (after an element change).
bool isMissingRequired(const rfid::TagRecord& t, const rfid::TagIssue& issue) {
    const rfid::ElementRule& rule = rfid::elementRule(t.element);
    for (int i = 0; i < rfid::kFieldCount; ++i)
        if (rfid::columnName(Field(i)) == issue.column) return rule.required[std::size_t(i)] && !t.has(Field(i));
    return issue.column == "kind" && rule.kindRequired && t.kind == rfid::Kind::None;
}

QString issueText(const rfid::TagIssue& issue) {
    return QString::fromStdString(issue.column) + QStringLiteral(": ") + QString::fromStdString(issue.problem);
}

} // namespace

QString tagColumnHeader(TagColumn c) {
    switch (c) {
    case TagColumn::Epc: return tr("EPC");
    case TagColumn::Label: return tr("Label");
    case TagColumn::Status: return tr("Status");
    case TagColumn::Element: return tr("Element");
    case TagColumn::Kind: return tr("Kind");
    case TagColumn::LengthM: return tr("Length (m)");
    case TagColumn::WidthM: return tr("Width (m)");
    case TagColumn::HeightM: return tr("Height (m)");
    case TagColumn::DepthM: return tr("Depth (m)");
    case TagColumn::AreaM2: return tr("Area (m²)");
    case TagColumn::VolumeM3: return tr("Volume (m³)");
    case TagColumn::LegLengthM: return tr("Leg length (m)");
    case TagColumn::LegSeparationM: return tr("Leg separation (m)");
    case TagColumn::Openings: return tr("Openings");
    case TagColumn::Colour: return tr("Colour");
    case TagColumn::X: return tr("x (m)");
    case TagColumn::Y: return tr("y (m)");
    case TagColumn::Z: return tr("z (m)");
    case TagColumn::RssiDbm: return tr("RSSI (dBm)");
    case TagColumn::Antenna: return tr("Antenna");
    case TagColumn::ReadCount: return tr("Reads");
    case TagColumn::Count: break;
    }
    return {};
}

QString tagColumnName(TagColumn c) {
    if (const auto f = dimensionField(c)) return QString::fromUtf8(rfid::columnName(*f).data(), qsizetype(rfid::columnName(*f).size()));
    switch (c) {
    case TagColumn::Epc: return QStringLiteral("epc");
    case TagColumn::Label: return QStringLiteral("label");
    case TagColumn::Element: return QStringLiteral("element");
    case TagColumn::Kind: return QStringLiteral("kind");
    case TagColumn::Openings: return QStringLiteral("openings");
    case TagColumn::Colour: return QStringLiteral("colour");
    case TagColumn::X: return QStringLiteral("x");
    case TagColumn::Y: return QStringLiteral("y");
    case TagColumn::Z: return QStringLiteral("z");
    case TagColumn::RssiDbm: return QStringLiteral("rssi_dbm");
    case TagColumn::Antenna: return QStringLiteral("antenna");
    case TagColumn::ReadCount: return QStringLiteral("read_count");
    default: return {};
    }
}

QString tagFieldTitle(TagColumn c) {
    switch (c) {
    case TagColumn::Epc: return tr("EPC");
    case TagColumn::LegSeparationM: return tr("leg separation");
    case TagColumn::LegLengthM: return tr("leg length");
    case TagColumn::RssiDbm: return tr("RSSI");
    case TagColumn::ReadCount: return tr("read count");
    case TagColumn::X:
    case TagColumn::Y:
    case TagColumn::Z: return tr("position");
    default: {
        QString h = tagColumnHeader(c);
        const qsizetype paren = h.indexOf(QLatin1String(" ("));
        if (paren >= 0) h.truncate(paren);
        return h.toLower();
    }
    }
}

bool isTagColumnEditable(TagColumn c) { return c != TagColumn::Status && c != TagColumn::Count; }

QString shortEpc(const std::string& epc) {
    const QString e = QString::fromStdString(epc);
    return e.size() <= 8 ? e : e.left(8) + QChar(0x2026);
}

QString tagCellText(const rfid::TagRecord& t, TagColumn c) {
    if (const auto f = dimensionField(c)) {
        const auto& v = t.dimension(*f);
        return v ? number(*v) : QString();
    }
    switch (c) {
    case TagColumn::Epc: return QString::fromStdString(t.epc);
    case TagColumn::Label: return QString::fromStdString(t.label);
    case TagColumn::Element: return QString::fromUtf8(rfid::toString(t.element).data(), qsizetype(rfid::toString(t.element).size()));
    case TagColumn::Kind: return QString::fromUtf8(rfid::toString(t.kind).data(), qsizetype(rfid::toString(t.kind).size()));
    case TagColumn::Openings: return t.openings ? QString::number(*t.openings) : QString();
    case TagColumn::Colour: return t.colour ? QString::fromStdString(rfid::toHex(*t.colour)) : QString();
    case TagColumn::X: return t.position ? number(t.position->x()) : QString();
    case TagColumn::Y: return t.position ? number(t.position->y()) : QString();
    case TagColumn::Z: return t.position ? number(t.position->z()) : QString();
    case TagColumn::RssiDbm: return t.rssiDbm ? number(*t.rssiDbm) : QString();
    case TagColumn::Antenna: return t.antenna ? QString::number(*t.antenna) : QString();
    case TagColumn::ReadCount: return t.readCount ? QString::number(*t.readCount) : QString();
    default: return {};
    }
}

QVariant tagSortKey(const rfid::TagRecord& t, TagColumn c) {
    if (const auto f = dimensionField(c)) {
        const auto& v = t.dimension(*f);
        return v ? QVariant(*v) : QVariant();
    }
    switch (c) {
    case TagColumn::Openings: return t.openings ? QVariant(double(*t.openings)) : QVariant();
    case TagColumn::X: return t.position ? QVariant(t.position->x()) : QVariant();
    case TagColumn::Y: return t.position ? QVariant(t.position->y()) : QVariant();
    case TagColumn::Z: return t.position ? QVariant(t.position->z()) : QVariant();
    case TagColumn::RssiDbm: return t.rssiDbm ? QVariant(*t.rssiDbm) : QVariant();
    case TagColumn::Antenna: return t.antenna ? QVariant(double(*t.antenna)) : QVariant();
    case TagColumn::ReadCount: return t.readCount ? QVariant(double(*t.readCount)) : QVariant();
    default: {
        const QString s = tagCellText(t, c);
        return s.isEmpty() ? QVariant() : QVariant(s.toLower());
    }
    }
}

std::optional<QString> tagIssue(const rfid::TagRecord& t) {
    if (t.epc.empty()) return tr("epc: every tag needs an EPC");
    if (auto issue = rfid::validateTag(t)) return issueText(*issue);
    return std::nullopt;
}

TagEdit applyTagEdit(const TagCollection& tags, int row, TagColumn column, const QString& rawText) {
    TagEdit out;
    if (row < 0 || row >= tags.count() || !isTagColumnEditable(column)) {
        out.error = tr("this cell cannot be edited");
        return out;
    }
    const rfid::TagRecord& before = tags.at(row);
    rfid::TagRecord t = before;
    const QString text = column == TagColumn::Label ? rawText : rawText.trimmed();
    const QString title = tagFieldTitle(column);
    const QString col = tagColumnName(column);
    QString& error = out.error;
    QString verb = text.isEmpty() ? tr("Clear") : tr("Edit");
    const auto fail = [&](const QString& why) {
        out.error = why;
        out.record.reset();
        return out;
    };

    if (const auto f = dimensionField(column)) {
        const rfid::ElementRule& rule = rfid::elementRule(t.element);
        if (text.isEmpty()) {
            t.dimension(*f).reset();
        } else {
            if (!rule.allowed[std::size_t(*f)])
                return fail(tr("%1 does not apply to %2").arg(col, tagCellText(t, TagColumn::Element)));
            const bool isArea = *f == Field::AreaM2, isVolume = *f == Field::VolumeM3;
            const std::optional<double> v = isArea     ? parseQuantity(text, kAreaUnits, col, error)
                                            : isVolume ? parseQuantity(text, kVolumeUnits, col, error)
                                                       : parseQuantity(text, kLengthUnits, col, error);
            if (!v) return fail(error);
            const double maxV = isArea ? kMaxAreaM2 : isVolume ? kMaxVolumeM3 : kMaxLengthM;
            const QString unit = isArea ? QStringLiteral("m²") : isVolume ? QStringLiteral("m³") : QStringLiteral("m");
            if (!(*v > 0.0) || *v > maxV)
                return fail(tr("%1: %2 %3 is out of range (0 < value <= %4 %3)").arg(col, number(*v), unit, number(maxV)));
            t.dimension(*f) = *v;
        }
    } else {
        switch (column) {
        case TagColumn::Epc: {
            if (text.isEmpty()) return fail(tr("epc: every tag needs an EPC"));
            const std::string hex = lowerEpc(text.toStdString());
            auto decoded = rfid::decodeEpc(hex);
            if (!decoded) return fail(tr("epc: %1").arg(QString::fromStdString(decoded.error().message)));
            const int other = tags.rowOfEpc(hex);
            if (other >= 0 && other != row) return fail(tr("epc: %1 is already used by row %2").arg(text).arg(other + 1));
            t.epc = hex;
            verb = tr("Edit");
            break;
        }
        case TagColumn::Label: {
            const QByteArray utf8 = text.toUtf8();
            if (text.contains(QLatin1Char('\n')) || text.contains(QLatin1Char('\r')))
                return fail(tr("label: must not contain line breaks"));
            if (std::size_t(utf8.size()) > rfid::kMaxLabelBytes)
                return fail(tr("label: is %1 bytes; at most %2 allowed").arg(utf8.size()).arg(rfid::kMaxLabelBytes));
            t.label = utf8.toStdString();
            break;
        }
        case TagColumn::Element: {
            const auto element = rfid::parseElement(text.toLower().toStdString());
            if (!element)
                return fail(tr("element: '%1' is not an element (wall, floor, ceiling, opening, molding, column, table, "
                               "wardrobe, chair, sofa)").arg(text));
            if (*element == before.element) return fail({}); // no change: nothing to do
            t.element = *element;
            const rfid::ElementRule& rule = rfid::elementRule(t.element);
            for (int i = 0; i < rfid::kFieldCount; ++i) {
                const Field f = Field(i);
                if (rule.allowed[std::size_t(i)]) continue;
                if (f == Field::Openings) t.openings.reset();
                else t.dimension(f).reset();
            }
            bool kindOk = t.kind == rfid::Kind::None;
            for (rfid::Kind k : rule.kinds) kindOk = kindOk || k == t.kind;
            if (!kindOk) t.kind = rfid::Kind::None;
            out.commandText = tr("Change element of tag %1 to %2").arg(shortEpc(before.epc), text.toLower());
            break;
        }
        case TagColumn::Kind: {
            const auto kind = rfid::parseKind(text.toLower().toStdString());
            if (!kind) return fail(tr("kind: '%1' is not a kind").arg(text));
            t.kind = *kind;
            break;
        }
        case TagColumn::Openings:
        case TagColumn::Antenna:
        case TagColumn::ReadCount: {
            std::optional<int>& slot = column == TagColumn::Openings ? t.openings
                                       : column == TagColumn::Antenna ? t.antenna
                                                                      : t.readCount;
            if (text.isEmpty()) {
                slot.reset();
                break;
            }
            if (column == TagColumn::Openings && !rfid::elementRule(t.element).allowed[std::size_t(Field::Openings)])
                return fail(tr("openings does not apply to %1").arg(tagCellText(t, TagColumn::Element)));
            const auto v = parseCount(text, col, error);
            if (!v) return fail(error);
            const long long lo = column == TagColumn::Openings ? 0 : 1;
            const long long hi = column == TagColumn::Openings ? kMaxOpenings
                                 : column == TagColumn::Antenna ? kMaxAntenna
                                                                : std::numeric_limits<int>::max();
            if (*v < lo || *v > hi) return fail(tr("%1: %2 is out of range (%3..%4)").arg(col).arg(*v).arg(lo).arg(hi));
            slot = int(*v);
            break;
        }
        case TagColumn::Colour: {
            if (text.isEmpty()) {
                t.colour.reset();
                break;
            }
            const QString hex = text.startsWith(QLatin1Char('#')) ? text : QStringLiteral("#") + text;
            const auto c = rfid::parseHexColour(hex.toStdString());
            if (!c) return fail(tr("colour: '%1' is not a #rrggbb colour").arg(text));
            t.colour = *c;
            break;
        }
        case TagColumn::X:
        case TagColumn::Y:
        case TagColumn::Z: {
            if (text.isEmpty()) {
                t.position.reset();
                break;
            }
            const QStringList parts = text.split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts);
            if (parts.size() != 1 && parts.size() != 3)
                return fail(tr("%1: enter one number, or x, y, z").arg(col));
            Eigen::Vector3d p = t.position.value_or(Eigen::Vector3d::Zero());
            if (parts.size() == 1 && !t.position)
                return fail(tr("%1: the tag has no position yet; enter all three as x, y, z").arg(col));
            for (qsizetype k = 0; k < parts.size(); ++k) {
                const auto v = parseQuantity(parts[k], kLengthUnits, col, error);
                if (!v) return fail(error);
                if (std::abs(*v) > kMaxCoordM) return fail(tr("%1: %2 m is out of range (|value| <= 1e8 m)").arg(col, number(*v)));
                const int axis = parts.size() == 3 ? int(k) : int(column) - int(TagColumn::X);
                p[axis] = *v;
            }
            t.position = p;
            break;
        }
        case TagColumn::RssiDbm: {
            if (text.isEmpty()) {
                t.rssiDbm.reset();
                break;
            }
            const auto v = parseQuantity(text, kRssiUnits, col, error);
            if (!v) return fail(error);
            if (*v < kMinRssiDbm || *v > kMaxRssiDbm)
                return fail(tr("rssi_dbm: %1 dBm is out of range (%2..%3 dBm)").arg(number(*v), number(kMinRssiDbm), number(kMaxRssiDbm)));
            t.rssiDbm = *v;
            break;
        }
        default: return fail(tr("this cell cannot be edited"));
        }
    }

    if (t == before) return fail({}); // unchanged: not an edit, and not an error
    if (auto issue = rfid::validateTag(t)) {
        const bool keepsIncomplete = isMissingRequired(t, *issue) && issue->column != col.toStdString();
        if (!keepsIncomplete) return fail(issueText(*issue));
    }
    if (out.commandText.isEmpty()) out.commandText = tr("%1 %2 of tag %3").arg(verb, title, shortEpc(before.epc));
    out.record = std::move(t);
    return out;
}

} // namespace scantag::widgets
