#pragma once
// The Tags panel's columns and cell editing rules, over rfid::TagRecord: header text with units,
// cell text, sort keys, and parsing plus validation of an edited cell. GUI thread or any thread
// (pure functions on values), Qt strings only for the user-facing text.
//
// Editing rules (applyTagEdit):
// - numbers may carry a unit: lengths m, cm, mm (stored in m); areas m2 / m²; volumes m3 / m³;
//   RSSI dBm. Ranges: lengths 0 < v <= 100 m, areas <= 10,000 m², volumes <= 1,000,000 m³,
//   openings 0..10,000, RSSI -150..30 dBm, antenna 1..65,535, read count >= 1, coordinates finite
//   and within 1e8 m; an empty cell clears an optional field.
// - EPC: must decode (rfid::decodeEpc: hex, whole 16-bit words, valid header and partition), is
//   stored lowercase and must be unique in the table.
// - colour: #rrggbb (the '#' may be left out). Element and kind: the canonical names.
// - x, y, z: one number edits that coordinate of an existing position; "x, y, z" sets all three;
//   empty clears the position (the table has all three or none).
// - changing the element drops the fields and kind the new element does not take (undoable like
//   any edit); the record may then lack a field the element needs. Such a record is accepted but
//   "incomplete" (tagIssue says what is missing) and cannot be exported until filled in. Clearing a
//   required field directly is refused.
#include "core/rfid/TagRecord.h"

#include <QString>
#include <QVariant>

#include <optional>

namespace scantag::widgets {

class TagCollection;

enum class TagColumn : int {
    // Label and status first: what a narrow dock should show before it scrolls.
    Label, Status, Epc, Element, Kind, LengthM, WidthM, HeightM, DepthM, AreaM2, VolumeM3, LegLengthM,
    LegSeparationM, Openings, Colour, X, Y, Z, RssiDbm, Antenna, ReadCount, Count
};
inline constexpr int kTagColumnCount = int(TagColumn::Count);

QString tagColumnHeader(TagColumn c);     // "Height (m)", "Area (m²)", ...
QString tagColumnName(TagColumn c);       // the canonical CSV column ("height_m"); "" for Status
QString tagFieldTitle(TagColumn c);       // readable, for undo names: "height", "leg length"
bool isTagColumnEditable(TagColumn c);    // all but Status

QString tagCellText(const rfid::TagRecord& t, TagColumn c); // empty for fields that do not apply
QVariant tagSortKey(const rfid::TagRecord& t, TagColumn c);  // double for numbers, QString otherwise; invalid if empty

// "30340242…" for undo names and messages.
QString shortEpc(const std::string& epc);

struct TagEdit {
    std::optional<rfid::TagRecord> record; // set when accepted
    QString error;                         // when refused: what is wrong, naming the column
    QString commandText;                   // "Edit height of tag 30340242…"
};

// `tags` is consulted for EPC uniqueness (row is the edited row in it).
TagEdit applyTagEdit(const TagCollection& tags, int row, TagColumn column, const QString& text);

// Why the record cannot be exported as it stands (rfid::validateTag in words), or empty.
std::optional<QString> tagIssue(const rfid::TagRecord& t);

} // namespace scantag::widgets
