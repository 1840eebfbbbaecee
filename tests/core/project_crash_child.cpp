// Test helper for ProjectCrash: saves generation after generation of crashContent into FILE until
// it is killed (or COUNT saves are done), printing "committed G" after each commit.
#include "project_crash_content.h"

#include <unistd.h>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    using namespace scantag::project;
    if (argc < 2) return 2;
    const std::string file = argv[1];
    const long count = argc > 2 ? std::stol(argv[2]) : -1;
    auto store = ProjectStore::openOrCreate(file);
    if (!store) { std::fprintf(stderr, "%s\n", store.error().describe().c_str()); return 1; }
    std::uint64_t g = 0;
    auto meta = (*store)->metadata();
    if (!meta) return 1;
    if (meta->count("generation")) g = std::stoull(meta->at("generation"));
    // The store stays open across saves, as the GUI's autosave keeps it.
    for (long done = 0; count < 0 || done < count; ++done) {
        ++g;
        if (auto st = (*store)->saveAll(testing::crashContent(g)); !st) {
            std::fprintf(stderr, "%s\n", st.error().describe().c_str());
            return 1;
        }
        const std::string line = "committed " + std::to_string(g) + "\n";
        if (write(1, line.data(), line.size()) < 0) return 1;
    }
    return 0;
}
