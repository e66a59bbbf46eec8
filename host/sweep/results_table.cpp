#include "host/sweep/results_table.hpp"

#include "host/io/atomic_file.hpp"
#include "host/io/hdf5_file.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

namespace mixdem::sweep {

namespace {
// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
} // namespace

std::string results_csv(const SweepDeck& deck, const std::vector<CaseRecord>& records) {
  std::vector<std::string> header{"case"};
  for (const Axis& a : deck.axes)
    header.push_back(csv_field(a.name));
  for (const Metric& m : deck.metrics)
    header.push_back(csv_field(m.name));
  for (const char* h : {"run_time_s", "status", "exit_status", "message"})
    header.emplace_back(h);
  std::string out = fmt::format("{}\n", fmt::join(header, ","));
  for (const CaseRecord& r : records) {
    std::vector<std::string> row{fmt::format("{}", r.index)};
    for (const AxisValue& v : r.axes)
      row.push_back(csv_field(to_string(v)));
    for (std::size_t k = 0; k < deck.metrics.size(); ++k)
      row.push_back(k < r.metrics.size() && r.metrics[k] ? fmt::format("{}", *r.metrics[k]) : "");
    row.push_back(fmt::format("{:.3f}", r.run_time_s));
    row.emplace_back(to_string(r.status));
    row.push_back(fmt::format("{}", r.exit_status));
    row.push_back(csv_field(r.message));
    out += fmt::format("{}\n", fmt::join(row, ","));
  }
  return out;
}

void write_results(const SweepDeck& deck, const std::vector<CaseRecord>& records,
                   const std::filesystem::path& output) {
  const std::size_t n = records.size();
  io::H5Writer h5((output / "results.h5").string());
  h5.provenance(deck.text);
  h5.attribute("/", "command", fmt::format("{}", fmt::join(deck.commands, " ")));
  h5.attribute("/", "base_deck", deck.base_file.string());
  std::vector<std::int64_t> index(n), exit_status(n), status(n);
  std::vector<double> run_time(n);
  nlohmann::json messages = nlohmann::json::array();
  for (std::size_t i = 0; i < n; ++i) {
    index[i] = static_cast<std::int64_t>(records[i].index);
    exit_status[i] = records[i].exit_status;
    status[i] = static_cast<std::int64_t>(records[i].status);
    run_time[i] = records[i].run_time_s;
    messages.push_back(records[i].message);
  }
  h5.write("case", index, {n});
  for (std::size_t k = 0; k < deck.axes.size(); ++k) {
    const std::string name = "axes/" + deck.axes[k].name;
    std::vector<double> v(n);
    nlohmann::json text = nlohmann::json::array();
    for (std::size_t i = 0; i < n; ++i) {
      v[i] = records[i].axes[k].number;
      if (records[i].axes[k].text) text.push_back(*records[i].axes[k].text);
    }
    h5.write(name, v, {n});
    h5.attribute(name, "key", deck.axes[k].key.text);
    if (!text.empty()) h5.attribute(name, "values", text.dump()); // choices: the strings, by row
  }
  for (std::size_t k = 0; k < deck.metrics.size(); ++k) {
    std::vector<double> v(n, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < n; ++i)
      if (k < records[i].metrics.size() && records[i].metrics[k]) v[i] = *records[i].metrics[k];
    const std::string name = "metrics/" + deck.metrics[k].name;
    h5.write(name, v, {n});
    h5.attribute(name, "json_pointer", deck.metrics[k].pointer);
  }
  h5.write("run_time_s", run_time, {n});
  h5.write("exit_status", exit_status, {n});
  h5.write("status", status, {n});
  h5.attribute("status", "codes", "0 ok, 1 failed, 2 invalid");
  h5.attribute("/", "messages", messages.dump());
  io::write_file_atomically((output / "results.csv").string(), results_csv(deck, records));
  h5.commit();
}

} // namespace mixdem::sweep
