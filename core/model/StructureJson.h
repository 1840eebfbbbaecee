#pragma once
// Internal to Model.cpp: the "structure" section's JSON form. The reader is tolerant like the
// scan-entry reader: a malformed element is skipped and reported in problems, never fatal.
#include "core/base/Error.h"
#include "core/model/StructureSection.h"

#include <nlohmann/json.hpp>

namespace scantag::model::detail {

nlohmann::json structureToJson(const StructureSection& s);
StructureSection structureFromJson(const nlohmann::json& j, const std::string& who, std::vector<Error>& problems);

} // namespace scantag::model::detail
