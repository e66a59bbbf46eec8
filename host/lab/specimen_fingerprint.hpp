#pragma once
// What makes a specimen: the deck less the tables that only the tests read ([emod], [strength],
// [output], the title), as toml++ writes it (keys sorted, values normalised), so that a test
// reusing a saved specimen can tell whether the deck still describes it. Comments, layout and
// the test tables may change freely; any specimen, material, model or contact-law key may not.
#include <string>

namespace mixdem::lab {

std::string specimen_fingerprint(const std::string& deck_text);

} // namespace mixdem::lab
