// What every correction shares: dispatch over the variant, all-or-nothing application, the project
// record and corrections.json forms. Nothing here knows an operation by name, so adding one to the
// variant is all it takes (the concept below says what the struct must have).
#include "core/model/Corrections.h"

#include "core/model/Model.h"

#include <nlohmann/json.hpp>

#include <concepts>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>

namespace scantag::model {

using nlohmann::json;

namespace {

template <class Op>
concept CorrectionOp = requires(const Op& op, Model& m, const json& j) {
    { Op::kType } -> std::convertible_to<std::string_view>;
    { Op::kPart } -> std::convertible_to<std::string_view>;
    { op.subject() } -> std::same_as<std::string>;
    { op.describe() } -> std::same_as<std::string>;
    { op.apply(m) } -> std::same_as<Status>;
    { op.toJson() } -> std::same_as<json>;
    { Op::fromJson(j) } -> std::same_as<Result<Op>>;
};

template <std::size_t... I>
constexpr bool allOps(std::index_sequence<I...>) {
    return (CorrectionOp<std::variant_alternative_t<I, Correction>> && ...);
}
static_assert(allOps(std::make_index_sequence<std::variant_size_v<Correction>>{}),
              "every alternative of model::Correction must provide what Corrections.h lists");

// The alternative whose kType is `type`, parsed from j; nullopt when no operation has that name.
template <std::size_t I = 0>
std::optional<Result<Correction>> parseAs(std::string_view type, const json& j) {
    if constexpr (I == std::variant_size_v<Correction>) {
        return std::nullopt;
    } else {
        using Op = std::variant_alternative_t<I, Correction>;
        if (Op::kType != type) return parseAs<I + 1>(type, j);
        auto op = Op::fromJson(j);
        if (!op) return Result<Correction>(op.error());
        return Result<Correction>(Correction(std::move(*op)));
    }
}

template <std::size_t I = 0>
std::string_view partOfTypeAt(std::string_view type) {
    if constexpr (I == std::variant_size_v<Correction>) {
        return {};
    } else {
        using Op = std::variant_alternative_t<I, Correction>;
        return Op::kType == type ? Op::kPart : partOfTypeAt<I + 1>(type);
    }
}

std::string knownTypes() {
    std::string all;
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        ((all += (I ? ", " : "") + std::string(std::variant_alternative_t<I, Correction>::kType)), ...);
    }(std::make_index_sequence<std::variant_size_v<Correction>>{});
    return all;
}

Error malformed(std::string_view subject, const std::string& what) {
    return makeError(ErrorCode::MalformedFile, std::string(subject) + ": " + what);
}

} // namespace

std::string_view typeOf(const Correction& c) {
    return std::visit([](const auto& op) { return std::string_view(std::decay_t<decltype(op)>::kType); }, c);
}

std::string_view partOf(const Correction& c) {
    return std::visit([](const auto& op) { return std::string_view(std::decay_t<decltype(op)>::kPart); }, c);
}

std::string_view partOfType(std::string_view type) { return partOfTypeAt(type); }

std::string subjectOf(const Correction& c) {
    return std::visit([](const auto& op) { return op.subject(); }, c);
}

std::string describe(const Correction& c) {
    return std::visit([](const auto& op) { return op.describe(); }, c);
}

Status applyCorrection(Model& m, const Correction& c) {
    // A copy, so that an operation never has to undo half of itself.
    Model next = m;
    if (auto st = std::visit([&](const auto& op) { return op.apply(next); }, c); !st)
        return makeError(st.error().code, std::string(partOf(c)) + " correction: " + st.error().message);
    m = std::move(next);
    return {};
}

Status applyCorrections(Model& m, std::span<const Correction> list, std::string_view source) {
    Model next = m;
    for (std::size_t i = 0; i < list.size(); ++i) {
        if (auto st = std::visit([&](const auto& op) { return op.apply(next); }, list[i]); !st)
            return makeError(st.error().code, std::string(source) + ": corrections[" + std::to_string(i) + "] (" + describe(list[i]) +
                                                  "): " + st.error().message);
    }
    m = std::move(next);
    return {};
}

Status checkCorrection(const Model& m, const Correction& c) {
    Model trial = m;
    return applyCorrection(trial, c);
}

std::string recordJson(const Correction& c) {
    return std::visit([](const auto& op) { return op.toJson().dump(); }, c);
}

Result<Correction> fromRecord(std::string_view type, std::string_view text) {
    const json j = json::parse(text.begin(), text.end(), nullptr, false);
    if (j.is_discarded() || !j.is_object()) return malformed(type, "not a JSON object");
    auto op = parseAs(type, j);
    if (!op) return malformed(type, "no such correction (known: " + knownTypes() + ")");
    if (!*op) return malformed(type, op->error().message);
    return std::move(**op);
}

std::string toCorrectionsJson(std::span<const Correction> list) {
    json ops = json::array();
    for (const auto& c : list) {
        json j = {{"op", typeOf(c)}};
        j.update(std::visit([](const auto& op) { return op.toJson(); }, c));
        ops.push_back(std::move(j));
    }
    return json{{"schema", kCorrectionsSchema}, {"corrections", ops}}.dump(1) + "\n";
}

Result<std::vector<Correction>> parseCorrectionsJson(std::string_view text, std::string_view subject) {
    json doc;
    try {
        doc = json::parse(text.begin(), text.end());
    } catch (const json::exception& e) { // parse_error, and out_of_range for a number such as 1e400
        return malformed(subject, std::string("not JSON: ") + e.what());
    }
    if (!doc.is_object()) return malformed(subject, "expected a JSON object with \"schema\" and \"corrections\"");
    const auto schema = doc.find("schema");
    if (schema == doc.end() || !schema->is_string())
        return malformed(subject, std::string("no \"schema\" (expected \"") + kCorrectionsSchema + "\")");
    if (schema->get<std::string>() != kCorrectionsSchema)
        return makeError(ErrorCode::UnsupportedFormat, std::string(subject) + ": schema \"" + schema->get<std::string>() +
                                                           "\" is not " + kCorrectionsSchema);
    const auto ops = doc.find("corrections");
    if (ops == doc.end() || !ops->is_array()) return malformed(subject, "\"corrections\" must be an array");
    std::vector<Correction> list;
    for (std::size_t i = 0; i < ops->size(); ++i) {
        const json& e = (*ops)[i];
        const std::string at = "corrections[" + std::to_string(i) + "]";
        if (!e.is_object()) return malformed(subject, at + ": expected an object with \"op\"");
        const auto op = e.find("op");
        if (op == e.end() || !op->is_string()) return malformed(subject, at + ": no \"op\" (one of " + knownTypes() + ")");
        const std::string type = op->get<std::string>();
        auto parsed = parseAs(type, e);
        if (!parsed) return malformed(subject, at + ": unknown op \"" + type + "\" (one of " + knownTypes() + ")");
        if (!*parsed) return malformed(subject, at + " (" + type + "): " + parsed->error().message);
        list.push_back(std::move(**parsed));
    }
    return list;
}

Result<std::vector<Correction>> readCorrectionsFile(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        return makeError(ErrorCode::NotFound, "corrections reader: " + file.string() + ": no such file");
    std::ifstream in(file, std::ios::binary);
    if (!in) return makeError(ErrorCode::IoError, "corrections reader: " + file.string() + ": cannot open for reading");
    std::ostringstream ss;
    ss << in.rdbuf();
    return parseCorrectionsJson(ss.str(), file.string());
}

} // namespace scantag::model
