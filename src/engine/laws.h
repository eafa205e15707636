#pragma once
// the contact laws the engine runs, one line each in TALUS_LAWS: its ContactLawKind (model.h)
// and its type (law.h), whose header is included below. from the list: the kernels built for
// each law (contacts.h, contacts.cpp), the constants a world keeps of the law its model picks,
// and with_law, the one switch over laws (once a step, not once a pair).
#include <stdexcept>
#include <variant>

#include "engine/law.h"
#include "engine/model.h"
#include "engine/viscoelastic_law.h"

#define TALUS_LAWS(X) X(visco_elastic, ViscoElasticLaw)

namespace talus {

#define TALUS_LAW_CHECK(kind, Law) static_assert(ContactLawType<Law>);
TALUS_LAWS(TALUS_LAW_CHECK)
#undef TALUS_LAW_CHECK

namespace law_detail {
template <class First, class... Laws>
struct ConstantsOf {
  using type = std::variant<typename Laws::Constants...>;
};
}  // namespace law_detail

// the constants of any law of the list (a world's, of the law its model picks).
#define TALUS_LAW_TYPE(kind, Law) , Law
using AnyLawConstants = law_detail::ConstantsOf<void TALUS_LAWS(TALUS_LAW_TYPE)>::type;
#undef TALUS_LAW_TYPE

// calls f(Law{}) with the law of `kind`. a kind the list lacks is a compile warning (-Wswitch).
template <class F>
decltype(auto) with_law(ContactLawKind kind, F&& f) {
  switch (kind) {
#define TALUS_LAW_CASE(kind, Law) \
  case ContactLawKind::kind:      \
    return f(Law{});
    TALUS_LAWS(TALUS_LAW_CASE)
#undef TALUS_LAW_CASE
  }
  throw std::logic_error("unknown contact law");
}

// the constants of the model's law, dt still 0 (World::set_time_step sets it).
inline AnyLawConstants law_constants(const Model& model) {
  return with_law(model.contact.law,
                  [&]<class Law>(Law) { return AnyLawConstants{Law::constants(model)}; });
}

}  // namespace talus
