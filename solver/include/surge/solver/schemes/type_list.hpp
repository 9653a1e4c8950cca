// Run-time choice among compile-time alternatives: calls fn(T{}) for the first T of a
// TypeList whose T::selected(args...) is true, so the pair loop of the chosen model is
// compiled without run-time switches.
#pragma once

#include <stdexcept>

namespace surge::solver {

template <class... Ts>
struct TypeList {};

template <class Fn, class... Args>
void select_first(TypeList<>, const char* what, Fn&&, const Args&...) {
    throw std::logic_error(std::string("no ") + what + " model matches the case");
}

template <class T, class... Ts, class Fn, class... Args>
void select_first(TypeList<T, Ts...>, const char* what, Fn&& fn, const Args&... args) {
    if (T::selected(args...)) fn(T{});
    else select_first(TypeList<Ts...>{}, what, fn, args...);
}

}  // namespace surge::solver
