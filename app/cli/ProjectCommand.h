#pragma once
// `run --project`: saves a pipeline run into a project file, creating it if needed. Scans replace
// those of the same name (others stay); picks, the registration (appended) and tags replace theirs
// when given, and with the registration the parameter sets it was made with (registrationSets,
// replacing those of the same name). One transaction; returns the exit code (1: one stderr line
// naming the file).
#include "core/geometry/Scan.h"
#include "core/params/ParameterSet.h"
#include "core/registration/Registration.h"
#include "core/rfid/TagRecord.h"
#include "core/tasks/TaskContext.h"

#include <string>
#include <vector>

namespace scantag::cli {

int saveRunToProject(const std::string& file, const std::vector<Scan>& scans,
                     const std::vector<registration::Pick>* picks, const registration::RegistrationResult* reg,
                     const std::vector<rfid::TagRecord>* tags, const TaskContext& ctx,
                     const std::vector<ParameterSet>& registrationSets = {});

} // namespace scantag::cli
