#include "host/dem/contact_law_registry.hpp"

#include "host/contact/law_registry.hpp"
#include "math/error.hpp"

#include <fmt/format.h>

#include <cstring>
#include <type_traits>
#include <variant>

namespace mixdem::dem {

namespace {

template <std::size_t I>
LawParameters parameters_from(ContactLaw law, const double* values, std::int64_t count,
                              const std::string& checkpoint_path) {
  if (count == 0) return std::monostate{};
  if constexpr (I < std::variant_size_v<LawParameters>) {
    // Alternative I holds the Pair of law I - 1 (model.hpp lists them in ContactLaw's order).
    if (static_cast<std::size_t>(law) + 1 != I)
      return parameters_from<I + 1>(law, values, count, checkpoint_path);
    using Pair = std::variant_alternative_t<I, LawParameters>;
    if (count * sizeof(double) != sizeof(Pair))
      throw InputError(checkpoint_path,
                       fmt::format("{} parameters for law '{}', which has {}", count, law_name(law),
                                   sizeof(Pair) / sizeof(double)));
    Pair p; // trivially copyable (parameter_doubles asserts it); void*: no -Wclass-memaccess
    std::memcpy(static_cast<void*>(&p), values, sizeof(Pair));
    return p;
  } else {
    throw InputError(checkpoint_path, "pair-law parameters of an unknown law");
  }
}

} // namespace

std::string_view law_name(ContactLaw law) {
  return contact::contact_laws().at(static_cast<std::size_t>(law)).name;
}

std::optional<ContactLaw> law_named(std::string_view name) {
  const contact::LawInfo* info = contact::find_contact_law(name);
  if (!info) return std::nullopt;
  return static_cast<ContactLaw>(info - contact::contact_laws().data());
}

std::string known_law_names() {
  return contact::contact_law_names();
}

std::vector<double> parameter_doubles(const LawParameters& parameters) {
  return std::visit(
      [](const auto& p) {
        using Pair = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<Pair, std::monostate>) {
          return std::vector<double>{};
        } else {
          static_assert(std::is_trivially_copyable_v<Pair> && sizeof(Pair) % sizeof(double) == 0,
                        "a law's Pair is plain doubles");
          std::vector<double> out(sizeof(Pair) / sizeof(double));
          std::memcpy(out.data(), &p, sizeof(Pair));
          return out;
        }
      },
      parameters);
}

LawParameters parameters_from_doubles(ContactLaw law, const double* values, std::int64_t count,
                                      const std::string& source) {
  return parameters_from<1>(law, values, count, source);
}

} // namespace mixdem::dem
