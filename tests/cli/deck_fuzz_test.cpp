// The CLI's deck and table readers under seeded random mutation of the shipped inputs
// (tests/support/reader_fuzz.hpp): the appendix-C design deck, the clump population deck, the
// rut and contact decks and every CSV table a calculator reads, each mutated text read or
// refused with an InputError.
#include "host/cli/csv_columns.hpp"
#include "host/cli/design_deck.hpp"
#include "host/cli/rut_deck.hpp"
#include "host/constitutive/integrator.hpp"
#include "host/contact/contact_bench.hpp"
#include "host/io/deck.hpp"
#include "host/shape/population.hpp"
#include "mixdesign/text_file.hpp"

#include "tests/support/reader_fuzz.hpp"

#include <gtest/gtest.h>

namespace {

std::string input(const std::string& relative) {
  return mixdem::mix::read_text_file(std::string(MIXDEM_SOURCE_DIR) + "/inputs/" + relative);
}

} // namespace

TEST(ReaderFuzz, DesignAndPopulationDecks) {
  mixdem::test::fuzz_reader({input("design/appendix_c.toml")}, 1500, 11, [](const std::string& t) {
    mixdem::cli::parse_design_deck(t, "d.toml");
  });
  mixdem::test::fuzz_reader(
      {input("clumps/population_example.toml")}, 1500, 12, [](const std::string& t) {
        const mixdem::io::DeckTable deck = mixdem::io::parse_deck(t, "p.toml");
        mixdem::shape::read_population_spec(deck.table("population"));
      });
}

TEST(ReaderFuzz, RutAndContactDecks) {
  // The rut deck's model is built too: Model checks what the reader alone cannot (E at zero
  // stress).
  mixdem::test::fuzz_reader({input("rutting/g1.toml"), input("rutting/g2.toml")}, 800, 14,
                            [](const std::string& t) {
                              const mixdem::cli::RutDeck d =
                                  mixdem::cli::read_rut_deck(mixdem::io::parse_deck(t, "r.toml"));
                              const mixdem::constitutive::Model m(d.parameters);
                            });
  mixdem::test::fuzz_reader(
      {input("contact/burgers_sine.toml"), input("contact/parallel_bond_tension.toml")}, 800, 15,
      [](const std::string& t) {
        mixdem::contact::read_bench_deck(mixdem::io::parse_deck(t, "c.toml"));
      });
}

TEST(ReaderFuzz, CsvTables) {
  mixdem::test::fuzz_reader(
      {input("hirsch/synthetic_measured.csv"), input("mastercurve/synthetic_dsr_pg64_28.csv"),
       input("mastercurve/table_9_3_estar.csv"), input("compaction/synthetic_sgc_heights.csv")},
      800, 13, [](const std::string& t) {
        const auto c = mixdem::cli::CsvColumns::parse(t, "t.csv");
        for (const char* column : {"vma_percent", "frequency_hz", "gyration", "height_mm"})
          if (c.has(column)) c.numbers(column);
        c.quantity("gstar", mixdem::math::units::Dimension::Pressure,
                   mixdem::cli::pressure_units());
        c.quantity("temperature", mixdem::math::units::Dimension::Temperature,
                   mixdem::cli::temperature_units());
      });
}
