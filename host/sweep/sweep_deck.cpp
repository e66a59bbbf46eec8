#include "host/sweep/sweep_deck.hpp"

#include "host/io/deck.hpp"
#include "math/error.hpp"
#include "math/units.hpp"
#include "mixdesign/gradation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace mixdem::sweep {

namespace {
using math::units::Dimension;
namespace fs = std::filesystem;

// Columns when the deck names none: the figures of merit each command's --json puts at the top.
std::vector<Metric> default_metrics(const std::string& command) {
  if (command == "design" || command == "optimize")
    return {{"vma_percent", "/vma_percent"},
            {"pb_percent", "/pb_percent"},
            {"vfa_percent", "/vfa_percent"}};
  if (command == "pack")
    return {{"porosity", "/mean_porosity"},
            {"bulk_porosity", "/bulk_porosity"},
            {"coordination_number", "/coordination_number"}};
  return {};
}

std::vector<Metric> read_metrics(const io::DeckTable& sweep,
                                 const std::vector<std::string>& commands) {
  const auto t = sweep.optional_table("metrics");
  if (!t) {
    std::vector<Metric> m =
        commands.size() == 1 ? default_metrics(commands[0]) : std::vector<Metric>{};
    if (m.empty())
      throw sweep.error("metrics",
                        fmt::format("give [sweep.metrics] (column = \"/json/pointer\") for command "
                                    "{}",
                                    fmt::join(commands, " + ")));
    return m;
  }
  std::vector<Metric> m;
  for (const std::string& name : t->keys()) {
    const std::string pointer = t->string(name);
    if (pointer.empty() || pointer.front() != '/')
      throw t->error(name, "a JSON pointer starts with '/', got \"" + pointer + "\"");
    const std::string head = pointer.substr(1, pointer.find('/', 1) - 1);
    if (commands.size() > 1 && std::find(commands.begin(), commands.end(), head) == commands.end())
      throw t->error(name, fmt::format("with several commands a pointer starts with the command "
                                       "whose output it reads (/{}/...), got \"{}\"",
                                       commands[0], pointer));
    m.push_back({name, pointer});
  }
  if (m.empty()) throw sweep.error("metrics", "is empty: name at least one column");
  return m;
}

// The table (DeckTable) holding the last segment of `path`, walking tables and arrays of tables.
io::DeckTable parent_table(const io::DeckTable& root, const KeyPath& path,
                           const std::string& field) {
  io::DeckTable t = root;
  for (std::size_t i = 0; i + 1 < path.segments.size(); ++i) {
    const KeySegment& s = path.segments[i];
    if (!s.index) {
      t = t.table(s.key);
      continue;
    }
    const std::vector<io::DeckTable> list = t.tables(s.key);
    if (*s.index >= list.size())
      throw InputError(field,
                       fmt::format("key \"{}\": {} has no entry [{}]", path.text, s.key, *s.index));
    t = list[*s.index];
  }
  return t;
}

constexpr std::int64_t kMaxAxisLevels = 1000000;

AxisRange read_range(const io::DeckTable& axis, const char* key, bool need_count) {
  const io::DeckTable r = axis.table(key);
  AxisRange range;
  range.from = r.number("from");
  range.to = r.number("to");
  const std::string scale = r.string_or("scale", "linear");
  if (scale != "linear" && scale != "log")
    throw r.error("scale", "is \"linear\" or \"log\", got \"" + scale + "\"");
  range.log = scale == "log";
  if (range.log && !(range.from > 0 && range.to > 0))
    throw r.error("from", fmt::format("a log range needs from and to > 0, got {} and {}",
                                      range.from, range.to));
  if (need_count) {
    const std::int64_t count = r.integer("count");
    if (count < 1)
      throw r.error("count", fmt::format("a range with {} values has none to run", count));
    if (count > kMaxAxisLevels) // the levels are held in memory
      throw r.error("count", fmt::format("{} values; at most {} an axis", count, kMaxAxisLevels));
    range.count = static_cast<std::size_t>(count);
  } else if (r.has("count")) {
    throw r.error("count", "not used by a Latin hypercube (its samples set the number of cases)");
  }
  return range;
}

std::vector<AxisValue> range_levels(const AxisRange& r) {
  std::vector<AxisValue> v;
  for (std::size_t i = 0; i < r.count; ++i)
    v.push_back({r.count == 1 ? r.from
                              : (i + 1 == r.count ? r.to
                                                  : r.at(static_cast<double>(i) /
                                                         static_cast<double>(r.count - 1))),
                 std::nullopt});
  return v;
}

// values = [...], choices = [...] or range = {...} (gradation axes: values, offsets, range or
// offset_range): exactly one.
void read_levels(const io::DeckTable& a, Axis& axis, bool latin, bool strings_allowed) {
  const int given = a.has("values") + a.has("choices") + a.has("range") + a.has("offsets") +
                    a.has("offset_range");
  if (given != 1)
    throw a.error("values", "give exactly one of values, " +
                                std::string(strings_allowed ? "choices, range"
                                                            : "offsets, range, offset_range") +
                                " (axis " + axis.name + ")");
  if (a.has("range") || a.has("offset_range")) {
    if (strings_allowed && a.has("offset_range"))
      throw a.error("offset_range", "only a gradation axis takes offsets");
    axis.range = read_range(a, a.has("range") ? "range" : "offset_range", !latin);
    if (!latin) axis.levels = range_levels(*axis.range);
    return;
  }
  const char* key = a.has("values") ? "values" : a.has("offsets") ? "offsets" : "choices";
  if (a.has("choices")) {
    if (!strings_allowed) throw a.error("choices", "a gradation axis takes values or offsets");
    for (const std::string& s : a.strings("choices"))
      axis.levels.push_back({0.0, s});
  } else {
    if (a.has("offsets") && strings_allowed)
      throw a.error("offsets", "only a gradation axis takes offsets");
    for (double v : a.numbers(key))
      axis.levels.push_back({v, std::nullopt});
  }
  if (axis.levels.empty()) throw a.error(key, "is empty: the axis has no values to run");
}

void check_key_axis(const io::DeckTable& a, Axis& axis, const toml::table& base,
                    const std::string& base_name, const std::string& unit) {
  const toml::node* n = find_key(base, axis.key);
  if (!n)
    throw a.error("key", "the base deck " + base_name + " has no key \"" + axis.key.text + "\"");
  const bool text_axis = !axis.levels.empty() && axis.levels.front().text;
  if (text_axis || !unit.empty()) {
    if (!n->is_string())
      throw a.error(text_axis ? "choices" : "unit",
                    "base key \"" + axis.key.text + "\" is not a string; give numbers as values");
    return;
  }
  if (!n->is_number())
    throw a.error("key", "base key \"" + axis.key.text +
                             "\" is not a number; use choices = [...] for strings, or values with "
                             "unit = \"...\" for quantities");
  axis.integer = n->is_integer();
  if (axis.integer)
    for (const AxisValue& v : axis.levels)
      if (v.number != std::round(v.number))
        throw a.error("values", fmt::format("base key \"{}\" is an integer; {} is not",
                                            axis.key.text, v.number));
}

void read_gradation_axis(const io::DeckTable& a, Axis& axis, const io::DeckTable& base_deck) {
  const std::string field = a.full_path("gradation");
  axis.key = parse_key_path(a.string("gradation"), field);
  const toml::node* n = find_key(base_deck.source().root, axis.key);
  if (!n || !n->is_array())
    throw a.error("gradation", "the base deck " + base_deck.source().file +
                                   " has no passing array \"" + axis.key.text + "\"");
  GradationMove g;
  std::string sieves = a.string_or("sieves", "");
  if (sieves.empty()) {
    const KeyPath sibling =
        parse_key_path(axis.key.text.substr(0, axis.key.text.rfind('.') + 1) + "sieves", field);
    sieves = find_key(base_deck.source().root, sibling) ? sibling.text : "aggregate.sieves";
  }
  const KeyPath sieve_path = parse_key_path(sieves, a.full_path("sieves"));
  const io::DeckTable holder = parent_table(base_deck, sieve_path, a.full_path("sieves"));
  for (double m : holder.quantities(sieve_path.segments.back().key, Dimension::Length))
    g.openings_mm.push_back(math::units::m_to_mm(m));
  if (g.openings_mm.size() != n->as_array()->size())
    throw a.error("gradation",
                  fmt::format("\"{}\" has {} values for the {} sieves of \"{}\"", axis.key.text,
                              n->as_array()->size(), g.openings_mm.size(), sieves));
  g.opening_mm = math::units::m_to_mm(a.quantity("sieve", Dimension::Length));
  const auto it = std::find_if(g.openings_mm.begin(), g.openings_mm.end(),
                               [&](double d) { return std::fabs(d - g.opening_mm) < 1e-9; });
  if (it == g.openings_mm.end())
    throw a.error("sieve", fmt::format("{} mm is not among the sieves of \"{}\"",
                                       mix::format_opening(g.opening_mm), sieves));
  g.sieve = static_cast<std::size_t>(it - g.openings_mm.begin());
  g.opening_mm = *it;
  g.offsets = a.has("offsets") || a.has("offset_range");
  g.min = a.optional_number("min");
  g.max = a.optional_number("max");
  if (axis.name.empty()) axis.name = "passing_" + mix::format_opening(g.opening_mm);
  axis.gradation = g;
}

Axis read_axis(const io::DeckTable& a, const io::DeckTable& base_deck, bool latin) {
  Axis axis;
  axis.name = a.string_or("name", "");
  if (a.has("gradation") == a.has("key"))
    throw a.error("key", "an axis names either key (a deck key) or gradation (a passing array)");
  if (a.has("gradation")) {
    read_gradation_axis(a, axis, base_deck);
    read_levels(a, axis, latin, false);
    return axis;
  }
  axis.key = parse_key_path(a.string("key"), a.full_path("key"));
  if (axis.name.empty()) axis.name = axis.key.text;
  read_levels(a, axis, latin, true);
  const std::string unit = a.string_or("unit", "");
  check_key_axis(a, axis, base_deck.source().root, base_deck.source().file, unit);
  if (!unit.empty())
    for (AxisValue& v : axis.levels)
      v.text = fmt::format("{} {}", v.number, unit);
  return axis;
}

SweepDeck read(const io::DeckTable& root, const std::vector<std::string>& deck_commands) {
  SweepDeck d;
  d.file = root.source().file;
  d.text = root.source().text;
  d.title = root.string_or("title", "");
  const io::DeckTable s = root.table("sweep");
  const toml::node* command = root.source().root.at_path("sweep.command").node();
  d.commands = command && command->is_array() ? s.strings("command")
                                              : std::vector<std::string>{s.string("command")};
  if (d.commands.empty()) throw s.error("command", "names no command");
  for (const std::string& c : d.commands) {
    if (std::find(deck_commands.begin(), deck_commands.end(), c) == deck_commands.end())
      throw s.error("command", fmt::format("'{}' is not a deck command of this mixdem (one of: {})",
                                           c, fmt::join(deck_commands, ", ")));
    if (std::count(d.commands.begin(), d.commands.end(), c) > 1)
      throw s.error("command", fmt::format("names '{}' twice", c));
  }
  d.base_file = s.string("base");
  if (d.base_file.is_relative()) d.base_file = fs::path(d.file).parent_path() / d.base_file;
  d.base_file = d.base_file.lexically_normal();
  const io::DeckTable base = io::load_deck(d.base_file.string());
  d.base = base.source().root;

  const std::string plan = s.string_or("plan", "factorial");
  if (plan != "factorial" && plan != "latin-hypercube" && plan != "one-at-a-time")
    throw s.error("plan", "is \"factorial\", \"latin-hypercube\" or \"one-at-a-time\", got \"" +
                              plan + "\"");
  d.plan = plan == "factorial"         ? Plan::factorial
           : plan == "latin-hypercube" ? Plan::latin_hypercube
                                       : Plan::one_at_a_time;
  const bool latin = d.plan == Plan::latin_hypercube;
  if (latin) {
    const std::int64_t n = s.integer("samples");
    if (n < 1) throw s.error("samples", fmt::format("a Latin hypercube of {} samples is empty", n));
    d.samples = static_cast<std::size_t>(n);
    const std::int64_t seed = s.integer_or("seed", 1);
    if (seed < 0) throw s.error("seed", fmt::format("must be >= 0, got {}", seed));
    d.seed = static_cast<std::uint64_t>(seed);
  } else {
    for (const char* k : {"samples", "seed"})
      if (s.has(k)) throw s.error(k, "only a Latin hypercube plan takes it");
  }
  const std::string engine = s.string_or("engine", "cases");
  if (engine != "cases" && engine != "vectorised")
    throw s.error("engine", "is \"cases\" or \"vectorised\", got \"" + engine + "\"");
  d.engine = engine == "cases" ? Engine::cases : Engine::vectorised;
  if (d.engine == Engine::vectorised && d.commands != std::vector<std::string>{"design"})
    throw s.error("engine", "the vectorised engine runs design decks only (command = \"design\")");
  if (d.engine == Engine::vectorised && d.plan == Plan::one_at_a_time)
    throw s.error("plan", "the vectorised engine runs factorial and Latin hypercube plans");
  if (auto v = root.optional_table("vectorised")) {
    if (d.engine != Engine::vectorised)
      throw root.error("vectorised", "only read with sweep.engine = \"vectorised\"");
    d.vectorised.temperature_k =
        v->quantity_or("temperature", Dimension::Temperature, d.vectorised.temperature_k);
    d.vectorised.frequency_hz =
        v->quantity_or("frequency", Dimension::Frequency, d.vectorised.frequency_hz);
    if (!(d.vectorised.frequency_hz > 0))
      throw v->error("frequency", fmt::format("must be > 0, got {} Hz", d.vectorised.frequency_hz));
    const std::int64_t limit = v->integer_or("table_limit", 100000);
    if (limit < 0) throw v->error("table_limit", fmt::format("must be >= 0, got {}", limit));
    d.vectorised.table_limit = static_cast<std::size_t>(limit);
  }
  if (d.engine == Engine::cases) d.metrics = read_metrics(s, d.commands);
  d.plots = s.boolean_or("plots", true);

  for (const io::DeckTable& a : root.tables("axis"))
    d.axes.push_back(read_axis(a, base, latin));
  if (d.axes.empty()) throw root.error("axis", "no [[axis]] given: a sweep needs at least one");
  for (std::size_t i = 0; i < d.axes.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (d.axes[i].name == d.axes[j].name)
        throw root.error("axis", "two axes share the column name \"" + d.axes[i].name +
                                     "\" (give one a name = \"...\")");
  // Bounded before any case is made: each case of the cases engine is a process and a folder,
  // a Latin hypercube is held in memory whole, the vectorised factorial streams its cases.
  double total = latin ? static_cast<double>(d.samples) : 1.0;
  for (const Axis& a : d.axes)
    if (d.plan == Plan::factorial)
      total *= static_cast<double>(a.levels.size());
    else if (d.plan == Plan::one_at_a_time)
      total += static_cast<double>(a.levels.size()) - 1.0;
  const double limit = d.engine == Engine::cases ? 1e6 : latin ? 1e7 : 1e12;
  if (total > limit) {
    const std::string what = fmt::format("{:.4g} cases; at most {:g} with {} and the {} engine",
                                         total, limit, plan, engine);
    throw latin ? s.error("samples", what) : root.error("axis", what);
  }
  root.finish();
  return d;
}
} // namespace

SweepDeck load_sweep_deck(const std::string& path, const std::vector<std::string>& deck_commands) {
  return read(io::load_deck(path), deck_commands);
}

SweepDeck parse_sweep_deck(const std::string& text, const std::string& name,
                           const std::vector<std::string>& deck_commands) {
  return read(io::parse_deck(text, name), deck_commands);
}

std::vector<std::vector<AxisValue>> plan_cases(const SweepDeck& deck) {
  if (deck.plan == Plan::latin_hypercube)
    return latin_hypercube_cases(deck.axes, deck.samples, deck.seed);
  if (deck.plan == Plan::one_at_a_time) return one_at_a_time_cases(deck.axes);
  return factorial_cases(deck.axes);
}

} // namespace mixdem::sweep
