#include "core/params/ParameterSet.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <sstream>

namespace scantag {

ParamSpec ParamSpec::real(std::string name, std::string label, std::string unit, double def, double min, double max,
                          std::string help) {
    return ParamSpec{std::move(name), std::move(label), ParamType::Double, std::move(unit), min, max, def, {}, std::move(help)};
}
ParamSpec ParamSpec::integer(std::string name, std::string label, std::string unit, std::int64_t def, std::int64_t min,
                             std::int64_t max, std::string help) {
    return ParamSpec{std::move(name), std::move(label), ParamType::Int, std::move(unit), double(min), double(max), def, {},
                     std::move(help)};
}
ParamSpec ParamSpec::boolean(std::string name, std::string label, bool def, std::string help) {
    return ParamSpec{std::move(name), std::move(label), ParamType::Bool, "", 0, 1, def, {}, std::move(help)};
}
ParamSpec ParamSpec::choice(std::string name, std::string label, std::vector<std::string> choices, std::string def,
                            std::string help) {
    return ParamSpec{std::move(name), std::move(label), ParamType::Choice, "", 0, 0, std::move(def), std::move(choices),
                     std::move(help)};
}
ParamSpec ParamSpec::text(std::string name, std::string label, std::string def, std::string help) {
    return ParamSpec{std::move(name), std::move(label), ParamType::String, "", 0, 0, std::move(def), {}, std::move(help)};
}

ParameterSet::ParameterSet(std::string name, std::vector<ParamSpec> specs) : name_(std::move(name)), specs_(std::move(specs)) {
    resetToDefaults();
}

const ParamSpec* ParameterSet::find(const std::string& param) const {
    for (const auto& s : specs_)
        if (s.name == param) return &s;
    return nullptr;
}

void ParameterSet::resetToDefaults() {
    values_.clear();
    for (const auto& s : specs_) values_[s.name] = s.defaultValue;
}

std::string ParameterSet::toString(const ParamValue& v) {
    struct V {
        std::string operator()(bool b) const { return b ? "true" : "false"; }
        std::string operator()(std::int64_t i) const { return std::to_string(i); }
        std::string operator()(double d) const {
            std::ostringstream os;
            os.imbue(std::locale::classic());
            os.precision(17);
            os << d;
            return os.str();
        }
        std::string operator()(const std::string& s) const { return s; }
    };
    return std::visit(V{}, v);
}

Status ParameterSet::set(const std::string& param, const ParamValue& value) {
    const ParamSpec* spec = find(param);
    const std::string subject = "parameters '" + name_ + "'";
    if (!spec) return makeError(ErrorCode::InvalidArgument, subject + ": unknown parameter '" + param + "'");
    auto wrongType = [&](const char* want) {
        return makeError(ErrorCode::InvalidArgument, subject + ": " + param + " expects " + want);
    };
    auto outOfRange = [&](double v) {
        std::ostringstream os;
        os.imbue(std::locale::classic());
        os << subject << ": " << param << " = " << v << (spec->unit.empty() ? "" : " " + spec->unit) << " is outside ["
           << spec->min << ", " << spec->max << "]";
        return makeError(ErrorCode::InvalidArgument, os.str());
    };
    switch (spec->type) {
    case ParamType::Bool:
        if (!std::holds_alternative<bool>(value)) return wrongType("true or false");
        break;
    case ParamType::Int: {
        if (!std::holds_alternative<std::int64_t>(value)) return wrongType("an integer");
        const double v = double(std::get<std::int64_t>(value));
        if (v < spec->min || v > spec->max) return outOfRange(v);
        break;
    }
    case ParamType::Double: {
        double v;
        if (std::holds_alternative<double>(value)) v = std::get<double>(value);
        else if (std::holds_alternative<std::int64_t>(value)) v = double(std::get<std::int64_t>(value));
        else return wrongType("a number");
        if (!std::isfinite(v)) return wrongType("a finite number");
        if (v < spec->min || v > spec->max) return outOfRange(v);
        values_[param] = v;
        return {};
    }
    case ParamType::String:
        if (!std::holds_alternative<std::string>(value)) return wrongType("text");
        break;
    case ParamType::Choice: {
        if (!std::holds_alternative<std::string>(value)) return wrongType("one of its choices");
        const auto& s = std::get<std::string>(value);
        bool found = false;
        std::string all;
        for (const auto& c : spec->choices) {
            found = found || c == s;
            all += (all.empty() ? "" : ", ") + c;
        }
        if (!found) return makeError(ErrorCode::InvalidArgument, subject + ": " + param + " = '" + s + "' is not one of: " + all);
        break;
    }
    }
    values_[param] = value;
    return {};
}

Status ParameterSet::setFromString(const std::string& param, const std::string& text) {
    const ParamSpec* spec = find(param);
    if (!spec) return makeError(ErrorCode::InvalidArgument, "parameters '" + name_ + "': unknown parameter '" + param + "'");
    auto unparsable = [&]() {
        return makeError(ErrorCode::InvalidArgument, "parameters '" + name_ + "': " + param + ": cannot read '" + text + "'");
    };
    const char* b = text.data();
    const char* e = text.data() + text.size();
    switch (spec->type) {
    case ParamType::Bool:
        if (text == "true" || text == "1" || text == "on" || text == "yes") return set(param, true);
        if (text == "false" || text == "0" || text == "off" || text == "no") return set(param, false);
        return unparsable();
    case ParamType::Int: {
        std::int64_t v = 0;
        auto r = std::from_chars(b, e, v);
        if (r.ec != std::errc() || r.ptr != e) return unparsable();
        return set(param, v);
    }
    case ParamType::Double: {
        double v = 0;
        auto r = std::from_chars(b, e, v);
        if (r.ec != std::errc() || r.ptr != e) return unparsable();
        return set(param, v);
    }
    case ParamType::String:
    case ParamType::Choice: return set(param, text);
    }
    return unparsable();
}

Status ParameterSet::assign(const std::string& assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        return makeError(ErrorCode::InvalidArgument, "parameters '" + name_ + "': expected name=value, got '" + assignment + "'");
    return setFromString(assignment.substr(0, eq), assignment.substr(eq + 1));
}

const ParamValue& ParameterSet::get(const std::string& param) const { return values_.at(param); }

double ParameterSet::getDouble(const std::string& param) const {
    const auto& v = get(param);
    if (auto* i = std::get_if<std::int64_t>(&v)) return double(*i);
    return std::get<double>(v);
}
std::int64_t ParameterSet::getInt(const std::string& param) const { return std::get<std::int64_t>(get(param)); }
bool ParameterSet::getBool(const std::string& param) const { return std::get<bool>(get(param)); }
std::string ParameterSet::getString(const std::string& param) const { return std::get<std::string>(get(param)); }

std::string ParameterSet::toJson() const {
    nlohmann::json values = nlohmann::json::object();
    for (const auto& s : specs_) {
        const auto& v = values_.at(s.name);
        std::visit([&](const auto& x) { values[s.name] = x; }, v);
    }
    return nlohmann::json{{"name", name_}, {"values", values}}.dump();
}

Status ParameterSet::fromJson(const std::string& text) {
    const std::string subject = "parameters '" + name_ + "'";
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return makeError(ErrorCode::MalformedFile, subject + ": not a JSON object");
    if (!j.contains("values") || !j["values"].is_object())
        return makeError(ErrorCode::MalformedFile, subject + ": missing \"values\" object");
    ParameterSet next = *this; // all-or-nothing: a bad entry leaves this set untouched
    for (auto it = j["values"].begin(); it != j["values"].end(); ++it) {
        const ParamSpec* spec = find(it.key());
        if (!spec) return makeError(ErrorCode::InvalidArgument, subject + ": unknown parameter '" + it.key() + "'");
        ParamValue v;
        const auto& x = it.value();
        if (x.is_boolean()) v = x.get<bool>();
        else if (x.is_number_integer()) v = x.get<std::int64_t>();
        else if (x.is_number()) v = x.get<double>();
        else if (x.is_string()) v = x.get<std::string>();
        else return makeError(ErrorCode::InvalidArgument, subject + ": " + it.key() + ": unsupported JSON value");
        if (auto st = next.set(it.key(), v); !st) return st;
    }
    *this = std::move(next);
    return {};
}

} // namespace scantag
