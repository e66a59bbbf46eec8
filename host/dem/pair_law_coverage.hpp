#pragma once
// Every material pair a bed can form (ball-ball between the balls' materials, wall-ball between
// a wall's material and theirs) whose law takes parameters of its own (Burger's, the bonded laws:
// not from the materials' constants) must have them in a PairLaw. A Model assembled in code could
// otherwise name such a law as Model::law, or a PairLaw without its Pair, and the pass tables and
// time-step bounds would have no parameters to read.
#include "host/dem/model.hpp"

#include <vector>

namespace mixdem::dem {

// `ball_materials`: the materials balls (pebbles included) have. InputError naming "model.law"
// or "pair_laws[i]", the law and the two materials, on the first pair without its parameters.
void require_pair_law_parameters(const Model& model, const std::vector<int>& ball_materials);

} // namespace mixdem::dem
