#pragma once
// Master curves of `mixdem emod` results: |E*| over temperature x frequency fitted with the mix
// design library's sigmoid and shift factor (mixdesign/mixture_master_curve.hpp, the fit
// `mastercurve` uses), the phase angles placed at the same reduced frequencies, and a plot of
// both. Needs at least 7 conditions over two temperatures (the fit's 6 parameters).
#include "mixdesign/mixture_master_curve.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>

namespace mixdem::lab {

struct EmodMasterCurves {
  mix::MixtureFit fit;
  nlohmann::json points; // each condition: reduced frequency, |E*|, the sigmoid's, phase
  nlohmann::json plots;  // the SVG files written (PNG beside them)
};

// `results`: the emod results rows. nullopt when there are too few conditions; otherwise writes
// <plot_stem>_modulus and <plot_stem>_phase (.svg, .png).
std::optional<EmodMasterCurves> emod_master_curves(const nlohmann::json& results,
                                                   const std::filesystem::path& plot_stem);

} // namespace mixdem::lab
