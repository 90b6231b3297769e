// The report's plots: gnuplot scripts (kept beside each plot, so a user can restyle and redraw
// it for a paper) and gnuplot run as a program on them.
#include "gnuplot.h"

#include <mbm/error.h>
#include <mbm/paths.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mbm::report_detail {

namespace fs = std::filesystem;

namespace {

// Colour-blind-safe qualitative palette (Okabe–Ito), then greys.
const char* const kColours[] = {"#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7",
                                "#56B4E9", "#F0E442", "#000000", "#999999", "#882255"};

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

/// The start of every script: fonts, colours, the PNG terminal.
std::string header(const Plot& p) {
  std::string s = "# " + p.title + "\n# Drawn by mbm report from " + p.name +
                  ".dat; run `gnuplot " + p.name + ".gp` in this folder to draw it again.\nreset\n";
  s += "set terminal pngcairo size " + std::to_string(p.width) + "," + std::to_string(p.height) +
       " font \"DejaVu Sans,11\" noenhanced background rgb \"white\"\n";
  s += "set output " + quote(p.name + ".png") + "\n";
  s += "set datafile separator \"\\t\"\nset datafile missing \"NaN\"\n";
  for (int i = 0; i < 10; ++i)
    s += "set linetype " + std::to_string(i + 1) + " lc rgb \"" + kColours[i] + "\" lw 1.5 pt 7 ps 0.6\n";
  s += "set linetype cycle 10\nset pointintervalbox 0\n";
  s += "set title " + quote(p.title) + " noenhanced\n";
  s += "set border 3 lc rgb \"#444444\"\nset tics nomirror out\nset grid ytics lc rgb \"#e0e0e0\" lt 1\n";
  return s;
}

/// Draws the same plot as SVG after the PNG.
std::string footer(const Plot& p) {
  return "unset output\nset terminal svg size " + std::to_string(p.width) + "," + std::to_string(p.height) +
         " font \"DejaVu Sans,11\" noenhanced background rgb \"white\"\nset output " + quote(p.name + ".svg") +
         "\nreplot\nunset output\n";
}

/// Category labels along x: turned when there are many or long ones.
std::string xticsFor(std::size_t n) {
  return n > 3 ? "set xtics rotate by 30 right noenhanced\nset lmargin 16\nset bmargin 7\n" : "set xtics noenhanced\n";
}

int widthFor(std::size_t n) { return std::clamp(160 + static_cast<int>(n) * 80, 600, 1600); }

}  // namespace

std::string tsvField(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
    else if (c == '"') c = '\'';
  return out.empty() ? "-" : out;
}

Plot bars(const std::string& name, const std::string& title, const std::string& ylabel, const std::string& rows,
          std::size_t n, double ymax) {
  Plot p{name, title, "", rows, widthFor(n), 420};
  const std::string yrange = ymax > 0 ? "set yrange [0:" + num(ymax) + "]\n" : "set yrange [0:*]\n";
  p.script = header(p) + xticsFor(n) + "set ylabel " + quote(ylabel) + "\n" + yrange + "set xrange [-0.6:" +
             num(static_cast<double>(n) - 0.4) + "]\nset boxwidth 0.6\nset style fill solid 0.75 border -1\n" +
             "plot " + quote(name + ".dat") + " using 1:3:xtic(2) with boxes lt 1 notitle, \\\n  \"\" using 1:4:(0):($5-$4) "
             "with vectors heads size screen 0.008,90 lc rgb \"#333333\" lw 1 notitle\n" + footer(p);
  return p;
}

Plot boxPlot(const std::string& name, const std::string& title, const std::string& ylabel, const std::string& rows,
             std::size_t n, bool log_y, double limit) {
  Plot p{name, title, "", rows, widthFor(n), 420};
  std::string s = header(p) + xticsFor(n) + "set ylabel " + quote(ylabel) + "\n";
  if (log_y) s += "set logscale y\nset format y \"%g\"\n";
  s += "set style fill solid 0.35 border -1\nset style boxplot outliers pointtype 7\nset pointsize 0.4\n"
       "set boxwidth 0.5\nset key top left\n";
  if (limit > 0) {
    s += "set yrange [*:" + num(log_y ? limit * 3 : limit * 1.1) + "]\n";
    s += "set arrow 1 from graph 0, first " + num(limit) + " to graph 1, first " + num(limit) +
         " nohead lc rgb \"#D55E00\" dt 2 lw 1.5 front\n";
    s += "set label 1 \"time limit " + num(limit) + " s\" at graph 0.99, first " + num(limit) +
         " right offset 0,0.7 tc rgb \"#D55E00\" front\n";
  }
  // Factor boxes stand at x = 1, 2, ... (autoscale fails on a constant x).
  s += "set xrange [0.4:" + num(static_cast<double>(n) + 0.6) + "]\n";
  s += "plot " + quote(name + ".dat") + " using (1):2:(0.5):1 with boxplot lt 1 notitle\n";
  p.script = s + footer(p);
  return p;
}

Plot clusteredBars(const std::string& name, const std::string& title, const std::string& ylabel,
                   const std::string& table, std::size_t nseries, bool log_y, int width, double ymin, double ymax) {
  Plot p{name, title, "", table, std::min(width, 1800), 480};
  std::string s = header(p) + "set xtics rotate by 30 right noenhanced\nset ylabel " + quote(ylabel) + "\n";
  s += "set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.8 border -1\n"
       "set boxwidth 0.9\nset key outside right top noenhanced\n";
  if (log_y) s += "set logscale y\nset format y \"%g\"\n";
  if (std::isfinite(ymin) && std::isfinite(ymax)) s += "set yrange [" + num(ymin) + ":" + num(ymax) + "]\n";
  s += "plot for [i=2:" + std::to_string(nseries + 1) + "] " + quote(name + ".dat") +
       " using i:xtic(1) title columnheader(i)\n";
  p.script = s + footer(p);
  return p;
}

Plot sweepPlot(const std::string& name, const std::string& title, const std::string& xlabel,
               const std::string& ylabel, const std::string& table, std::size_t ncurves, bool log_y) {
  Plot p{name, title, "", table, 640, 440};
  std::string s = header(p) + "set xlabel " + quote(xlabel) + " noenhanced\nset ylabel " + quote(ylabel) + "\n";
  if (log_y) s += "set logscale y\nset format y \"%g\"\n";
  else s += "set yrange [0:105]\n";
  s += "set key below horizontal noenhanced\nset offsets graph 0.03, graph 0.03, 0, 0\nset bars 2\n";
  // Per curve three columns: the value and its 95 % interval.
  s += "plot for [i=0:" + std::to_string(ncurves - 1) + "] " + quote(name + ".dat") +
       " using 1:(column(2+3*i)):(column(3+3*i)):(column(4+3*i)) with yerrorlines lt (i+1) title columnheader(2+3*i)\n";
  p.script = s + footer(p);
  return p;
}

Plot progressPlot(const std::string& name, const std::string& title, const std::string& blocks,
                  const std::vector<std::string>& names) {
  Plot p{name, title, "", blocks, 760, 440};
  std::string s = header(p) + "set xlabel \"time (s)\"\nset ylabel \"best cost\"\nset key inside top right noenhanced opaque\n";
  s += "set style fill transparent solid 0.18 noborder\nplot ";
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string lt = std::to_string(i % 10 + 1), idx = std::to_string(i);
    s += (i ? ", \\\n  " : "") + quote(name + ".dat") + " index " + idx + " using 1:3:4 with filledcurves lt " + lt +
         " notitle, \\\n  " + quote(name + ".dat") + " index " + idx + " using 1:2 with lines lt " + lt + " lw 2 title " +
         quote(names[i] + " (median, 95 % band)");
  }
  p.script = s + "\n" + footer(p);
  return p;
}

Plot scatter(const std::string& name, const std::string& title, const std::string& xlabel, const std::string& ylabel,
             const std::string& blocks, const std::vector<std::string>& names, bool log_y) {
  Plot p{name, title, "", blocks, 640, 440};
  std::string s = header(p) + "set xlabel " + quote(xlabel) + " noenhanced\nset ylabel " + quote(ylabel) +
                  " noenhanced\nset key below horizontal noenhanced\nset grid xtics lc rgb \"#e0e0e0\" lt 1\n";
  if (log_y) s += "set logscale y\nset format y \"%g\"\n";
  s += "set offsets graph 0.03, graph 0.03, graph 0.03, graph 0.03\nplot ";
  for (std::size_t i = 0; i < names.size(); ++i)
    s += (i ? ", \\\n  " : "") + quote(name + ".dat") + " index " + std::to_string(i) + " using 1:2 with points lt " +
         std::to_string(i % 10 + 1) + " pt " + (i == 0 ? "7" : "5") + " ps 0.8 title " + quote(names[i]);
  p.script = s + "\n" + footer(p);
  return p;
}

void drawPlots(const std::vector<Plot>& plots, const fs::path& dir, const std::string& gnuplot, int jobs) {
  if (plots.empty()) return;
  // The program: a path, or a name on PATH.
  std::string program = gnuplot;
  if (program.find('/') == std::string::npos) {
    program.clear();
    const char* path = std::getenv("PATH");
    std::stringstream ss(path ? path : "/usr/bin:/bin");
    std::string d;
    while (std::getline(ss, d, ':'))
      if (!d.empty() && ::access((fs::path(d) / gnuplot).c_str(), X_OK) == 0) {
        program = (fs::path(d) / gnuplot).string();
        break;
      }
  }
  if (program.empty() || ::access(program.c_str(), X_OK) != 0)
    throw InputError(gnuplot, "", "expected gnuplot to draw the plots, not found (install gnuplot-nox, e.g. with "
                                  "scripts/install-deps.sh, or give --gnuplot PATH)");

  fs::create_directories(dir);
  // Absolute: gnuplot runs in it (chdir) and its error file is named from outside.
  const fs::path tmp = fs::absolute(dir).parent_path() / (".plots.tmp-" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  for (const Plot& p : plots) {
    writeFileAtomic(tmp / (p.name + ".gp"), p.script);
    writeFileAtomic(tmp / (p.name + ".dat"), p.data);
  }
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int n = std::clamp(jobs > 0 ? jobs : std::min(cores, 4), 1, static_cast<int>(plots.size()));
  std::vector<pid_t> children;
  for (int k = 0; k < n; ++k) {
    std::vector<std::string> args{program};
    for (std::size_t i = static_cast<std::size_t>(k); i < plots.size(); i += static_cast<std::size_t>(n))
      args.push_back(plots[i].name + ".gp");
    const std::string err = (tmp / ("gnuplot-" + std::to_string(k) + ".err")).string();
    const pid_t pid = ::fork();
    if (pid < 0) throw InputError(gnuplot, "", "expected to start gnuplot, fork failed");
    if (pid == 0) {
      // The child: in the temporary folder, stderr to a file, then gnuplot.
      if (::chdir(tmp.c_str()) != 0) ::_exit(126);
      const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        ::dup2(fd, 2);
        ::close(fd);
      }
      const int devnull = ::open("/dev/null", O_RDWR);
      if (devnull >= 0) {
        ::dup2(devnull, 0);
        ::dup2(devnull, 1);
        ::close(devnull);
      }
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(program.c_str(), argv.data());
      ::_exit(127);
    }
    children.push_back(pid);
  }
  std::string failure;
  for (std::size_t k = 0; k < children.size(); ++k) {
    int status = 0;
    while (::waitpid(children[k], &status, 0) < 0 && errno == EINTR) {
    }
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0) && failure.empty()) {
      std::ifstream in(tmp / ("gnuplot-" + std::to_string(k) + ".err"));
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      for (char& c : text)
        if (c == '\n') c = ' ';
      failure = text.empty() ? "exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) : text;
    }
  }
  if (!failure.empty()) {
    fs::remove_all(tmp);
    throw InputError(program, "", "gnuplot failed: " + failure);
  }
  // Every plot drawn: move them into place (each file renamed whole).
  for (const Plot& p : plots)
    for (const char* ext : {".gp", ".dat", ".png", ".svg"}) {
      const fs::path from = tmp / (p.name + ext);
      if (!fs::exists(from)) {
        fs::remove_all(tmp);
        throw InputError(program, "", "gnuplot failed: it did not write " + p.name + ext);
      }
      fs::rename(from, dir / (p.name + ext));
    }
  fs::remove_all(tmp);
}

}  // namespace mbm::report_detail
