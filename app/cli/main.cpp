#include <CLI/CLI.hpp>
#include <iostream>
int main(int argc, char** argv) {
    CLI::App app{"ScanTag Studio command line"};
    app.set_version_flag("--version", std::string("scantag-cli ") + SCANTAG_VERSION);
    CLI11_PARSE(app, argc, argv);
    return 0;
}
