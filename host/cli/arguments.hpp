#pragma once
// The narrow face of CLI11 that subcommand files use. CLI11 2.1 is header-only and every file that
// includes it compiles ~10 s of its code (20 s under the sanitizers); behind these two handles only
// arguments.cpp and run_cli.cpp include it, which took a third off the test suite's build.
#include <functional>
#include <string>

namespace CLI {
class App;
class Option;
} // namespace CLI

namespace mixdem::cli {

// One declared option or flag; the calls chain like CLI11's.
class Option {
public:
  explicit Option(CLI::Option* option) : m_option(option) {}
  Option& required();
  Option& expected(int count); // exactly this many values
  Option& delimiter(char c);   // also split each value at c
  Option& excludes(const Option& other);
  bool given() const; // present on the command line
  CLI::Option* get() const { return m_option; }

private:
  CLI::Option* m_option;
};

// A (sub)command being declared: options bind to variables that hold the parsed values.
class Subcommand {
public:
  explicit Subcommand(CLI::App* app) : m_app(app) {}
  Subcommand add_subcommand(const std::string& name, const std::string& description);
  Subcommand& footer(const std::string& text);
  Subcommand& require_subcommand(int count);
  // Instantiated in arguments.cpp for the value types the subcommands use.
  template <class T> Option add_option(const std::string& name, T& target, const std::string& help);
  Option add_option_function(const std::string& name, std::function<void(const double&)> f,
                             const std::string& help);
  Option add_flag(const std::string& name, bool& target, const std::string& help);
  bool parsed() const;
  CLI::App* get() const { return m_app; }

private:
  CLI::App* m_app;
};

} // namespace mixdem::cli
