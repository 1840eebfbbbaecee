// `--param SET.NAME=VALUE`: one option whatever the stage, so a script never needs to know which
// subcommand owns which flag; each stage picks its own sets and rejects what it does not know.
#include "Commands.h"

#include <CLI/CLI.hpp>

namespace scantag::cli {

namespace {
bool inSet(const std::string& a, std::string_view set) {
    return a.size() > set.size() && a.compare(0, set.size(), set) == 0 && a[set.size()] == '.';
}
} // namespace

std::vector<std::string> StageParams::of(std::string_view set) const {
    std::vector<std::string> out;
    for (const auto& a : assignments)
        if (inSet(a, set)) out.push_back(a.substr(set.size() + 1));
    return out;
}

std::vector<std::string> StageParams::without(std::string_view set) const {
    std::vector<std::string> out;
    for (const auto& a : assignments)
        if (!inSet(a, set)) out.push_back(a);
    return out;
}

void addStageParams(CLI::App& cmd, StageParams& p, const std::string& sets) {
    cmd.add_option("--param", p.assignments, "SET.NAME=VALUE for the sets " + sets);
}

} // namespace scantag::cli
