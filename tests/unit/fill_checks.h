#pragma once
// What the tests of the tuft generator (test_fill.cpp, test_fill_crown_neck.cpp,
// test_hairstyle.cpp) read off a fill's output: angles wrapped like the generator's, a root's
// direction from H on sphereHead(), every tuft of a fill, the o and y of a crown or neck name.

#include "tuft/fill.h"
#include "tuft/project.h"

#include "fills.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace tuft::test {

constexpr double kFillPi = 3.14159265358979323846;

//! An angle wrapped into (-pi, pi].
inline double wrap(double a) {
  a = std::remainder(a, 2 * kFillPi);
  return a <= -kFillPi ? a + 2 * kFillPi : a;
}

//! The direction from H of a tuft's root, on sphereHead().
inline Vec3 rootDir(const Tuft& t) {
  return t.points.front() - sphereHead().center();
}

//! Every tuft a fill made, around first.
inline std::vector<const Tuft*> allTufts(const FillResult& r) {
  std::vector<const Tuft*> all;
  for (const auto* list : {&r.around, &r.crown, &r.neck})
    for (const Tuft& t : *list) all.push_back(&t);
  return all;
}

//! "fill 2 U3.4" -> {3, 4}.
inline std::pair<int, int> parentAndStep(const std::string& name) {
  const std::size_t at = name.find_last_of("UD");
  const std::size_t dot = name.find('.', at);
  return {std::stoi(name.substr(at + 1, dot - at - 1)), std::stoi(name.substr(dot + 1))};
}

} // namespace tuft::test
