// What urdfdom forgives and a robot description must not have: urdfdom reads "1.5abc" as 1.5, takes
// NaN, infinity and a missing mass, and keeps the first of two <origin> or <parent> elements. This
// check reads the XML once more, strictly, before the model is used.
#pragma once

#include <string>
#include <vector>

namespace cograsp::robot {

// Throws io::InputError naming file, line, element and attribute when a <link> or <joint> has a
// child element twice, a number that is not a whole finite decimal (or the wrong count of them), a
// mass that is negative or an inertia with a negative principal moment. Returns what is accepted
// but worth a word: inertias that break the triangle inequality (identified sets often do).
std::vector<std::string> check_urdf_syntax(const std::string& file, const std::string& xml);

}  // namespace cograsp::robot
