#include "host/sweep/case_record.hpp"

#include "math/error.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

namespace mixdem::sweep {

namespace fs = std::filesystem;

const char* to_string(CaseStatus s) {
  switch (s) {
  case CaseStatus::ok:
    return "ok";
  case CaseStatus::failed:
    return "failed";
  case CaseStatus::invalid:
    return "invalid";
  }
  return "?";
}

namespace {
CaseStatus status_from(const std::string& s) {
  for (CaseStatus c : {CaseStatus::ok, CaseStatus::failed, CaseStatus::invalid})
    if (s == to_string(c)) return c;
  throw InputError("status", "unknown case status \"" + s + "\"");
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The last non-empty line of a child's stderr (mixdem prints its error as one line).
std::string last_line(const std::string& text) {
  std::istringstream s(text);
  std::string line, last;
  while (std::getline(s, line))
    if (!line.empty() && line.find_first_not_of(" \r\t") != std::string::npos) last = line;
  return last;
}
} // namespace

nlohmann::json to_json(const CaseRecord& r) {
  nlohmann::json axes = nlohmann::json::array(), metrics = nlohmann::json::array();
  for (const AxisValue& v : r.axes)
    axes.push_back(v.text ? nlohmann::json(*v.text) : nlohmann::json(v.number));
  for (const auto& m : r.metrics)
    metrics.push_back(m ? nlohmann::json(*m) : nlohmann::json());
  return {{"case", r.index},
          {"status", to_string(r.status)},
          {"exit_status", r.exit_status},
          {"message", r.message},
          {"run_time_s", r.run_time_s},
          {"axes", axes},
          {"metrics", metrics},
          {"deck", r.deck_text}};
}

CaseRecord record_from_json(const nlohmann::json& j) {
  try {
    CaseRecord r;
    r.index = j.at("case").get<std::size_t>();
    r.status = status_from(j.at("status").get<std::string>());
    r.exit_status = j.at("exit_status").get<int>();
    r.message = j.at("message").get<std::string>();
    r.run_time_s = j.at("run_time_s").get<double>();
    for (const auto& v : j.at("axes"))
      r.axes.push_back(v.is_string() ? AxisValue{0.0, v.get<std::string>()}
                                     : AxisValue{v.get<double>(), std::nullopt});
    for (const auto& m : j.at("metrics"))
      r.metrics.push_back(m.is_null() ? std::nullopt : std::optional<double>(m.get<double>()));
    r.deck_text = j.at("deck").get<std::string>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(case_record_name(), std::string("malformed case record: ") + e.what());
  }
}

CaseRecord finish_case(const SweepDeck& deck, std::size_t index, const std::string& deck_text,
                       const std::vector<AxisValue>& axes, const fs::path& directory,
                       const CaseExit& exit) {
  CaseRecord r;
  r.index = index;
  r.axes = axes;
  r.deck_text = deck_text;
  r.exit_status = exit.exit_status;
  r.run_time_s = exit.seconds;
  r.status = CaseStatus::failed;
  if (exit.exit_status != 0) {
    r.message = exit.signalled ? fmt::format("killed by signal {}", exit.exit_status - 128)
                               : last_line(read_text(directory / case_stderr_name()));
    if (r.message.empty()) r.message = fmt::format("exit status {}", exit.exit_status);
    return r;
  }
  // One command's output as it is; several as {"<command>": its output, ...}.
  nlohmann::json out;
  for (std::size_t i = 0; i < deck.commands.size(); ++i) {
    const std::string name = case_stdout_name(deck.commands, i);
    try {
      nlohmann::json j = nlohmann::json::parse(read_text(directory / name));
      if (deck.commands.size() == 1)
        out = std::move(j);
      else
        out[deck.commands[i]] = std::move(j);
    } catch (const nlohmann::json::exception& e) {
      r.message = fmt::format("{} is not JSON: {}", name, e.what());
      return r;
    }
  }
  for (const Metric& m : deck.metrics) {
    const nlohmann::json::json_pointer p(m.pointer);
    if (!out.contains(p) || !(out[p].is_number() || out[p].is_boolean())) {
      r.message = fmt::format("metric {}: the output has no number at {}", m.name, m.pointer);
      r.metrics.clear();
      return r;
    }
    r.metrics.push_back(out[p].is_boolean() ? (out[p].get<bool>() ? 1.0 : 0.0)
                                            : out[p].get<double>());
  }
  r.status = CaseStatus::ok;
  return r;
}

fs::path case_directory(const fs::path& output, std::size_t index, std::size_t count) {
  const std::size_t width = std::max<std::size_t>(4, fmt::format("{}", count - 1).size());
  return output / "cases" / fmt::format("case-{:0{}}", index, width);
}

std::optional<CaseRecord> completed_record(const fs::path& directory,
                                           const std::string& deck_text) {
  const fs::path p = directory / case_record_name();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return std::nullopt;
  try {
    CaseRecord r = record_from_json(nlohmann::json::parse(read_text(p)));
    if (r.deck_text != deck_text) return std::nullopt;
    return r;
  } catch (const std::exception&) {
    return std::nullopt; // unreadable: run the case again
  }
}

} // namespace mixdem::sweep
