#pragma once
// A parameter set declared once. Each row is one parameter: its spec (name, label, unit, range,
// default, help, as ParamSpec::real / integer / ...) and the struct member or members it fills.
// Everything else is derived from the rows, so no copy can drift from another (issue 16 found a
// spec line, a struct default and a from() line per parameter, and some of them disagreeing):
//  - parameters(): the ParameterSet behind GUI forms, `--param SET.NAME=VALUE` and projects;
//  - defaults(obj): the options struct's defaults (its constructor calls it, as PDAL's args.add
//    sets its variable), so `Options o;` in the GUI and a CLI default set give the same values;
//  - read(set): the struct from a set's current values.
// Example (core/registration/Icp.cpp):
//   const ParamTable& icpTable() {
//       static const ParamTable t = ParamTable("icp")
//           .add(ParamSpec::real("voxel_m", "Voxel size", "m", 0.02, 0.0, 0.5, "..."), &IcpOptions::voxelM)
//           .add(ParamSpec::integer("max_iterations", "Maximum iterations", "", 30, 1, 1000), &IcpOptions::maxIterations);
//       return t;
//   }
//   IcpOptions::IcpOptions() { icpTable().defaults(*this); }
// A row may fill several members, of one struct or of several (one RMS limit serves the three
// target fits), and a struct may take rows from several tables (the proposals take the sphere
// radius from "target_fit", so the two can never differ). A member whose type does not hold the
// spec's type, a default outside its range or a name declared twice is a bug: add() throws
// std::logic_error, and the tests that build every table catch it.
// Tables are immutable after construction; reading them is thread-safe.
#include "core/params/ParameterSet.h"

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeindex>
#include <vector>

namespace scantag {

class ParamTable {
public:
    explicit ParamTable(std::string setName) : name_(std::move(setName)) {}

    template <class... Bindings>
    ParamTable& add(ParamSpec spec, Bindings... members) {
        check(spec);
        Row row{std::move(spec), {}};
        (row.bindings.push_back(bind(row.spec, members)), ...);
        rows_.push_back(std::move(row));
        return *this;
    }

    const std::string& name() const { return name_; }
    // The set, every parameter at its declared default.
    ParameterSet parameters() const;
    // Every member of `out` that a row fills takes that row's default.
    template <class T>
    void defaults(T& out) const {
        for (const Row& r : rows_)
            for (const Binding& b : r.bindings)
                if (b.type == typeid(T)) b.assign(&out, r.spec.defaultValue);
    }
    // Every member of `out` that a row fills takes the set's value (the other members are left as
    // they are). Throws std::out_of_range when the set lacks a row's name (not one of this table's
    // sets: a bug, or a set from somewhere else that the caller turns into an error).
    template <class T>
    void read(const ParameterSet& set, T& out) const {
        for (const Row& r : rows_)
            for (const Binding& b : r.bindings)
                if (b.type == typeid(T)) b.assign(&out, set.get(r.spec.name));
    }
    template <class T>
    T read(const ParameterSet& set) const {
        T out;
        read(set, out);
        return out;
    }

private:
    struct Binding {
        std::type_index type;
        std::function<void(void*, const ParamValue&)> assign;
    };
    struct Row {
        ParamSpec spec;
        std::vector<Binding> bindings;
    };

    void check(const ParamSpec& spec) const; // range, duplicate names
    [[noreturn]] void mismatch(const ParamSpec& spec, const char* member) const;

    template <class T, class M>
    Binding bind(const ParamSpec& spec, M T::*member) const {
        if constexpr (std::is_same_v<M, bool>) {
            if (spec.type != ParamType::Bool) mismatch(spec, "bool");
            return {typeid(T), [member](void* o, const ParamValue& v) { static_cast<T*>(o)->*member = std::get<bool>(v); }};
        } else if constexpr (std::is_integral_v<M>) {
            if (spec.type != ParamType::Int) mismatch(spec, "integer");
            return {typeid(T), [member](void* o, const ParamValue& v) {
                        static_cast<T*>(o)->*member = static_cast<M>(std::get<std::int64_t>(v));
                    }};
        } else if constexpr (std::is_floating_point_v<M>) {
            if (spec.type != ParamType::Double) mismatch(spec, "floating-point");
            // A Double parameter may hold an integer (JSON "2" for 2.0); ParameterSet::getDouble
            // reads both, and so does this.
            return {typeid(T), [member](void* o, const ParamValue& v) {
                        const auto* i = std::get_if<std::int64_t>(&v);
                        static_cast<T*>(o)->*member = static_cast<M>(i ? double(*i) : std::get<double>(v));
                    }};
        } else {
            static_assert(std::is_same_v<M, std::string>, "a parameter fills a bool, integer, floating-point or string member");
            if (spec.type != ParamType::String && spec.type != ParamType::Choice) mismatch(spec, "string");
            return {typeid(T), [member](void* o, const ParamValue& v) { static_cast<T*>(o)->*member = std::get<std::string>(v); }};
        }
    }

    std::string name_;
    std::vector<Row> rows_;
};

} // namespace scantag
