#include "host/cli/design_report.hpp"

#include "host/cli/check_report.hpp"
#include "host/cli/master_curve_json.hpp"
#include "host/cli/mix_json.hpp"
#include "host/cli/output.hpp"
#include "host/cli/superpave_json.hpp"
#include "host/io/atomic_file.hpp"
#include "math/units.hpp"
#include "mixdem_version.hpp"

#include <fmt/format.h>

namespace mixdem::cli {

namespace {
using nlohmann::json;
namespace units = math::units;

json gradation_json(const mix::Gradation& g) {
  json rows = json::array();
  for (const mix::SievePassing& p : g.points())
    rows.push_back({{"sieve_mm", p.opening_mm}, {"passing_percent", p.percent_passing}});
  return rows;
}

json evaluation_json(const mix::BlendEvaluation& e) {
  const json checks = checks_json(e.checks);
  json j{{"gradation", gradation_json(e.gradation)},
         {"classification", to_json(e.classification)},
         {"fv_table", e.fv_table},
         {"vma_percent", e.vma_percent},
         {"gsb", e.gsb},
         {"pba_percent", e.pba_percent},
         {"vfa_percent", e.vfa_percent},
         {"pbe_percent", e.pbe_percent},
         {"pb_exact_percent", e.pb_exact_percent},
         {"pb_seed_approximation_percent", e.pb_seed_percent},
         {"pb_percent", e.pb_percent},
         {"dust_to_binder", e.dust_to_binder},
         {"checks", checks},
         {"pass", e.pass()}};
  if (e.bailey) j["bailey"] = to_json(*e.bailey);
  j["m323_classification"] = e.m323 ? to_json(*e.m323) : json();
  return j;
}

std::string names(const mix::DesignInput& in, const std::vector<std::size_t>& idx) {
  std::string s;
  for (std::size_t j : idx)
    s += (s.empty() ? "" : ", ") + in.stockpiles[j].name;
  return s.empty() ? "-" : s;
}

std::string percent_list(const mix::DesignInput& in, const std::vector<double>& p) {
  std::string s;
  for (std::size_t j = 0; j < p.size(); ++j)
    s += fmt::format("{}{} {:.1f} %", j ? ", " : "", in.stockpiles[j].name, p[j]);
  return s;
}

std::string practice_text(const mix::DesignPractice& p) {
  std::string o;
  if (p.film_thickness)
    o += fmt::format("  film thickness {:.2f} um (surface area {:.3f} m2/kg, MS-2 factors)\n",
                     p.film_thickness->thickness_um, p.film_thickness->surface_area_m2_per_kg);
  else
    o += "  film thickness not shown: " + p.film_thickness_note + "\n";
  if (p.trial_binder)
    o += fmt::format(
        "  R 35 initial trial binder of the trial blend: Pbi {:.2f} % (Gsb {:.3f}, Gsa "
        "{:.3f}, Gse {:.3f}, Vba {:.4f}, Vbe {:.4f})\n",
        p.trial_binder->estimate.pbi_percent, p.trial_binder->gsb, p.trial_binder->gsa,
        p.trial_binder->estimate.gse, p.trial_binder->estimate.vba, p.trial_binder->estimate.vbe);
  const mix::TrafficLevel& l = p.traffic_level;
  o += fmt::format("  gyratory compaction ({}): Nini {}, Ndes {}, Nmax {}; %Gmm <= {:g} at Nini, "
                   "{:g} at Ndes, <= {:g} at Nmax (AASHTO R 35 / M 323)\n",
                   l.label, l.n_initial, l.n_design, l.n_maximum, l.gmm_initial_max, l.gmm_design,
                   l.gmm_maximum_max);
  if (p.rap) {
    const mix::RapBlend& b = p.rap->blend;
    o += fmt::format("  RAP '{}' {:.1f} % of aggregate ({}): {:.2f} % of mix, brings {:.2f} % "
                     "binder; virgin binder {:.2f} %; binder replacement ratio {:.3f} -> {}",
                     p.rap->stockpile, p.rap->aggregate_percent, p.rap->basis, b.rap_percent_of_mix,
                     b.rap_binder_percent_of_mix, b.virgin_binder_percent,
                     b.binder_replacement_ratio, mix::rap_selection_name(b.selection));
    if (b.recommended_virgin_grade)
      o += " (" + mix::pg_grade_text(*b.recommended_virgin_grade) + ")";
    if (b.virgin_critical_high_c)
      o += fmt::format(" (virgin binder critical temperatures needed: high >= {:.1f} C, low <= "
                       "{:.1f} C)",
                       *b.virgin_critical_high_c, *b.virgin_critical_low_c);
    if (b.virgin_grade_ok) o += *b.virgin_grade_ok ? "; virgin grade ok" : "; virgin grade NOT ok";
    if (!b.note.empty()) o += "; " + b.note;
    o += "\n";
  }
  return o;
}

json practice_json(const mix::DesignPractice& p) {
  json j{{"traffic_level", to_json(p.traffic_level)},
         {"r35_trial_binder", p.trial_binder ? to_json(*p.trial_binder) : json()},
         {"film_thickness", p.film_thickness ? to_json(*p.film_thickness) : json()},
         {"rap", p.rap ? to_json(*p.rap) : json()}};
  if (!p.film_thickness) j["film_thickness_note"] = p.film_thickness_note;
  return j;
}

json provenance(const DesignDeck& deck) {
  return {{"mixdem_version", version_string}, {"deck_file", deck.file}, {"input_deck", deck.text}};
}
} // namespace

std::string design_text(const DesignDeck& deck, const mix::DesignReport& r) {
  const mix::DesignInput& in = deck.design;
  const mix::BlendEvaluation& t = r.trial;
  const mix::BlendEvaluation& f = r.final_design;
  std::string o = fmt::format("MixDEM {} design: {}\n  deck {}\n\n", version_string,
                              in.title.empty() ? "(untitled)" : in.title, deck.file);

  o += "Step 1  Trial blend (Table C-1)\n";
  o += fmt::format("  {:>8}", "sieve mm");
  for (const mix::Stockpile& s : in.stockpiles)
    o += fmt::format(" {:>10}",
                     s.name + " " +
                         fmt::format("{:g}%", in.trial_percent[&s - in.stockpiles.data()]));
  o += fmt::format(" {:>10}\n", "combined");
  for (std::size_t i = 0; i < r.trial_gradation.size(); ++i) {
    o += fmt::format("  {:>8}", mix::format_opening(r.trial_gradation.points()[i].opening_mm));
    for (std::size_t j = 0; j < in.stockpiles.size(); ++j)
      o += fmt::format(" {:>10.1f}", in.stockpiles[j].gradation.points()[i].percent_passing);
    o += fmt::format(" {:>10.4g}\n", r.trial_gradation.points()[i].percent_passing);
  }
  if (in.round_combined)
    o += "  combined gradation rounded as Table C-1 prints it (whole %, 0.1 % on 0.075 mm)\n";
  bool cp = true;
  for (const mix::Check& c : t.checks)
    if (c.id.rfind("control_point_", 0) == 0) cp = cp && c.pass;
  o += fmt::format("  Superpave control points (NMAS {} mm): {}\n\n",
                   mix::format_opening(in.nmps_mm), cp ? "pass" : "FAIL");

  o += "Step 2  Gradation type (eqs. 5.2-5.4, Table 8-1)\n";
  o += fmt::format("  NMPS {} mm, Dmax {} mm, Pdc = {:.1f} over sieves",
                   mix::format_opening(t.classification.nmps_mm),
                   mix::format_opening(t.classification.dmax_mm), t.classification.pdc);
  for (double s : t.classification.critical_sieves_mm)
    o += " " + mix::format_opening(s);
  o += fmt::format(" -> {}-graded{}\n", mix::to_string(t.classification.type),
                   t.classification.extension
                       ? " (critical sieves extended beyond the seed's 12.5 mm rule)"
                       : "");
  if (t.m323)
    o += fmt::format("  AASHTO M 323: {:.1f} % passing the {} mm primary control sieve (limit "
                     "{:g}) -> {}-graded\n",
                     t.m323->passing_percent, mix::format_opening(t.m323->pcs.sieve_mm),
                     t.m323->pcs.passing_percent, t.m323->coarse_graded ? "coarse" : "fine");
  o += "\n";

  o += "Step 3  VMA of the trial blend (Table C-4)\n" + mix::format_worksheet(r.trial_worksheet);
  const mix::Adjustment& a = r.adjustment;
  o += fmt::format("  VMA {:.2f} %, range {} %, target {:g} %: ", a.vma_percent,
                   limits_text(a.vma_limits), a.vma_target);
  if (a.need == mix::Adjustment::Need::none) {
    o += "within the range, no adjustment needed\n";
  } else {
    o += fmt::format("{} VMA: raise {}; lower {}\n",
                     a.need == mix::Adjustment::Need::lower_vma ? "lower" : "raise",
                     names(in, a.raise), names(in, a.lower));
    o += "  dVMA per point of stockpile added:";
    for (std::size_t j = 0; j < a.dvma_dstockpile.size(); ++j)
      o += fmt::format(" {} {:+.3f}", in.stockpiles[j].name, a.dvma_dstockpile[j]);
    o += "\n  moves to the target VMA (best first):\n";
    for (const mix::StockpileMove& m : a.moves) {
      o += fmt::format("    raise {} / lower {}: {:+.3f} VMA per point",
                       in.stockpiles[m.raise].name, in.stockpiles[m.lower].name, m.dvma_per_point);
      if (m.points) {
        o += fmt::format(", move {:.1f} points -> {} (VMA {:.2f} %)", *m.points,
                         percent_list(in, m.percent), m.vma_percent);
        std::string fails;
        for (const std::string& id : m.failing_checks)
          fails += (fails.empty() ? "" : ", ") + id;
        o += fails.empty() ? ", all checks pass" : ", fails " + fails;
      } else {
        o += ", cannot reach the target within 0-100 %";
      }
      o += "\n";
    }
  }
  o += fmt::format("  Final design: {}\n", mix::final_source_text(r.final_source));
  if (in.final_blend && !in.final_blend->note.empty())
    o += "    note: " + in.final_blend->note + "\n";
  if (r.final_percent) o += "    proportions: " + percent_list(in, *r.final_percent) + "\n";
  o += fmt::format("  final type {}-graded (Pdc {:.1f})\n", mix::to_string(f.classification.type),
                   f.classification.pdc);
  o += mix::format_worksheet(r.final_worksheet) + "\n";

  o += "Step 4  Binder content (eqs. 8.7-8.9)\n";
  o += fmt::format("  VMA {:.2f} %, Va {:g} %, Gb {:g}, Gsb {:.3f}, Pba {:.2f} %\n", f.vma_percent,
                   in.volumetrics.air_voids_percent, in.volumetrics.binder_gravity, f.gsb,
                   f.pba_percent);
  o +=
      fmt::format("  VFA {:.1f} %   Pbe {:.2f} %   Pb {:.2f} % (exact Ps = 100 - Pb)   Pb {:.2f} % "
                  "(seed eq. 8: Ps = 100 - Pbe)\n",
                  f.vfa_percent, f.pbe_percent, f.pb_exact_percent, f.pb_seed_percent);
  o += fmt::format("  design binder content: {:.2f} %\n", f.pb_percent);
  o += practice_text(r.practice);
  o += "\n";

  o += fmt::format("Step 5  |E*| of the E* specimens, Hirsch '{}' on the AMPT grid\n",
                   in.modulus.hirsch.name);
  o += fmt::format("  specimen VMA {:.2f} % (design + {:g} %), VFA {:.1f} % at {:g} % air voids\n",
                   r.specimen_vma_percent, in.modulus.correction.increment_percent,
                   r.specimen_vfa_percent, in.modulus.specimen_air_voids_percent);
  o += "  binder: " + in.binder.description + "\n";
  o += fmt::format("  {:>6} {:>7} {:>12} {:>8} {:>12} {:>10} {:>8}\n", "T C", "f Hz", "|G*| kPa",
                   "delta", "|E*| MPa", "|E*| ksi", "Pc");
  for (const mix::SpecimenModulus& m : r.modulus)
    o += fmt::format("  {:>6.1f} {:>7g} {:>12.4g} {:>8.1f} {:>12.0f} {:>10.1f} {:>8.4f}\n",
                     units::k_to_c(m.temperature_k), m.frequency_hz, m.binder.modulus_pa / 1e3,
                     m.binder.phase_angle_deg, units::pa_to_mpa(m.mixture.modulus_pa),
                     units::pa_to_psi(m.mixture.modulus_pa) / 1e3, m.mixture.contact_factor);
  if (r.master_curve) {
    // The design fits with the polynomial shift (MixtureFitOptions default): c1, c2 = a1, a2.
    const mix::SigmoidParameters& s = r.master_curve->curve.sigmoid;
    const mix::ShiftFactor& shift = r.master_curve->curve.shift;
    o += fmt::format(
        "  master curve at {:.1f} C: log10|E*| (Pa) = {:.4f} + {:.4f} / (1 + exp({:.4f} "
        "{:+.4f} log10 fr)), log a(T) = {:.5g} dT {:+.5g} dT^2; log R2 {:.4f}\n",
        units::k_to_c(shift.reference_temperature_k), s.delta, s.alpha, s.beta, s.gamma, shift.c1,
        shift.c2, r.master_curve->log_r2);
  }
  o += "\nStep 6  Agency checks of the final design\n";
  o += check_lines(f.checks);
  o += fmt::format("\nResult: {}  (VMA {:.2f} %, Pbe {:.2f} %, Pb {:.2f} %)\n",
                   r.pass() ? "all checks pass" : "some checks FAIL", f.vma_percent, f.pbe_percent,
                   f.pb_percent);
  return o;
}

json design_json(const DesignDeck& deck, const mix::DesignReport& r) {
  const mix::DesignInput& in = deck.design;
  const mix::BlendEvaluation& f = r.final_design;
  json stockpiles = json::array();
  for (std::size_t j = 0; j < in.stockpiles.size(); ++j)
    stockpiles.push_back({{"name", in.stockpiles[j].name},
                          {"trial_percent", in.trial_percent[j]},
                          {"gradation", gradation_json(in.stockpiles[j].gradation)}});
  const mix::Adjustment& a = r.adjustment;
  json moves = json::array();
  for (const mix::StockpileMove& m : a.moves)
    moves.push_back({{"raise", in.stockpiles[m.raise].name},
                     {"lower", in.stockpiles[m.lower].name},
                     {"dvma_per_point", m.dvma_per_point},
                     {"points", m.points ? json(*m.points) : json()},
                     {"percent", m.percent},
                     {"vma_percent", m.points ? json(m.vma_percent) : json()},
                     {"failing_checks", m.failing_checks}});
  auto stock_names = [&](const std::vector<std::size_t>& idx) {
    json n = json::array();
    for (std::size_t j : idx)
      n.push_back(in.stockpiles[j].name);
    return n;
  };
  const char* need = a.need == mix::Adjustment::Need::none        ? "none"
                     : a.need == mix::Adjustment::Need::lower_vma ? "lower_vma"
                                                                  : "raise_vma";
  json modulus = json::array();
  for (const mix::SpecimenModulus& m : r.modulus)
    modulus.push_back({{"temperature_c", units::k_to_c(m.temperature_k)},
                       {"frequency_hz", m.frequency_hz},
                       {"binder_modulus_pa", m.binder.modulus_pa},
                       {"binder_phase_angle_deg", m.binder.phase_angle_deg},
                       {"e_star_mpa", units::pa_to_mpa(m.mixture.modulus_pa)},
                       {"e_star_psi", units::pa_to_psi(m.mixture.modulus_pa)},
                       {"pc", m.mixture.contact_factor},
                       {"phase_angle_deg",
                        m.mixture.phase_angle_deg ? json(*m.mixture.phase_angle_deg) : json()}});
  json j = provenance(deck);
  j["vma_percent"] = f.vma_percent;
  j["pbe_percent"] = f.pbe_percent;
  j["pb_percent"] = f.pb_percent;
  j["vfa_percent"] = f.vfa_percent;
  j["pass"] = r.pass();
  j["title"] = in.title;
  j["step1_trial_blend"] = {{"stockpiles", stockpiles},
                            {"combined", gradation_json(r.trial_blend.by_mass)},
                            {"evaluated", gradation_json(r.trial_gradation)},
                            {"rounded_as_reported", in.round_combined}};
  j["trial"] = evaluation_json(r.trial);
  j["step3_vma_worksheet"] = to_json(r.trial_worksheet);
  j["step3_adjustment"] = {{"vma_percent", a.vma_percent},
                           {"vma_limits", limits_json(a.vma_limits)},
                           {"vma_target", a.vma_target},
                           {"need", need},
                           {"raise", stock_names(a.raise)},
                           {"lower", stock_names(a.lower)},
                           {"dvma_dstockpile", a.dvma_dstockpile},
                           {"sensitivity", to_json(a.sensitivity)},
                           {"moves", moves}};
  j["final"] = evaluation_json(f);
  j["final"]["source"] = mix::final_source_text(r.final_source);
  j["final"]["note"] = in.final_blend ? in.final_blend->note : "";
  j["final"]["percent"] = r.final_percent ? json(*r.final_percent) : json();
  j["final"]["worksheet"] = to_json(r.final_worksheet);
  j["superpave"] = practice_json(r.practice);
  j["film_thickness_um"] =
      r.practice.film_thickness ? json(r.practice.film_thickness->thickness_um) : json();
  j["step5_modulus"] = {{"hirsch", in.modulus.hirsch.name},
                        {"binder", in.binder.description},
                        {"specimen_vma_percent", r.specimen_vma_percent},
                        {"specimen_vfa_percent", r.specimen_vfa_percent},
                        {"specimen_air_voids_percent", in.modulus.specimen_air_voids_percent},
                        {"vma_increment_percent", in.modulus.correction.increment_percent},
                        {"grid", modulus}};
  j["step5_modulus"]["master_curve"] =
      r.master_curve ? specimen_master_curve_json(*r.master_curve, r.modulus) : json();
  return j;
}

std::string optimize_text(const DesignDeck& deck, const mix::OptimizeResult& r) {
  const mix::DesignInput& in = deck.design;
  std::string o = fmt::format("MixDEM {} optimize: {}\n  deck {}\n  {}; objective {}; f_v table "
                              "{} ({}-graded)\n\n",
                              version_string, in.title, deck.file, r.algorithm,
                              mix::optimize_objective_name(deck.optimize.objective), r.fv_table,
                              mix::to_string(r.gradation_type));
  o += r.feasible ? "Feasible blend found: " + percent_list(in, r.percent) + "\n"
                  : "NO feasible blend: every start ends outside some constraint. The blend "
                    "closest to feasible is " +
                        percent_list(in, r.percent) + "\n";
  if (r.evaluation)
    o +=
        fmt::format("  VMA {:.2f} %, VFA {:.1f} %, Pbe {:.2f} %, Pb {:.2f} %, dust-to-binder "
                    "{:.2f}, objective {:.6g}\n",
                    r.evaluation->vma_percent, r.evaluation->vfa_percent, r.evaluation->pbe_percent,
                    r.evaluation->pb_percent, r.evaluation->dust_to_binder, r.objective);
  o += fmt::format("  {} starts, {} evaluations\n\nConstraints:\n", r.starts, r.evaluations);
  for (const mix::ConstraintStatus& s : r.constraints)
    o += fmt::format("  {:<44} {:>9.3f} {:<4} {:<16} {}{}\n", s.check.label, s.check.value,
                     s.check.unit, limits_text(s.check.limits), s.check.pass ? "pass" : "FAIL",
                     s.binding ? (s.violation > 0 ? "  (binding: violated)" : "  (binding)") : "");
  std::string binding;
  for (const mix::ConstraintStatus& s : r.constraints)
    if (s.violation > 0) binding += (binding.empty() ? "" : ", ") + s.check.id;
  if (!r.feasible) o += "\nViolated (binding) constraints: " + binding + "\n";
  return o;
}

json optimize_json(const DesignDeck& deck, const mix::OptimizeResult& r) {
  const mix::DesignInput& in = deck.design;
  json j = provenance(deck);
  j["feasible"] = r.feasible;
  json props = json::object();
  for (std::size_t k = 0; k < r.percent.size(); ++k)
    props[in.stockpiles[k].name] = r.percent[k];
  j["percent"] = props;
  if (r.evaluation) {
    j["vma_percent"] = r.evaluation->vma_percent;
    j["pbe_percent"] = r.evaluation->pbe_percent;
    j["pb_percent"] = r.evaluation->pb_percent;
    j["evaluation"] = evaluation_json(*r.evaluation);
  }
  j["objective"] = {{"name", mix::optimize_objective_name(deck.optimize.objective)},
                    {"value", r.objective}};
  json cons = json::array();
  json binding = json::array();
  for (const mix::ConstraintStatus& s : r.constraints) {
    json c = check_json(s.check);
    c["violation"] = s.violation;
    c["binding"] = s.binding;
    cons.push_back(c);
    if (r.feasible ? s.binding : s.violation > 0) binding.push_back(s.check.id);
  }
  j["constraints"] = cons;
  j["binding_constraints"] = binding;
  j["algorithm"] = r.algorithm;
  j["fv_table"] = r.fv_table;
  j["gradation_type"] = mix::to_string(r.gradation_type);
  j["starts"] = r.starts;
  j["evaluations"] = r.evaluations;
  return j;
}

void write_report_file(const std::string& path, const json& j) {
  io::write_file_atomically(path, json_text(j));
}

} // namespace mixdem::cli
