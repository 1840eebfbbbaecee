#include "widgets/shell/StructureCollection.h"

#include "core/model/Model.h"

#include <QImage>

#include <cmath>

namespace scantag::widgets {

using structure::CellLabel;

namespace {

// The colours writeLabelImagePng uses (floor row at the bottom); its opening outlines are drawn
// over empty cells, so they read back as empty.
CellLabel labelOfPixel(QRgb p) {
    const int r = qRed(p), g = qGreen(p), b = qBlue(p);
    if (r > 200 && g > 200 && b > 200) return CellLabel::Empty;
    if (r < 20 && g < 20 && b < 20) return CellLabel::Unseen;
    if (r > 150 && g < 100 && b < 100) return CellLabel::Occluded;
    if (b > 150 && r < 100) return CellLabel::Empty; // opening outline
    return CellLabel::Occupied;
}

} // namespace

void StructureCollection::setState(StructureState state) {
    state_ = std::move(state);
    recompute();
    emit changed();
}

Status StructureCollection::addCorrection(const model::Correction& c) {
    if (!state_.present) return makeError(ErrorCode::InvalidArgument, "structure correction: no structure detected");
    // The section travels into a model and back: applyCorrection leaves it unchanged on error.
    model::Model m;
    m.structure = std::move(current_);
    auto st = model::applyCorrection(m, c);
    current_ = std::move(*m.structure);
    if (!st) return st;
    state_.corrections.push_back(c);
    emit changed();
    return {};
}

void StructureCollection::removeLastCorrection() {
    if (state_.corrections.empty()) return;
    state_.corrections.pop_back();
    recompute();
    emit changed();
}

void StructureCollection::recompute() {
    model::Model m;
    m.structure = state_.detected;
    std::size_t applied = 0;
    for (const auto& c : state_.corrections) {
        if (!model::applyCorrection(m, c)) break;
        ++applied;
    }
    state_.corrections.resize(applied);
    current_ = std::move(*m.structure);
}

StructureState StructureCollection::fromModel(const model::StructureSection& section, const std::filesystem::path& modelFile,
                                              std::vector<std::string>* problems) {
    StructureState s;
    s.present = true;
    s.detected = section;
    s.source = QString::fromStdString(modelFile.string());
    for (auto& w : s.detected.walls) {
        const auto it = section.labelImages.find(w.id);
        if (it == section.labelImages.end()) continue;
        const auto file = model::resolveModelPath(modelFile, it->second);
        QImage img(QString::fromStdString(file.string()));
        if (img.isNull()) {
            if (problems) problems->push_back(file.string() + ": label image of wall " + w.id + " cannot be read");
            continue;
        }
        img = img.convertToFormat(QImage::Format_RGB32);
        structure::LabelImage& l = w.labels;
        l.cols = img.width();
        l.rows = img.height();
        // model.json does not record the cell size; the labeller makes ceil(length / cell) columns.
        l.cellM = std::round(wallLengthM(w) / l.cols * 1000.0) / 1000.0;
        if (l.cellM <= 0) l.cellM = 0.02;
        l.cells.resize(std::size_t(l.cols) * l.rows);
        for (int r = 0; r < l.rows; ++r) {
            const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(l.rows - 1 - r));
            for (int c = 0; c < l.cols; ++c) l.cells[std::size_t(r) * l.cols + c] = labelOfPixel(line[c]);
        }
    }
    return s;
}

} // namespace scantag::widgets
