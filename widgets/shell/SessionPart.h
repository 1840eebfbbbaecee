#pragma once
// SessionPart: a piece of the session's state that belongs in the project file (.stproj).
// The project document (File > Save / Open, autosave, crash recovery) asks every registered part
// to write itself into one ProjectContent and to restore itself from one, so a panel's state is
// saved by the panel's own collection and the document knows no panel. Edits are already commands
// on the session's QUndoStack, so "modified since the last save" is the stack's clean state; a
// part that changes outside the stack (a finished worker task) calls the document's
// markModified(). GUI thread only.
#include "core/project/ProjectTypes.h"

namespace scantag::widgets {

class SessionPart {
public:
    virtual ~SessionPart() = default;
    // Writes this part's tables into `content`, leaving the other tables alone.
    virtual void saveTo(project::ProjectContent& content) const = 0;
    // Replaces this part's state with what `content` holds (empty tables clear it). Not an undo
    // command: opening a project clears the undo stack.
    virtual void loadFrom(const project::ProjectContent& content) = 0;
};

} // namespace scantag::widgets
