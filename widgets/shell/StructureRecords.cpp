// StructureCollection's SessionPart half: the detected structure as one JSON record per element in
// ProjectContent::elements, and the corrections in ProjectContent::corrections, in the JSON forms
// of model.json (core/model/StructureJson) plus each wall's label image, run-length coded
// (docs/formats/project-structure.md).
#include "widgets/shell/StructureCollection.h"

#include "core/model/StructureJson.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <map>

namespace scantag::widgets {

using nlohmann::json;
using structure::CellLabel;

namespace {

constexpr std::array kElementTypes = {"structure", "floor", "ceiling", "wall", "opening", "column", "molding"};
// Record ids: fixed for the room-level records, a block per element kind.
constexpr std::int64_t kStructureId = 1, kFloorId = 2, kCeilingId = 3, kWallBase = 1000, kOpeningBase = 100000,
                       kColumnBase = 200000, kMoldingBase = 300000;

bool isStructureType(const std::string& t) {
    return std::find(kElementTypes.begin(), kElementTypes.end(), t) != kElementTypes.end();
}

// The corrections table is shared with other parts (furniture review, labels): this one owns the
// records of the structure operations only.
bool isCorrectionType(const std::string& t) { return model::partOfType(t) == "structure"; }

json labelsToJson(const structure::LabelImage& l) {
    json runs = json::array();
    for (std::size_t i = 0; i < l.cells.size();) {
        std::size_t j = i;
        while (j < l.cells.size() && l.cells[j] == l.cells[i]) ++j;
        runs.push_back(int(l.cells[i]));
        runs.push_back(j - i);
        i = j;
    }
    return {{"cols", l.cols}, {"rows", l.rows}, {"cell_m", l.cellM}, {"runs", runs}};
}

// Tolerant: a malformed image is dropped (the wall stays, without labels).
structure::LabelImage labelsFromJson(const json& j) {
    structure::LabelImage l;
    if (!j.is_object() || !j.value("cols", json()).is_number_unsigned() || !j.value("rows", json()).is_number_unsigned()) return l;
    const std::size_t cols = j["cols"].get<std::size_t>(), rows = j["rows"].get<std::size_t>();
    const auto& runs = j.value("runs", json::array());
    if (cols == 0 || rows == 0 || cols > 100000 || rows > 100000 || !runs.is_array() || runs.size() % 2) return l;
    std::vector<CellLabel> cells;
    for (std::size_t i = 0; i < runs.size(); i += 2) {
        if (!runs[i].is_number_unsigned() || !runs[i + 1].is_number_unsigned()) return l;
        const auto label = runs[i].get<std::size_t>(), n = runs[i + 1].get<std::size_t>();
        if (label > 3 || n > cols * rows - cells.size()) return l; // never sized by an unchecked count
        cells.insert(cells.end(), n, CellLabel(label));
    }
    if (cells.size() != cols * rows) return l;
    l.cols = int(cols);
    l.rows = int(rows);
    l.cellM = j.value("cell_m", 0.02);
    l.cells = std::move(cells);
    return l;
}

} // namespace

void StructureCollection::saveTo(project::ProjectContent& content) const {
    std::erase_if(content.elements, [](const project::JsonRecord& r) { return isStructureType(r.type); });
    std::erase_if(content.corrections, [](const project::Correction& r) { return isCorrectionType(r.type); });
    if (!state_.present) return;
    const model::StructureSection& s = state_.detected;
    const json all = model::detail::structureToJson(s);
    std::map<std::string, std::int64_t> recordOf;
    auto add = [&](std::int64_t id, const char* type, json j) {
        content.elements.push_back({id, type, j.dump()});
    };
    add(kStructureId, "structure",
        {{"polygon", all["polygon"]}, {"tags", all["tags"]}, {"point_use", all["point_use"]}, {"source", state_.source.toStdString()}});
    add(kFloorId, "floor", all["floor"]);
    add(kCeilingId, "ceiling", all["ceiling"]);
    for (std::size_t i = 0; i < s.walls.size(); ++i) {
        json w = all["walls"][i];
        w.erase("labels"); // a path beside some model.json; the cells themselves travel here
        if (!s.walls[i].labels.cells.empty()) w["label_image"] = labelsToJson(s.walls[i].labels);
        recordOf[s.walls[i].id] = kWallBase + std::int64_t(i);
        add(kWallBase + std::int64_t(i), "wall", w);
    }
    for (std::size_t i = 0; i < s.openings.size(); ++i) {
        recordOf[s.openings[i].id] = kOpeningBase + std::int64_t(i);
        add(kOpeningBase + std::int64_t(i), "opening", all["openings"][i]);
    }
    for (std::size_t i = 0; i < s.columns.size(); ++i) add(kColumnBase + std::int64_t(i), "column", all["columns"][i]);
    for (std::size_t i = 0; i < s.moldings.size(); ++i) {
        recordOf[s.moldings[i].id] = kMoldingBase + std::int64_t(i);
        add(kMoldingBase + std::int64_t(i), "molding", all["moldings"][i]);
    }
    std::int64_t next = 1;
    for (const auto& c : state_.corrections) {
        const auto it = recordOf.find(model::subjectOf(c));
        // Elements a correction made (a merged or split wall) have no record: 0, and the id in the JSON.
        content.corrections.push_back({next++, it == recordOf.end() ? 0 : it->second, std::string(model::typeOf(c)),
                                       model::recordJson(c)});
    }
}

void StructureCollection::loadFrom(const project::ProjectContent& content) {
    json all = {{"walls", json::array()}, {"openings", json::array()}, {"columns", json::array()}, {"moldings", json::array()}};
    std::vector<structure::LabelImage> labels;
    std::vector<std::pair<std::int64_t, const project::JsonRecord*>> records;
    for (const auto& r : content.elements)
        if (isStructureType(r.type)) records.emplace_back(r.id, &r);
    std::sort(records.begin(), records.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    StructureState st;
    for (const auto& [id, r] : records) {
        const json j = json::parse(r->json, nullptr, false);
        if (j.is_discarded() || !j.is_object()) continue;
        st.present = true;
        if (r->type == "structure") {
            for (const char* k : {"polygon", "tags", "point_use"})
                if (j.contains(k)) all[k] = j[k];
            st.source = QString::fromStdString(j.value("source", std::string()));
        } else if (r->type == "floor" || r->type == "ceiling") {
            all[r->type] = j;
        } else if (r->type == "wall") {
            all["walls"].push_back(j);
            labels.push_back(labelsFromJson(j.value("label_image", json())));
        } else {
            all[r->type + "s"].push_back(j);
        }
    }
    if (st.present) {
        std::vector<Error> problems;
        st.detected = model::detail::structureFromJson(all, "project structure", problems);
        // structureFromJson skips malformed walls; match the images by id, not by position.
        for (std::size_t i = 0, k = 0; i < all["walls"].size() && k < st.detected.walls.size(); ++i)
            if (all["walls"][i].value("id", std::string()) == st.detected.walls[k].id) st.detected.walls[k++].labels = labels[i];
        std::vector<const project::Correction*> cs;
        for (const auto& c : content.corrections)
            if (isCorrectionType(c.type)) cs.push_back(&c);
        std::sort(cs.begin(), cs.end(), [](auto* a, auto* b) { return a->id < b->id; });
        for (const auto* c : cs) {
            // A malformed record is skipped, as it always was; replay stops where one no longer applies.
            if (auto sc = model::fromRecord(c->type, c->json)) st.corrections.push_back(std::move(*sc));
        }
    }
    setState(std::move(st));
}

} // namespace scantag::widgets
