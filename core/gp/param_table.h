// A method's parameters as one table of fields: each row gives the JSON key, the member of the
// parameter struct that holds it, what it accepts and what it means. One generic reader and one
// generic writer (gp/detail/method_json.h) serve every table, so a new parameter is a struct
// member and a row:
//
//   struct LinearParams { int maxInstructions = 32; ... };
//   inline constexpr ParamField<LinearParams> kLinearParamTable[] = {
//       Field<&LinearParams::maxInstructions>("max_instructions", 1, 4096, "program length limit"),
//       ...
//   };
//
// Field deduces the kind from the member: an int or a double takes a range, a bool nothing, an
// enum the names of its values. Rules between fields (init_depth at most max_depth, ...) are
// checked by the method's reader after the table.
#ifndef KGP_GP_PARAM_TABLE_H
#define KGP_GP_PARAM_TABLE_H

#include <cstddef>
#include <string_view>
#include <type_traits>

namespace kgp::gp {

/// What a parameter holds.
enum class ParamKind {
  kInt,   ///< an integer in [min, max]
  kReal,  ///< a finite number in [min, max]
  kBool,  ///< true or false
  kEnum,  ///< one of `names`, by name in JSON
};

/// What a parameter accepts and means, whichever struct holds it.
struct ParamSpec {
  std::string_view key;                     ///< the JSON key, e.g. "max_depth"
  ParamKind kind = ParamKind::kInt;
  double min = 0, max = 0;                  ///< kInt, kReal: the accepted range, inclusive
  const std::string_view* names = nullptr;  ///< kEnum: the names of the enum's values 0, 1, ...
  std::size_t nameCount = 0;
  std::string_view doc;                     ///< one line: what the parameter does
};

/// One row of the parameter table of `Params`: a ParamSpec and its member. The value passes
/// as a double, which holds every int, bool (0 or 1) and enum value (its index) exactly.
template <typename Params>
struct ParamField {
  ParamSpec spec;
  double (*get)(const Params& params);
  void (*set)(Params* params, double value);
};

namespace detail {

template <typename MemberPointer>
struct MemberTypes;
template <typename Class, typename Value>
struct MemberTypes<Value Class::*> {
  using ClassType = Class;
  using ValueType = Value;
};
template <auto Member>
using ClassOf = typename MemberTypes<decltype(Member)>::ClassType;
template <auto Member>
using ValueOf = typename MemberTypes<decltype(Member)>::ValueType;

template <auto Member>
double GetMember(const ClassOf<Member>& params) {
  if constexpr (std::is_enum_v<ValueOf<Member>>) return static_cast<int>(params.*Member);
  else return static_cast<double>(params.*Member);
}

template <auto Member>
void SetMember(ClassOf<Member>* params, double value) {
  using Value = ValueOf<Member>;
  if constexpr (std::is_same_v<Value, bool>) params->*Member = value != 0;
  else if constexpr (std::is_enum_v<Value>) params->*Member = static_cast<Value>(static_cast<int>(value));
  else params->*Member = static_cast<Value>(value);
}

template <auto Member>
constexpr ParamField<ClassOf<Member>> Bind(const ParamSpec& spec) {
  return {spec, GetMember<Member>, SetMember<Member>};
}

}  // namespace detail

/// A row for an int member (kInt) or a double member (kReal) accepting [min, max].
template <auto Member>
constexpr ParamField<detail::ClassOf<Member>> Field(std::string_view key, double min, double max,
                                                    std::string_view doc) {
  using Value = detail::ValueOf<Member>;
  static_assert(std::is_same_v<Value, int> || std::is_same_v<Value, double>, "a ranged field is an int or a double");
  const ParamKind kind = std::is_same_v<Value, int> ? ParamKind::kInt : ParamKind::kReal;
  return detail::Bind<Member>({key, kind, min, max, nullptr, 0, doc});
}

/// A row for a bool member (kBool).
template <auto Member>
constexpr ParamField<detail::ClassOf<Member>> Field(std::string_view key, std::string_view doc) {
  static_assert(std::is_same_v<detail::ValueOf<Member>, bool>, "a field without a range or names is a bool");
  return detail::Bind<Member>({key, ParamKind::kBool, 0, 1, nullptr, 0, doc});
}

/// A row for an enum member (kEnum) whose values 0, 1, ... are called `names`.
template <auto Member, std::size_t N>
constexpr ParamField<detail::ClassOf<Member>> Field(std::string_view key, const std::string_view (&names)[N],
                                                    std::string_view doc) {
  static_assert(std::is_enum_v<detail::ValueOf<Member>>, "a field with names is an enum");
  return detail::Bind<Member>({key, ParamKind::kEnum, 0, static_cast<double>(N - 1), names, N, doc});
}

}  // namespace kgp::gp

#endif
