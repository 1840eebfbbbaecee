// libFuzzer entry for the reader-export CSV importers (docs/formats/reader-csv.md). The input runs
// as it is and under a header naming every column, in both modes. Every read kept must be whole:
// a valid EPC, values in their documented ranges, a payload that validates.
#include "core/rfid/ReaderCsv.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

void check(std::string_view text) {
    using namespace scantag::rfid;
    for (auto mode : {ReaderCsvMode::Reads, ReaderCsvMode::UserMemory}) {
        (void)readerCsvConfidence("fuzz.csv", text.substr(0, 4096), mode);
        auto log = parseReaderCsv(text, "fuzz.csv", mode);
        if (!log) continue;
        for (const TagRead& r : log->reads) {
            if (r.epc.empty() || r.epc.size() % 4 != 0 || r.count < 1 || r.line == 0) std::abort();
            if (r.rssiDbm && !std::isfinite(*r.rssiDbm)) std::abort();
            if (r.antenna && *r.antenna < 1) std::abort();
            if (r.payload && validateTag(*r.payload)) std::abort();
        }
        for (const ReadProblem& p : log->skipped)
            if (p.line == 0) std::abort();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    check(bytes);
    check("EPC,PeakRSSI,AntennaPort,FirstSeenTimestampUTC,LastSeenTimestampUTC,TagSeenCount,UserMemory\n" +
          std::string(bytes));
    return 0;
}
