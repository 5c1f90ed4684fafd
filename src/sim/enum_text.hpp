// The text of the enumerations a configuration chooses (Integrator, ContactModel, LandingLaw,
// AnkleStrategy): one name list per enumeration, read by the one to-text (enum_text) and the one
// from-text (enum_from_text), so the config file, `jumpsim keys`, summary.json and the Python
// module spell a choice alike.
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "sim_options.hpp"

namespace jumpsim {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

// EnumNames<E>::list: every value of E with its name, in the order `jumpsim keys` lists them.
template <class E>
struct EnumNames;

template <>
struct EnumNames<Integrator> {
  static constexpr EnumName<Integrator> list[] = {
      {Integrator::rodas5p, "rodas5p"},
      {Integrator::rosenbrock4_eigen, "rosenbrock4_eigen"},
      {Integrator::rosenbrock4, "rosenbrock4"},
      {Integrator::dopri5, "dopri5"},
      {Integrator::bulirsch_stoer, "bulirsch_stoer"},
  };
};

template <>
struct EnumNames<ContactModel> {
  static constexpr EnumName<ContactModel> list[] = {
      {ContactModel::bilateral, "bilateral"},
      {ContactModel::unilateral, "unilateral"},
      {ContactModel::compliant, "compliant"},
  };
};

template <>
struct EnumNames<LandingLaw> {
  static constexpr EnumName<LandingLaw> list[] = {
      {LandingLaw::paper, "paper"},
      {LandingLaw::impedance, "impedance"},
  };
};

template <>
struct EnumNames<AnkleStrategy> {
  static constexpr EnumName<AnkleStrategy> list[] = {
      {AnkleStrategy::feet, "feet"},
      {AnkleStrategy::pivot, "pivot"},
  };
};

template <class E>
concept NamedEnum = requires {
  EnumNames<E>::list;
};

template <NamedEnum E>
constexpr std::span<const EnumName<E>> enum_names() {
  return EnumNames<E>::list;
}

// The name of v ("" for a value outside the list, which no Params holds).
template <NamedEnum E>
constexpr std::string_view enum_text(E v) {
  for (const EnumName<E>& n : enum_names<E>())
    if (n.value == v) return n.name;
  return {};
}

// The value named `text`, if any.
template <NamedEnum E>
constexpr std::optional<E> enum_from_text(std::string_view text) {
  for (const EnumName<E>& n : enum_names<E>())
    if (n.name == text) return n.value;
  return std::nullopt;
}

}  // namespace jumpsim
