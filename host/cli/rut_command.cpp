// mixdem rut: the chapter-10 elasto-visco-plastic model on a simulated laboratory test (IDT,
// uniaxial, triaxial, creep, repeated loading), and `rut fit`, which fits it to a measured IDT.
#include "host/cli/commands_list.hpp"
#include "host/cli/csv_columns.hpp"
#include "host/cli/output.hpp"
#include "host/cli/rut_deck.hpp"
#include "host/constitutive/idt_fit.hpp"
#include "host/io/atomic_file.hpp"
#include "host/io/line_plot.hpp"
#include "host/io/toml_text.hpp"
#include "math/error.hpp"
#include "mixdem_version.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

namespace mixdem::cli {
namespace {
using namespace constitutive;
using math::units::Dimension;

struct RutOptions {
  std::string deck, output;
};

struct FitOptions {
  std::string data, start, output;
  std::string diameter = "100 mm", thickness = "38.4 mm";
};

std::vector<double> in_kpa(const std::vector<double>& pa) {
  std::vector<double> k;
  k.reserve(pa.size());
  for (double v : pa)
    k.push_back(v / 1e3);
  return k;
}

bool is_idt(const RutDeck& d) {
  return d.test.kind == TestKind::idt;
}

std::string curve_csv(const RutDeck& d, const io::DeckTable& deck, const TestCurve& c) {
  std::string s = fmt::format("# mixdem {} rut {} ({}), deck {}\n", version_string,
                              test_kind_name(d.test.kind), d.name, deck.source().file);
  s += "time_s,strain,stress_kpa,damage_1,damage_2,viscoplastic_strain,axial_strain,"
       "lateral_strain\n";
  for (std::size_t i = 0; i < c.time_s.size(); ++i)
    s += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", c.time_s[i],
                     c.strain[i], c.stress_pa[i] / 1e3, c.damage_1[i], c.damage_2[i],
                     c.viscoplastic_strain[i], c.axial_strain[i], c.lateral_strain[i]);
  return s;
}

void write_plots(const RutDeck& d, const TestCurve& c, const std::string& stem) {
  const std::string who = d.name.empty() ? std::string(test_kind_name(d.test.kind)) : d.name;
  const std::string strain_label =
      is_idt(d) ? "horizontal strain at the centre" : "axial strain (shortening +)";
  io::LinePlot stress{who + ": stress-strain (" + test_kind_name(d.test.kind) + ")",
                      strain_label,
                      is_idt(d) ? "horizontal stress (kPa)" : "deviator stress (kPa)",
                      false,
                      false,
                      {{"model", c.strain, in_kpa(c.stress_pa), false}}};
  io::write_line_plot(stress, stem + "_stress_strain");
  io::LinePlot damage{
      who + ": damage evolution",
      strain_label,
      "damage",
      false,
      false,
      {{d.parameters.damage.w1_axis == DamageAxis::tensile ? "w1 (horizontal, tensile axis)"
                                                           : "w1 (loading axis)",
        c.strain, c.damage_1, false},
       {"w2 = w3", c.strain, c.damage_2, false}}};
  io::write_line_plot(damage, stem + "_damage");
  if (!c.cycle.empty()) {
    io::LinePlot perm{who + ": permanent strain",
                      "cycle",
                      "permanent axial strain",
                      true,
                      false,
                      {{"model", c.cycle, c.permanent_strain, false}}};
    io::write_line_plot(perm, stem + "_permanent_strain");
  }
}

nlohmann::json curve_json(const RutDeck& d, const io::DeckTable& deck, const TestCurve& c) {
  nlohmann::json j{{"mixdem_version", version_string},
                   {"deck_file", deck.source().file},
                   {"input_deck", deck.source().text},
                   {"material", d.name},
                   {"test", test_kind_name(d.test.kind)},
                   {"temperature_c", d.temperature_c},
                   {"fabric_delta", d.parameters.anisotropy.delta}, // as given or from the snapshot
                   {"w1_axis", damage_axis_name(d.parameters.damage.w1_axis)},
                   {"stop_reason", c.stop_reason},
                   {"peak_stress_kpa", c.peak_stress_pa / 1e3},
                   {"strain_at_peak", c.strain_at_peak},
                   {"damage_onset_strain", c.damage_onset_strain < 0
                                               ? nlohmann::json(nullptr)
                                               : nlohmann::json(c.damage_onset_strain)},
                   {"steps", c.steps},
                   {"time_s", c.time_s},
                   {"strain", c.strain},
                   {"stress_kpa", in_kpa(c.stress_pa)},
                   {"damage_1", c.damage_1},
                   {"damage_2", c.damage_2},
                   {"viscoplastic_strain", c.viscoplastic_strain}};
  if (!c.cycle.empty()) {
    j["cycle"] = c.cycle;
    j["permanent_strain"] = c.permanent_strain;
  }
  return j;
}

std::string curve_text(const RutDeck& d, const io::DeckTable& deck, const TestCurve& c) {
  const std::size_t last = c.strain.size() - 1;
  std::string s = fmt::format("MixDEM {} rut: {} test, {}{}\n  deck {}, {:g} C\n", version_string,
                              test_kind_name(d.test.kind), d.name.empty() ? "" : "mixture ", d.name,
                              deck.source().file, d.temperature_c);
  s += fmt::format("  peak {} stress {:.1f} kPa at strain {:.5g}\n",
                   is_idt(d) ? "horizontal" : "deviator", c.peak_stress_pa / 1e3, c.strain_at_peak);
  s += fmt::format("  w1 on the {} axis\n", damage_axis_name(d.parameters.damage.w1_axis));
  s += c.damage_onset_strain < 0
           ? std::string("  no damage (w1 stays below 0.001)\n")
           : fmt::format("  damage onset (w1 > 0.001) at strain {:.5g}\n", c.damage_onset_strain);
  s += fmt::format("  at the end: strain {:.5g}, stress {:.1f} kPa, w1 {:.4f}, w2 {:.4f}, "
                   "viscoplastic strain {:.4g}\n",
                   c.strain[last], c.stress_pa[last] / 1e3, c.damage_1[last], c.damage_2[last],
                   c.viscoplastic_strain[last]);
  if (!c.permanent_strain.empty())
    s += fmt::format("  permanent axial strain after {:g} cycles: {:.5g}\n", c.cycle.back(),
                     c.permanent_strain.back());
  s += fmt::format("  stopped: {} ({} increments)\n", c.stop_reason, c.steps);
  return s;
}

int run_rut(const RutOptions& o, const CliContext& ctx) {
  const io::DeckTable deck = io::load_deck(o.deck);
  const RutDeck d = read_rut_deck(deck);
  const std::filesystem::path folder = std::filesystem::path(o.output).parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder))
    throw InputError("--output", fmt::format("'{}' is not a folder, so the output stem '{}' "
                                             "cannot be written",
                                             folder.string(), o.output));
  const TestCurve c = run_lab_test(Model(d.parameters), d.test);
  if (!o.output.empty()) {
    write_plots(d, c, o.output);
    io::write_file_atomically(o.output + ".csv", curve_csv(d, deck, c));
  }
  print_all(ctx.json ? json_text(curve_json(d, deck, c)) : curve_text(d, deck, c));
  return 0;
}

IdtRecord read_idt_csv(const std::string& path) {
  const CsvColumns t = CsvColumns::load(path);
  IdtRecord r;
  r.time_s = t.required_quantity("time", Dimension::Time, {"s", "ms", "min"});
  if (t.has("load_n")) {
    r.load_n = t.numbers("load_n");
  } else if (t.has("load_kn")) {
    for (double v : t.numbers("load_kn"))
      r.load_n.push_back(v * 1e3);
  } else {
    throw InputError(path, "no load column (load_n or load_kn)");
  }
  r.u_m = t.required_quantity("u", Dimension::Length, {"m", "mm", "um"});
  r.v_m = t.required_quantity("v", Dimension::Length, {"m", "mm", "um"});
  return r;
}

// A file name for a TOML comment: a line break in it would end the comment.
std::string comment_text(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

int run_fit(const FitOptions& o, const CliContext& ctx) {
  const io::DeckTable start_deck = io::load_deck(o.start);
  const RutDeck start = read_rut_deck(start_deck);
  const double diameter = math::units::parse_quantity(o.diameter, Dimension::Length, "--diameter");
  const double thickness =
      math::units::parse_quantity(o.thickness, Dimension::Length, "--thickness");
  const IdtReduced data = reduce_idt(read_idt_csv(o.data), diameter, thickness);
  const IdtFit fit = fit_idt(data, start.parameters);
  const std::string toml = fmt::format(
      "# Fitted by mixdem {} rut fit from {} (start {}): elastic RMSE {:.4g} kPa on {} rows,\n"
      "# whole-curve RMSE {:.4g} kPa on {} rows.\n[material]\nname = {}\n\n{}\n"
      "[specimen]\ndiameter = \"{:.17g} m\"\nthickness = \"{:.17g} m\"\n\n"
      "[test]\nkind = \"idt\"\nrate = \"{:.17g} m/s\"\ntemperature = \"{:.17g} C\"\n"
      "duration = \"{:.17g} s\"\n",
      version_string, comment_text(o.data), comment_text(o.start), fit.elastic.rmse_pa / 1e3,
      fit.elastic.points, fit.viscoplastic.rmse_pa / 1e3, fit.viscoplastic.points,
      io::toml_string(start.name.empty() ? "fitted" : start.name + " (fitted)"),
      model_sections_toml(fit.parameters), diameter, thickness,
      start.ram_rate_m_per_s > 0 ? start.ram_rate_m_per_s : 50e-3 / 60, start.temperature_c,
      data.time_s.back());
  if (!o.output.empty()) io::write_file_atomically(o.output, toml);
  if (ctx.json) {
    const ModelParameters& p = fit.parameters;
    nlohmann::json j{
        {"mixdem_version", version_string},
        {"data_file", o.data},
        {"start_deck", o.start},
        {"output", o.output.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.output)},
        {"poisson", p.elastic.poisson},
        {"modulus_number", p.elastic.modulus_number},
        {"lambda", p.elastic.lambda},
        {"eta", p.viscoplastic.eta},
        {"m", p.viscoplastic.m},
        {"d12", p.damage.d12},
        {"d13", p.damage.d13},
        {"elastic_rmse_kpa", fit.elastic.rmse_pa / 1e3},
        {"elastic_points", fit.elastic.points},
        {"rmse_kpa", fit.viscoplastic.rmse_pa / 1e3},
        {"points", fit.viscoplastic.points},
        {"converged", fit.elastic.converged && fit.viscoplastic.converged}};
    print_all(json_text(j));
  } else {
    print_all(o.output.empty() ? toml
                               : fmt::format("Fitted deck written to {}\n{}", o.output, toml));
  }
  return 0;
}

} // namespace

Command register_rut(Subcommand app) {
  Subcommand sub = app.add_subcommand(
      "rut", "The chapter-10 nonlinear elasto-visco-plastic model with fabric and directional\n"
             "damage on a simulated test: idt (the centre of a disc, seed 10.6.1), uniaxial,\n"
             "triaxial, creep or repeated (permanent strain for rutting).");
  sub.footer("Deck sections: [material] name; [elastic] poisson, modulus_number, lambda;\n"
             "[surface] cohesion, friction_angle_rad; [anisotropy] delta | angles_deg | snapshot\n"
             "(+ axis, section), xi, mu, zeta, in_loading_surface; [viscoplastic] eta, m, x, l,\n"
             "alpha; [damage] d11..d23, w1_axis (loading | tensile);\n"
             "[specimen] diameter, thickness (idt) | height; [test] kind, rate ('50 mm/min'),\n"
             "temperature, duration, increments, stop_fraction, confining, deviator, pulse,\n"
             "period, cycles, steps_per_cycle. See inputs/rutting/README.md.\n"
             "Examples:\n"
             "  mixdem rut inputs/rutting/g1.toml -o g1      (g1.csv, g1_stress_strain.svg/png, "
             "g1_damage.svg/png)\n"
             "  mixdem rut fit idt.csv --start inputs/rutting/g1.toml -o fitted.toml");
  auto o = std::make_shared<RutOptions>();
  sub.add_option("deck", o->deck, "rut deck (TOML)");
  sub.add_option("-o,--output", o->output, "write <stem>.csv and the plots <stem>_*.svg/png");

  Subcommand fit = sub.add_subcommand(
      "fit",
      "Fit the model to a monotonic IDT (seed 10.6.2): Wen-Kim reduction (10.52)-(10.53)\n"
      "of a CSV with time_s, load_n | load_kn, u_m | u_mm, v_m | v_mm (U horizontal, +\n"
      "extension; V vertical, - shortening; 100 mm discs, 50.8 mm gauges), then M, lambda on\n"
      "the low-stress segment and eta, m, d12, d13 on the whole curve.");
  auto f = std::make_shared<FitOptions>();
  fit.add_option("data", f->data, "IDT record (CSV)").required();
  fit.add_option("--start", f->start, "deck with the fixed parameters and first guesses")
      .required();
  fit.add_option("-o,--output", f->output, "write the fitted deck here (TOML)");
  fit.add_option("--diameter", f->diameter, "specimen diameter (default '100 mm')");
  fit.add_option("--thickness", f->thickness, "specimen thickness (default '38.4 mm')");
  return {sub, [o, f, fit](const CliContext& ctx) {
            if (fit.parsed()) return run_fit(*f, ctx);
            if (o->deck.empty())
              throw InputError("rut", "give a deck (mixdem rut deck.toml) or use `rut fit`");
            return run_rut(*o, ctx);
          }};
}

} // namespace mixdem::cli
