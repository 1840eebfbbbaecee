#include "Commands.h"

#include "plugins/sdk/PluginHost.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace scantag::cli {

void printError(const std::string& message) { std::cerr << message << '\n'; }

int runInfo(const std::vector<std::string>& files) {
    int rc = 0;
    for (const auto& f : files) {
        auto read = plugins::applicationImporters().readFile(f);
        if (!read) {
            printError(read.error().describe());
            rc = 1; // keep going: one bad file must not hide the others
            continue;
        }
        nlohmann::json scans = nlohmann::json::array();
        for (const auto& s : read->scans) {
            const auto m = toRowMajor(s.worldFromScan);
            nlohmann::json grid = nullptr;
            if (s.cloud.isOrganised()) grid = {s.cloud.grid.rows, s.cloud.grid.cols};
            scans.push_back({{"name", s.name}, {"points", s.cloud.size()}, {"fields", s.cloud.fieldNames()},
                             {"grid", grid}, {"world_from_scan", std::vector<double>(m.begin(), m.end())}});
        }
        std::cout << nlohmann::json{{"file", f}, {"format", read->format}, {"scans", scans}}.dump() << '\n';
    }
    return rc;
}

} // namespace scantag::cli
