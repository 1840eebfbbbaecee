#pragma once
// StructureCollection: the session's room structure. It owns what detection found (floor,
// ceiling, walls with their occupancy label images, openings, moldings, columns, the tag
// outcomes) and the operator's manual corrections (core/model/Corrections.h), and serves the structure as corrected: current() is always the
// detected structure with the corrections applied in order, so undoing a correction is dropping
// it and a saved project replays them. Edits come through the undo commands
// (widgets/panels/StructureCommands.h), which call the setters below; every change emits changed().
//
// Project file (SessionPart): the detected elements go to ProjectContent::elements as JSON records
// of types "structure", "floor", "ceiling", "wall", "opening", "column", "molding", and the
// corrections to ProjectContent::corrections (docs/formats/project-structure.md). GUI thread only.
#include "widgets/shell/SessionPart.h"
#include "core/model/Corrections.h"

#include <QObject>
#include <QString>

#include <filesystem>
#include <vector>

namespace scantag::widgets {

using model::findMolding;
using model::findOpening;
using model::findWall;
using model::wallLengthM;

// Everything the collection holds; commands keep one before and one after, so undo is exact.
struct StructureState {
    bool present = false;                      // false: nothing detected or loaded
    model::StructureSection detected;          // walls carry their label images
    std::vector<model::Correction> corrections;
    QString source;                            // where it came from, e.g. "detection" or a model.json
};

class StructureCollection : public QObject, public SessionPart {
    Q_OBJECT
public:
    explicit StructureCollection(QObject* parent = nullptr) : QObject(parent) {}

    bool hasStructure() const { return state_.present; }
    const StructureState& state() const { return state_; }
    // The detected structure with every correction applied.
    const model::StructureSection& current() const { return current_; }
    const std::vector<model::Correction>& corrections() const { return state_.corrections; }

    // Replaces everything (a detection run, a load, an undo). A correction list that no longer
    // applies is cut at the first failing entry. Emits changed().
    void setState(StructureState state);
    void clear() { setState({}); }
    // Appends a correction if it applies to current(); otherwise returns the error and changes nothing.
    Status addCorrection(const model::Correction& c);
    // Drops the last correction (undo of addCorrection). Emits changed().
    void removeLastCorrection();

    // A model.json's structure section as a state: label images are read from the PNG files it
    // names (relative to modelFile), decoded back to labels; unreadable images are listed in problems.
    static StructureState fromModel(const model::StructureSection& section, const std::filesystem::path& modelFile,
                                    std::vector<std::string>* problems = nullptr);

    void saveTo(project::ProjectContent& content) const override;
    void loadFrom(const project::ProjectContent& content) override;

signals:
    void changed();

private:
    void recompute();

    StructureState state_;
    model::StructureSection current_;
};

} // namespace scantag::widgets
