#include "core/base/FormatInfo.h"

#include <algorithm>

namespace scantag {

namespace fs = std::filesystem;

std::string lowerExtension(const fs::path& file) {
    std::string e = file.extension().string();
    if (!e.empty() && e[0] == '.') e.erase(0, 1);
    for (char& c : e)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return e;
}

double extensionConfidence(const FormatInfo& info, const fs::path& file) {
    const std::string ext = lowerExtension(file);
    return std::find(info.extensions.begin(), info.extensions.end(), ext) != info.extensions.end() ? 0.5 : 0.0;
}

} // namespace scantag
