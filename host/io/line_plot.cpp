#include "host/io/line_plot.hpp"

#include "host/io/atomic_file.hpp"
#include "math/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace mixdem::io {
namespace {

// gnuplot single-quoted string: no escapes are interpreted, a quote is written twice.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\n')
      out += ' ';
    else
      out += (c == '\'') ? std::string("''") : std::string(1, c);
  }
  return out + "'";
}

void check_series(const PlotSeries& s, std::size_t index, const LinePlot& plot) {
  const std::string field = fmt::format("plot series {} ('{}')", index, s.label);
  if (s.x.size() != s.y.size())
    throw InputError(field, fmt::format("{} x values but {} y values", s.x.size(), s.y.size()));
  if (s.x.empty()) throw InputError(field, "no points to plot");
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]))
      throw InputError(field, fmt::format("point {} is not finite ({}, {})", i, s.x[i], s.y[i]));
    if ((plot.log_x && s.x[i] <= 0.0) || (plot.log_y && s.y[i] <= 0.0))
      throw InputError(field, fmt::format("point {} ({}, {}) is not positive on a logarithmic axis",
                                          i, s.x[i], s.y[i]));
  }
}

// Runs gnuplot with `script` on stdin; returns its exit status and what it wrote to stderr.
// stdin is written and stderr drained in one poll loop, so neither pipe can fill up and block.
struct GnuplotResult {
  int status = -1;
  std::string errors;
};

GnuplotResult run_gnuplot(const std::string& script, const std::string& field) {
  int in_pipe[2], err_pipe[2];
  if (::pipe(in_pipe) != 0)
    throw InputError(field,
                     std::string("cannot create a pipe to gnuplot: ") + std::strerror(errno));
  if (::pipe(err_pipe) != 0) {
    ::close(in_pipe[0]);
    ::close(in_pipe[1]);
    throw InputError(field,
                     std::string("cannot create a pipe to gnuplot: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in_pipe[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  for (const int fd : {in_pipe[0], in_pipe[1], err_pipe[0], err_pipe[1]})
    posix_spawn_file_actions_addclose(&actions, fd);
  char arg0[] = "gnuplot";
  char* argv[] = {arg0, nullptr};
  pid_t pid = 0;
  const int spawned = ::posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(in_pipe[0]);
  ::close(err_pipe[1]);
  if (spawned != 0) {
    ::close(in_pipe[1]);
    ::close(err_pipe[0]);
    throw InputError(field, fmt::format("cannot run gnuplot ({}); install the Debian package "
                                        "gnuplot-nox (scripts/setup-deps.sh)",
                                        std::strerror(spawned)));
  }

  GnuplotResult result;
  std::size_t written = 0;
  int in_fd = in_pipe[1];
  int err_fd = err_pipe[0];
  while (err_fd >= 0) {
    pollfd fds[2] = {{err_fd, POLLIN, 0}, {in_fd, POLLOUT, 0}};
    const nfds_t n = in_fd >= 0 ? 2 : 1;
    if (::poll(fds, n, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (n == 2 && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
      // MSG_NOSIGNAL is for sockets only: a gnuplot that quit early shows as EPIPE after an
      // ignored SIGPIPE, so its error message (on stderr) is what the caller sees.
      const ssize_t w = (fds[1].revents & POLLOUT)
                            ? ::write(in_fd, script.data() + written, script.size() - written)
                            : -1;
      if (w > 0) written += static_cast<std::size_t>(w);
      if (w < 0 || written == script.size()) {
        ::close(in_fd);
        in_fd = -1;
      }
    }
    if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
      char buffer[4096];
      const ssize_t r = ::read(err_fd, buffer, sizeof buffer);
      if (r > 0) {
        result.errors.append(buffer, static_cast<std::size_t>(r));
      } else if (r == 0 || errno != EINTR) {
        ::close(err_fd);
        err_fd = -1;
      }
    }
  }
  if (in_fd >= 0) ::close(in_fd);
  while (::waitpid(pid, &result.status, 0) < 0 && errno == EINTR) {
  }
  return result;
}

// Ignores SIGPIPE for the lifetime of the object (writes to a dead gnuplot must fail with EPIPE,
// not kill mixdem), restoring the previous handler afterwards.
class SigpipeIgnored {
public:
  SigpipeIgnored() { m_previous = std::signal(SIGPIPE, SIG_IGN); }
  ~SigpipeIgnored() { std::signal(SIGPIPE, m_previous); }
  SigpipeIgnored(const SigpipeIgnored&) = delete;
  SigpipeIgnored& operator=(const SigpipeIgnored&) = delete;

private:
  void (*m_previous)(int);
};

} // namespace

std::string line_plot_script(const LinePlot& plot, const std::filesystem::path& svg_path,
                             const std::filesystem::path& png_path) {
  if (plot.series.empty()) throw InputError("plot '" + plot.title + "'", "no series to plot");
  std::string s;
  // Data first, as datablocks, so both terminals plot the same inline numbers (%.17g: exact).
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& series = plot.series[k];
    check_series(series, k, plot);
    s += fmt::format("$series{} << EOD\n", k);
    for (std::size_t i = 0; i < series.x.size(); ++i)
      s += fmt::format("{:.17g} {:.17g}\n", series.x[i], series.y[i]);
    s += "EOD\n";
  }
  s += fmt::format("set title {}\nset xlabel {}\nset ylabel {}\n", quoted(plot.title),
                   quoted(plot.x_label), quoted(plot.y_label));
  s += "set grid\nset key top left box opaque\nset border lw 1\n";
  if (plot.log_x) s += "set logscale x\n";
  if (plot.log_y) s += "set logscale y\n";
  std::string command = "plot ";
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& series = plot.series[k];
    command +=
        fmt::format("{}$series{} using 1:2 with {} title {}", k == 0 ? "" : ", ", k,
                    series.points ? "points pt 7 ps 0.8" : "lines lw 2", quoted(series.label));
  }
  // Labels are literal text (noenhanced: an underscore stays an underscore).
  s += fmt::format("set terminal svg size 800,560 font 'sans,12' noenhanced background "
                   "rgb 'white'\nset output {}\n{}\n",
                   quoted(svg_path.string()), command);
  s += fmt::format("set terminal pngcairo size 1000,700 font 'sans,11' noenhanced background "
                   "rgb 'white'\nset output {}\n{}\nunset output\n",
                   quoted(png_path.string()), command);
  return s;
}

void write_line_plot(const LinePlot& plot, const std::filesystem::path& stem) {
  const std::string svg = stem.string() + ".svg";
  const std::string png = stem.string() + ".png";
  const std::string svg_tmp = temporary_path_for(svg);
  const std::string png_tmp = temporary_path_for(png);
  const std::string script = line_plot_script(plot, svg_tmp, png_tmp);
  GnuplotResult result;
  {
    SigpipeIgnored guard;
    result = run_gnuplot(script, svg);
  }
  std::error_code ec;
  const bool made = std::filesystem::file_size(svg_tmp, ec) > 0 && !ec &&
                    std::filesystem::file_size(png_tmp, ec) > 0 && !ec;
  if (!WIFEXITED(result.status) || WEXITSTATUS(result.status) != 0 || !made) {
    std::filesystem::remove(svg_tmp, ec);
    std::filesystem::remove(png_tmp, ec);
    std::string why = result.errors;
    while (!why.empty() && (why.back() == '\n' || why.back() == ' '))
      why.pop_back();
    std::replace(why.begin(), why.end(), '\n', ' '); // errors are one line
    throw InputError(svg, "gnuplot failed to write the plot" +
                              (why.empty() ? std::string() : ": " + why));
  }
  commit_temporary(svg_tmp, svg);
  commit_temporary(png_tmp, png);
}

} // namespace mixdem::io
