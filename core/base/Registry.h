#pragma once
// Registry<T>: the one list of file formats of a kind (scan importers, tag-read importers,
// exporters), each T with `const FormatInfo& info() const`. It refuses a null entry or a second
// id, finds by id, picks the most confident entry for a file when T has
// `double confidence(const std::filesystem::path&, std::string_view head) const`, and builds the
// file-dialog filter. Filling it is the plugin host's job (plugins/sdk/PluginHost), or a
// builtin...() list's for headless tools and tests. Not thread-safe to modify; reading is
// reentrant. The kinds' registries derive from it and add only their read or write call.
#include "core/base/FormatInfo.h"
#include "core/base/Result.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace scantag {

template <class T>
class Registry {
public:
    // `kind` names the registry in messages ("importers"), `item` one entry ("importer").
    Registry(std::string kind, std::string item) : kind_(std::move(kind)), item_(std::move(item)) {}

    // InvalidArgument for a null entry, or for a second one with the same id (naming it).
    Status add(std::unique_ptr<T> entry) {
        if (!entry) return makeError(ErrorCode::InvalidArgument, kind_ + ": null " + item_);
        if (find(entry->info().id))
            return makeError(ErrorCode::InvalidArgument, kind_ + ": a second " + item_ + " with id '" + entry->info().id + "'");
        entries_.push_back(std::move(entry));
        return {};
    }

    const std::vector<std::unique_ptr<T>>& entries() const { return entries_; }

    const T* find(std::string_view id) const {
        for (const auto& e : entries_)
            if (e->info().id == id) return e.get();
        return nullptr;
    }

    // The most confident entry for a file and its first bytes, or nullptr if none is above 0;
    // of two equally confident entries the first added wins.
    const T* choose(const std::filesystem::path& file, std::string_view head) const
        requires requires(const T& t, const std::filesystem::path& f, std::string_view h) { t.confidence(f, h); }
    {
        const T* best = nullptr;
        double bestScore = 0;
        for (const auto& e : entries_) {
            const double c = e->confidence(file, head);
            if (c > bestScore) { best = e.get(); bestScore = c; }
        }
        return best;
    }

    // "PLY, Leica PTX", or "none loaded": the list an "unsupported format" message ends with.
    std::string knownNames() const {
        std::string known;
        for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e->info().name;
        return known.empty() ? std::string("none loaded") : known;
    }

    // "<allLabel> (*.a *.b);;A (*.a);;B (*.b);;All files (*)" for file dialogs: every extension
    // once in the first entry, then one entry per format. Formats without extensions are left out.
    std::string fileDialogFilter(std::string_view allLabel) const {
        std::vector<std::string> allGlobs;
        std::string each;
        for (const auto& e : entries_) {
            if (e->info().extensions.empty()) continue;
            std::string globs;
            for (const auto& x : e->info().extensions) {
                globs += (globs.empty() ? "*." : " *.") + x;
                if (std::find(allGlobs.begin(), allGlobs.end(), "*." + x) == allGlobs.end()) allGlobs.push_back("*." + x);
            }
            each += ";;" + e->info().name + " (" + globs + ")";
        }
        std::string all;
        for (const auto& g : allGlobs) all += (all.empty() ? "" : " ") + g;
        return std::string(allLabel) + " (" + all + ")" + each + ";;All files (*)";
    }

private:
    std::string kind_, item_;
    std::vector<std::unique_ptr<T>> entries_;
};

// The entry with `id` taken out of a freshly made list (a builtin...() list), or nullptr.
template <class T>
std::unique_ptr<T> takeById(std::vector<std::unique_ptr<T>> all, std::string_view id) {
    for (auto& e : all)
        if (e && e->info().id == id) return std::move(e);
    return nullptr;
}

} // namespace scantag
