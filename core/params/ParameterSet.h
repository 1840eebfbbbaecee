#pragma once
// Typed, named parameters with units, ranges and defaults. One description serves the GUI (forms
// are built from the specs), the CLI (--param name=value) and saved projects (JSON).
// Setting a value checks type and range and returns an Error naming the set and the parameter.
#include "core/base/Result.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace scantag {

enum class ParamType { Bool, Int, Double, String, Choice };

using ParamValue = std::variant<bool, std::int64_t, double, std::string>;

struct ParamSpec {
    std::string name;   // machine name, e.g. "voxel_size_m"
    std::string label;  // for forms, e.g. "Voxel size"
    ParamType type = ParamType::Double;
    std::string unit;   // "m", "deg", "" ...
    double min = 0;     // inclusive range for Int/Double; ignored otherwise
    double max = 0;
    ParamValue defaultValue;
    std::vector<std::string> choices; // for Choice
    std::string help;

    static ParamSpec real(std::string name, std::string label, std::string unit, double def, double min, double max,
                          std::string help = {});
    static ParamSpec integer(std::string name, std::string label, std::string unit, std::int64_t def, std::int64_t min,
                             std::int64_t max, std::string help = {});
    static ParamSpec boolean(std::string name, std::string label, bool def, std::string help = {});
    static ParamSpec choice(std::string name, std::string label, std::vector<std::string> choices, std::string def,
                            std::string help = {});
    static ParamSpec text(std::string name, std::string label, std::string def, std::string help = {});
};

class ParameterSet {
public:
    ParameterSet() = default;
    ParameterSet(std::string name, std::vector<ParamSpec> specs);

    const std::string& name() const { return name_; }
    const std::vector<ParamSpec>& specs() const { return specs_; }
    const ParamSpec* find(const std::string& param) const;

    Status set(const std::string& param, const ParamValue& value);
    // Parses text as the parameter's type (locale-independent), e.g. from "--param voxel_size_m=0.02".
    Status setFromString(const std::string& param, const std::string& text);
    // "name=value"
    Status assign(const std::string& assignment);
    void resetToDefaults();

    const ParamValue& get(const std::string& param) const; // throws std::out_of_range for unknown names
    double getDouble(const std::string& param) const;     // Int or Double
    std::int64_t getInt(const std::string& param) const;
    bool getBool(const std::string& param) const;
    std::string getString(const std::string& param) const; // String or Choice

    // {"name": "...", "values": {param: value, ...}}; fromJson ignores nothing silently: unknown
    // parameters and bad values are errors.
    std::string toJson() const;
    Status fromJson(const std::string& json);

    static std::string toString(const ParamValue& v);

private:
    std::string name_;
    std::vector<ParamSpec> specs_;
    std::map<std::string, ParamValue> values_;
};

} // namespace scantag
