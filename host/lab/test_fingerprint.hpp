#pragma once
// What makes the results of a lab test (`mixdem emod`, `mixdem strength`) comparable from one run
// to the next: the deck as toml++ writes it (keys sorted, values normalised) less the title, the
// [output] table and the list of conditions to run (emod.frequencies, strength.rates), plus the
// text of the [emod] parameters file the mastic comes from. A run keeps the rows of an earlier
// run in its folder only when both fingerprints agree; every other key changes what a row means.
#include <string>

namespace mixdem::lab {

// `parameters_file`: the file [emod] parameters names, "" when none.
std::string test_fingerprint(const std::string& deck_text, const std::string& parameters_file);

} // namespace mixdem::lab
