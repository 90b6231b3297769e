// mbm report: statistics, gnuplot plots and the HTML page (report.h).
#include "format.h"
#include "gnuplot.h"
#include "html.h"

#include <mbm/error.h>
#include <mbm/paths.h>
#include <mbm/report.h>
#include <mbm/rng.h>
#include <mbm/statistics.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace mbm {

namespace fs = std::filesystem;
using report_detail::fmt;
using report_detail::fmtP;
using report_detail::fmtTime;
using report_detail::Plot;
using report_detail::slug;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kAlpha = 0.05;

/// Stable across platforms (std::hash is not): seeds of the bootstrap per group.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

/// Run times per problem (experiment name).
using TimesByProblem = std::map<std::string, std::vector<double>>;

/// One line of the report: a planner of one set (several sets: "label: planner").
struct Series {
  int set = 0;
  int planner = 0;  // index into its set's planners
  std::string name;
};

/// The runs of one series on one dataset.
struct Group {
  std::vector<double> times, lengths, simplified, checks, attempts;
  std::size_t runs = 0, solved = 0;
  std::vector<int> run_ids;
  /// Per experiment (problem) of the dataset, the times: for --flip.
  TimesByProblem problem_times;
  Estimate success, median, mean, p95;
};

/// Rows "series \t value" for a box plot, only finite values (and > 0 on a log axis).
std::string boxData(const std::vector<Series>& series, const std::vector<const Group*>& groups,
                    std::vector<double> Group::*field, bool log_axis) {
  std::string out;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (!groups[i]) continue;
    for (double v : groups[i]->*field)
      if (std::isfinite(v) && (!log_axis || v > 0)) out += report_detail::tsvField(series[i].name) + "\t" + fmt(v, "%.9g") + "\n";
  }
  return out;
}

/// Each planner's run times per problem of `names`, in that order (none where it has none):
/// flipRemoval's input.
std::pair<std::vector<std::vector<double>>, std::vector<std::vector<double>>> alignByProblem(
    const std::vector<std::string>& names, const TimesByProblem& a, const TimesByProblem& b) {
  std::pair<std::vector<std::vector<double>>, std::vector<std::vector<double>>> out;
  for (const std::string& n : names) {
    const auto ia = a.find(n), ib = b.find(n);
    out.first.push_back(ia == a.end() ? std::vector<double>{} : ia->second);
    out.second.push_back(ib == b.end() ? std::vector<double>{} : ib->second);
  }
  return out;
}

}  // namespace

std::vector<SweepSeries> findSweeps(const std::vector<std::string>& planners) {
  std::map<std::pair<std::string, std::string>, SweepSeries> by_key;
  std::vector<std::pair<std::string, std::string>> order;
  for (std::size_t i = 0; i < planners.size(); ++i) {
    const std::string& n = planners[i];
    const auto open = n.find('[');
    if (open == std::string::npos || open == 0 || n.back() != ']') continue;
    const std::string inside = n.substr(open + 1, n.size() - open - 2);
    const auto eq = inside.find('=');
    if (eq == std::string::npos || inside.find(',') != std::string::npos) continue;  // one parameter per sweep
    char* end = nullptr;
    const std::string value = inside.substr(eq + 1);
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(v)) continue;
    const std::pair<std::string, std::string> key{n.substr(0, open), inside.substr(0, eq)};
    auto [it, added] = by_key.emplace(key, SweepSeries{key.first, key.second, {}});
    if (added) order.push_back(key);
    it->second.points.emplace_back(static_cast<int>(i), v);
  }
  std::vector<SweepSeries> out;
  for (const auto& key : order) {
    SweepSeries s = by_key.at(key);
    if (s.points.size() < 2) continue;
    std::sort(s.points.begin(), s.points.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    out.push_back(std::move(s));
  }
  return out;
}

ReportOutput writeReport(const std::vector<ResultsSet>& sets, const ReportOptions& options) {
  MBM_ASSERT(!sets.empty());
  const bool several = sets.size() > 1;

  // Series and datasets, in the order first seen.
  std::vector<Series> series;
  std::map<std::pair<int, int>, int> series_of;  // (set, planner) -> series
  for (std::size_t s = 0; s < sets.size(); ++s)
    for (std::size_t p = 0; p < sets[s].planners.size(); ++p) {
      series_of[{static_cast<int>(s), static_cast<int>(p)}] = static_cast<int>(series.size());
      series.push_back({static_cast<int>(s), static_cast<int>(p),
                        several ? sets[s].label + ": " + sets[s].planners[p] : sets[s].planners[p]});
    }
  std::vector<std::string> datasets;
  std::map<std::string, int> dataset_of;
  double time_limit = 0.0;
  std::size_t total_runs = 0;
  for (const ResultsSet& set : sets) {
    for (const ReportExperiment& e : set.experiments) {
      if (dataset_of.emplace(e.dataset, static_cast<int>(datasets.size())).second) datasets.push_back(e.dataset);
      time_limit = std::max(time_limit, e.time_limit);
    }
    total_runs += set.runs.size();
  }

  // Flips must name planners some set has.
  for (const auto& [a, b] : options.flips)
    for (const std::string& name : {a, b}) {
      bool found = false;
      for (const ResultsSet& set : sets)
        found = found || std::find(set.planners.begin(), set.planners.end(), name) != set.planners.end();
      if (!found) throw InputError("--flip", name, "expected a planner of the results, no run of it");
    }

  // Groups: dataset x series.
  std::vector<std::vector<Group>> groups(datasets.size(), std::vector<Group>(series.size()));
  for (std::size_t s = 0; s < sets.size(); ++s)
    for (const ReportRun& r : sets[s].runs) {
      const ReportExperiment& e = sets[s].experiments[static_cast<std::size_t>(r.experiment)];
      Group& g = groups[static_cast<std::size_t>(dataset_of.at(e.dataset))]
                       [static_cast<std::size_t>(series_of.at({static_cast<int>(s), r.planner}))];
      ++g.runs;
      g.times.push_back(r.time);
      g.problem_times[e.name].push_back(r.time);
      g.run_ids.push_back(r.id);
      if (r.solved) {
        ++g.solved;
        g.lengths.push_back(r.solution_length);
        g.simplified.push_back(r.simplified_length);
      }
      g.checks.push_back(r.collision_checks);
      g.attempts.push_back(r.planning_attempts);
    }
  for (std::size_t d = 0; d < datasets.size(); ++d)
    for (std::size_t i = 0; i < series.size(); ++i) {
      Group& g = groups[d][i];
      if (!g.runs) continue;
      const std::uint64_t seed = deriveSeed(options.seed, fnv1a(datasets[d] + "\n" + series[i].name));
      g.success = wilson(g.solved, g.runs);
      g.median = bootstrap(g.times, Statistic::kMedian, deriveSeed(seed, 0), options.resamples);
      g.mean = bootstrap(g.times, Statistic::kMean, deriveSeed(seed, 1), options.resamples);
      g.p95 = bootstrap(g.times, Statistic::kP95, deriveSeed(seed, 2), options.resamples);
    }

  std::vector<Plot> plots;
  report_detail::Html html;
  html.begin("mbm report");

  // Sources.
  {
    std::string t = "<table class=\"info\"><tr><th>results</th><th>label</th><th>runs</th><th>experiments</th>"
                    "<th>planners</th><th>version</th><th>host</th><th>dates</th></tr>";
    for (const ResultsSet& set : sets) {
      std::set<std::string> versions, hosts;
      std::string first, last;
      for (const ReportExperiment& e : set.experiments) {
        if (!e.version.empty()) versions.insert(e.version);
        if (!e.host.empty()) hosts.insert(e.host);
        if (!e.date.empty()) {
          if (first.empty() || e.date < first) first = e.date;
          if (last.empty() || e.date > last) last = e.date;
        }
      }
      auto join = [](const std::set<std::string>& v) {
        std::string out;
        for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
        return out;
      };
      t += "<tr><td><code>" + report_detail::esc(set.file.string()) + "</code></td><td>" + report_detail::esc(set.label) +
           "</td><td>" + std::to_string(set.runs.size()) + "</td><td>" + std::to_string(set.experiments.size()) +
           "</td><td>" + std::to_string(set.planners.size()) + "</td><td>" + report_detail::esc(join(versions)) +
           "</td><td>" + report_detail::esc(join(hosts)) + "</td><td>" +
           report_detail::esc(first == last ? first : first + " – " + last) + "</td></tr>";
    }
    t += "</table>";
    html.section("Results", "sources", t +
                 "<p>Time limit per run: " + fmtTime(time_limit) + ". Times are per run as recorded (an "
                 "unsolved run counts with the time it took, at the limit for a timeout). Intervals are 95 % "
                 "percentile bootstrap intervals (" + std::to_string(options.resamples) + " resamples, seed " +
                 std::to_string(options.seed) + ") for times and Wilson intervals for success rates. "
                 "Every plot links to its PNG, SVG and the gnuplot script that draws it (in <code>plots/</code>; "
                 "edit and run <code>gnuplot NAME.gp</code> there).</p>");
  }

  // Overview across datasets.
  if (datasets.size() > 1) {
    std::string head = "dataset";
    for (const Series& s : series) head += "\t" + report_detail::tsvField(s.name);
    std::string rate = head + "\n", med = head + "\n";
    for (std::size_t d = 0; d < datasets.size(); ++d) {
      rate += report_detail::tsvField(datasets[d]);
      med += report_detail::tsvField(datasets[d]);
      for (std::size_t i = 0; i < series.size(); ++i) {
        const Group& g = groups[d][i];
        rate += "\t" + (g.runs ? fmt(100.0 * static_cast<double>(g.solved) / static_cast<double>(g.runs), "%.6g") : "NaN");
        med += "\t" + (g.runs ? fmt(g.median.value, "%.9g") : "NaN");
      }
      rate += "\n";
      med += "\n";
    }
    const int width = std::max(720, static_cast<int>(datasets.size() * (series.size() * 14 + 30)) + 200);
    plots.push_back(report_detail::clusteredBars("overview-success", "Success rate per dataset", "solved (%)", rate,
                                                 series.size(), false, width, 0.0, 100.0));
    plots.push_back(report_detail::clusteredBars("overview-time", "Median time per dataset (all runs)", "time (s)", med,
                                                 series.size(), true, width, kNaN, kNaN));
    html.section("All datasets", "overview", html.plot(plots[plots.size() - 2]) + html.plot(plots.back()));
  }

  // Per dataset.
  std::vector<std::string> flip_lines;  // for the caller's summary too
  for (std::size_t d = 0; d < datasets.size(); ++d) {
    const std::string& ds = datasets[d];
    std::vector<const Group*> present(series.size(), nullptr);
    std::vector<Series> shown;
    std::vector<const Group*> shown_groups;
    for (std::size_t i = 0; i < series.size(); ++i)
      if (groups[d][i].runs) {
        present[i] = &groups[d][i];
        shown.push_back(series[i]);
        shown_groups.push_back(&groups[d][i]);
      }
    std::string body;
    // The summary table.
    body += "<div class=\"scroll\"><table class=\"stats\"><tr><th>planner</th><th>runs</th><th>solved</th><th>success [95 % CI]</th>"
            "<th>median time [95 % CI]</th><th>mean time [95 % CI]</th><th>p95 time [95 % CI]</th>"
            "<th>median length (solved)</th><th>median checks</th></tr>";
    // Best: the highest success rate, then the lowest median time.
    std::vector<std::size_t> rank;
    for (std::size_t i = 0; i < shown.size(); ++i) rank.push_back(i);
    auto rate = [&](std::size_t i) {
      return static_cast<double>(shown_groups[i]->solved) / static_cast<double>(shown_groups[i]->runs);
    };
    std::stable_sort(rank.begin(), rank.end(), [&](std::size_t a, std::size_t b) {
      if (rate(a) != rate(b)) return rate(a) > rate(b);
      return shown_groups[a]->median.value < shown_groups[b]->median.value;
    });
    for (std::size_t i = 0; i < shown.size(); ++i) {
      const Group& g = *shown_groups[i];
      const bool best = !rank.empty() && rank[0] == i && shown.size() > 1;
      auto ci = [](const Estimate& e) {
        return fmtTime(e.value) + " <span class=\"ci\">[" + fmtTime(e.lo) + ", " + fmtTime(e.hi) + "]</span>";
      };
      body += std::string("<tr") + (best ? " class=\"best\"" : "") + "><td>" + report_detail::esc(shown[i].name) +
              "</td><td>" + std::to_string(g.runs) + "</td><td>" + std::to_string(g.solved) + "</td><td>" +
              fmt(100.0 * g.success.value, "%.1f") + " % <span class=\"ci\">[" + fmt(100.0 * g.success.lo, "%.1f") +
              ", " + fmt(100.0 * g.success.hi, "%.1f") + "]</span></td><td>" + ci(g.median) + "</td><td>" +
              ci(g.mean) + "</td><td>" + ci(g.p95) + "</td><td>" + fmt(median(g.lengths), "%.4g") + "</td><td>" +
              fmt(median(g.checks), "%.0f") + "</td></tr>";
    }
    body += "</table></div>";
    if (shown.size() > 1) {
      const Group& a = *shown_groups[rank[0]];
      const Group& b = *shown_groups[rank[1]];
      const RankTest mw = mannWhitney(a.times, b.times);
      const double fisher = fisherExact(a.solved, a.runs, b.solved, b.runs);
      const bool by_success = a.solved * b.runs != b.solved * a.runs;
      const bool significant = by_success ? fisher < kAlpha : (mw.p < kAlpha && a.median.value <= b.median.value);
      std::string verdict = "<p class=\"verdict\"><b>Best: " + report_detail::esc(shown[rank[0]].name) + "</b> (" +
                            fmt(100.0 * a.success.value, "%.1f") + " % solved, median " + fmtTime(a.median.value) +
                            "); runner-up " + report_detail::esc(shown[rank[1]].name) + " (" +
                            fmt(100.0 * b.success.value, "%.1f") + " %, " + fmtTime(b.median.value) + "). ";
      verdict += (by_success ? "Success rates differ: Fisher's exact test p = " + fmtP(fisher)
                             : "Times: Mann–Whitney U p = " + fmtP(mw.p) + " (the best is faster in " +
                                   fmt(100.0 * (1.0 - mw.effect), "%.0f") + " % of run pairs)");
      verdict += significant ? " — <b>significant</b> at α = 0.05." : " — <b>not significant</b> at α = 0.05.";
      // How robust: the fewest problems whose removal flips the two by median time.
      std::vector<std::string> names;
      for (const auto& [n, _] : a.problem_times) names.push_back(n);
      for (const auto& [n, _] : b.problem_times)
        if (!a.problem_times.count(n)) names.push_back(n);
      if (names.size() > 1) {
        const auto [ta, tb] = alignByProblem(names, a.problem_times, b.problem_times);
        const FlipResult f = flipRemoval(ta, tb);
        if (f.found)
          verdict += " By median time, removing " + std::to_string(f.removed.size()) + " of " +
                     std::to_string(names.size()) + " problems" + (f.exact ? "" : " (a greedy set, maybe not the fewest)") +
                     " would reverse their order.";
        else
          verdict += " No removal of problems reverses their order by median time.";
      }
      body += verdict + "</p>";
    }
    // Plots.
    const std::string stem = std::to_string(d + 1) + "-" + slug(ds);
    std::vector<Plot> dplots;
    {
      std::string rows;
      for (std::size_t i = 0; i < shown.size(); ++i) {
        const Group& g = *shown_groups[i];
        rows += std::to_string(i) + "\t" + report_detail::tsvField(shown[i].name) + "\t" +
                fmt(100.0 * g.success.value, "%.6g") + "\t" + fmt(100.0 * g.success.lo, "%.6g") + "\t" +
                fmt(100.0 * g.success.hi, "%.6g") + "\n";
      }
      dplots.push_back(report_detail::bars(stem + "-success", ds + ": success rate (95 % Wilson interval)", "solved (%)",
                                           rows, shown.size(), 105.0));
    }
    dplots.push_back(report_detail::boxPlot(stem + "-time", ds + ": planning time (all runs)", "time (s)",
                                            boxData(shown, shown_groups, &Group::times, true), shown.size(), true,
                                            time_limit));
    const std::string lengths = boxData(shown, shown_groups, &Group::lengths, false);
    if (!lengths.empty())
      dplots.push_back(report_detail::boxPlot(stem + "-length", ds + ": solution length (solved runs)", "length",
                                              lengths, shown.size(), false, 0.0));
    const std::string simplified = boxData(shown, shown_groups, &Group::simplified, false);
    if (!simplified.empty())
      dplots.push_back(report_detail::boxPlot(stem + "-simplified", ds + ": simplified solution length (solved runs)",
                                              "length", simplified, shown.size(), false, 0.0));
    const std::string checks = boxData(shown, shown_groups, &Group::checks, true);
    if (!checks.empty())
      dplots.push_back(report_detail::boxPlot(stem + "-checks", ds + ": collision checks per run", "checks", checks,
                                              shown.size(), true, 0.0));
    // Planning attempts: mostly 1, so their mean (with a bootstrap interval) says more than a box.
    {
      std::string rows;
      for (std::size_t i = 0; i < shown.size(); ++i) {
        std::vector<double> v;
        for (double x : shown_groups[i]->attempts)
          if (std::isfinite(x)) v.push_back(x);
        if (v.empty()) continue;
        const Estimate m = bootstrap(v, Statistic::kMean, deriveSeed(options.seed, fnv1a(ds + "\nattempts\n" + shown[i].name)),
                                     options.resamples);
        rows += std::to_string(i) + "\t" + report_detail::tsvField(shown[i].name) + "\t" + fmt(m.value, "%.6g") + "\t" +
                fmt(m.lo, "%.6g") + "\t" + fmt(m.hi, "%.6g") + "\n";
      }
      if (!rows.empty())
        dplots.push_back(report_detail::bars(stem + "-attempts", ds + ": planning attempts per run (mean, 95 % CI)",
                                             "attempts", rows, shown.size(), 0.0));
    }
    // Progress: best cost over time, median and the 2.5-97.5 % band over the runs with a solution by then.
    {
      std::string rows;
      std::vector<std::string> names;
      for (std::size_t i = 0; i < shown.size(); ++i) {
        const ResultsSet& set = sets[static_cast<std::size_t>(shown[i].set)];
        std::vector<const std::vector<std::pair<double, double>>*> curves;
        for (int id : shown_groups[i]->run_ids) {
          const auto it = set.progress.find(id);
          if (it != set.progress.end() && !it->second.empty()) curves.push_back(&it->second);
        }
        if (curves.empty()) continue;
        double t_end = 0.0;
        for (const auto* c : curves) t_end = std::max(t_end, c->back().first);
        if (time_limit > 0) t_end = std::max(t_end, time_limit);
        if (!(t_end > 0)) continue;
        std::string block;
        constexpr int kSteps = 100;
        for (int k = 1; k <= kSteps; ++k) {
          const double t = t_end * k / kSteps;
          std::vector<double> at;
          for (const auto* c : curves) {
            double v = kNaN;
            for (const auto& [ts, cost] : *c) {
              if (ts > t) break;
              v = cost;
            }
            if (!std::isnan(v)) at.push_back(v);
          }
          if (at.size() * 2 < shown_groups[i]->runs) continue;  // most runs have no solution yet
          block += fmt(t, "%.9g") + "\t" + fmt(median(at), "%.9g") + "\t" + fmt(quantile(at, 0.025), "%.9g") + "\t" +
                   fmt(quantile(at, 0.975), "%.9g") + "\n";
        }
        if (block.empty()) continue;
        rows += "# " + shown[i].name + "\n" + block + "\n\n";
        names.push_back(shown[i].name);
      }
      if (!names.empty()) dplots.push_back(report_detail::progressPlot(stem + "-progress", ds + ": best cost over time", rows, names));
    }
    for (const Plot& p : dplots) body += html.plot(p);
    plots.insert(plots.end(), dplots.begin(), dplots.end());
    html.section(ds, "d" + std::to_string(d + 1), body);
  }

  // Dataset profiles (report --profile), with the difficulty these results give them.
  std::vector<std::pair<std::string, std::string>> profile_csvs;  // file name, text
  for (DatasetProfile profile : options.profiles) {
    for (const ResultsSet& set : sets)
      if (addDifficulty(profile, set) > 0) break;  // the first set that ran these problems
    html.section("Profile: " + profile.dataset, "profile-" + slug(profile.dataset),
                 report_detail::profileSection(profile, nullptr, "profile-" + slug(profile.dataset), plots, html));
    profile_csvs.emplace_back("profile-" + slug(profile.dataset) + ".csv", report_detail::profileCsv(profile));
  }

  // Parameter sweeps: success and median time against the parameter, one curve per dataset.
  {
    std::string body;
    for (std::size_t s = 0; s < sets.size(); ++s)
      for (const SweepSeries& sw : findSweeps(sets[s].planners)) {
        std::string head = sw.parameter;
        for (const std::string& ds : datasets)
          head += "\t" + report_detail::tsvField(ds) + "\t" + report_detail::tsvField(ds) + " lo\t" +
                  report_detail::tsvField(ds) + " hi";
        std::string rate = head + "\n", med = head + "\n";
        for (const auto& [planner, value] : sw.points) {
          const std::size_t i = static_cast<std::size_t>(series_of.at({static_cast<int>(s), planner}));
          rate += fmt(value, "%.9g");
          med += fmt(value, "%.9g");
          for (std::size_t d = 0; d < datasets.size(); ++d) {
            const Group& g = groups[d][i];
            auto three = [&](const Estimate& e, double scale) {
              if (!g.runs) return std::string("\tNaN\tNaN\tNaN");
              return "\t" + fmt(scale * e.value, "%.9g") + "\t" + fmt(scale * e.lo, "%.9g") + "\t" +
                     fmt(scale * e.hi, "%.9g");
            };
            rate += three(g.success, 100.0);
            med += three(g.median, 1.0);
          }
          rate += "\n";
          med += "\n";
        }
        const std::string name = (several ? sets[s].label + ": " : "") + sw.base;
        const std::string stem = "sweep-" + slug(name) + "-" + slug(sw.parameter);
        const Plot a = report_detail::sweepPlot(stem + "-success", name + ": success rate against " + sw.parameter + " (95 % CI)",
                                                sw.parameter, "solved (%)", rate, datasets.size(), false);
        const Plot b = report_detail::sweepPlot(stem + "-time", name + ": median time against " + sw.parameter + " (95 % CI)",
                                                sw.parameter, "median time (s)", med, datasets.size(), true);
        body += html.plot(a) + html.plot(b);
        plots.push_back(a);
        plots.push_back(b);
      }
    if (!body.empty()) html.section("Parameter sweeps", "sweeps", body);
  }

  // Comparison: each later set against the first, per dataset and planner name.
  if (several) {
    std::string body = "<table class=\"stats\"><tr><th>dataset</th><th>planner</th><th>" +
                       report_detail::esc(sets[0].label) + " median</th><th>median</th><th>ratio</th>"
                       "<th>p (Mann–Whitney U)</th><th>" + report_detail::esc(sets[0].label) +
                       " solved</th><th>solved</th><th>p (Fisher)</th><th>set</th></tr>";
    std::string worse;
    for (std::size_t s = 1; s < sets.size(); ++s)
      for (std::size_t d = 0; d < datasets.size(); ++d)
        for (std::size_t p = 0; p < sets[s].planners.size(); ++p) {
          const auto base_p = std::find(sets[0].planners.begin(), sets[0].planners.end(), sets[s].planners[p]);
          if (base_p == sets[0].planners.end()) continue;
          const Group& a = groups[d][static_cast<std::size_t>(
              series_of.at({0, static_cast<int>(base_p - sets[0].planners.begin())}))];
          const Group& b = groups[d][static_cast<std::size_t>(series_of.at({static_cast<int>(s), static_cast<int>(p)}))];
          if (!a.runs || !b.runs) continue;
          const RankTest mw = mannWhitney(b.times, a.times);
          const double fisher = fisherExact(a.solved, a.runs, b.solved, b.runs);
          const double ratio = b.median.value / a.median.value;
          const bool slower = mw.p < kAlpha && mw.effect > 0.5;
          const bool faster = mw.p < kAlpha && mw.effect < 0.5;
          const bool less_reliable = fisher < kAlpha && b.solved * a.runs < a.solved * b.runs;
          const std::string cls = slower || less_reliable ? " class=\"worse\"" : faster ? " class=\"better\"" : "";
          body += "<tr" + cls + "><td>" + report_detail::esc(datasets[d]) + "</td><td>" +
                  report_detail::esc(sets[s].planners[p]) + "</td><td>" + fmtTime(a.median.value) + "</td><td>" +
                  fmtTime(b.median.value) + "</td><td>" + fmt(ratio, "%.3g") + "×</td><td>" + fmtP(mw.p) + "</td><td>" +
                  std::to_string(a.solved) + "/" + std::to_string(a.runs) + "</td><td>" + std::to_string(b.solved) +
                  "/" + std::to_string(b.runs) + "</td><td>" + fmtP(fisher) + "</td><td>" +
                  report_detail::esc(sets[s].label) + "</td></tr>";
          if (slower || less_reliable)
            worse += "<li>" + report_detail::esc(datasets[d] + ", " + sets[s].planners[p] + " (" + sets[s].label + "): ") +
                     (slower ? "slower, median " + fmtTime(a.median.value) + " → " + fmtTime(b.median.value) +
                                   " (p = " + fmtP(mw.p) + ")"
                             : "") +
                     (slower && less_reliable ? "; " : "") +
                     (less_reliable ? "less reliable, " + std::to_string(a.solved) + "/" + std::to_string(a.runs) +
                                          " → " + std::to_string(b.solved) + "/" + std::to_string(b.runs) +
                                          " solved (p = " + fmtP(fisher) + ")"
                                    : "") +
                     "</li>";
        }
    body += "</table>";
    body = (worse.empty() ? "<p>Nothing got significantly slower or less reliable than " +
                                report_detail::esc(sets[0].label) + " (α = 0.05).</p>"
                          : "<p>Significantly slower or less reliable than " + report_detail::esc(sets[0].label) +
                                " (α = 0.05):</p><ul>" + worse + "</ul>") +
           body;
    html.section("Comparison against " + sets[0].label, "comparison", body);
  }

  // The "wrong hypothesis": the fewest problems whose removal flips A and B.
  if (!options.flips.empty()) {
    std::string body;
    for (const auto& [pa, pb] : options.flips)
      for (std::size_t s = 0; s < sets.size(); ++s) {
        const auto ia = std::find(sets[s].planners.begin(), sets[s].planners.end(), pa);
        const auto ib = std::find(sets[s].planners.begin(), sets[s].planners.end(), pb);
        if (ia == sets[s].planners.end() || ib == sets[s].planners.end()) continue;
        const int a = static_cast<int>(ia - sets[s].planners.begin()), b = static_cast<int>(ib - sets[s].planners.begin());
        std::vector<std::string> names;  // in the order first run
        TimesByProblem ta, tb;
        for (const ReportRun& r : sets[s].runs) {
          if (r.planner != a && r.planner != b) continue;
          const std::string& n = sets[s].experiments[static_cast<std::size_t>(r.experiment)].name;
          if (!ta.count(n) && !tb.count(n)) names.push_back(n);
          (r.planner == a ? ta : tb)[n].push_back(r.time);
        }
        const auto [va, vb] = alignByProblem(names, ta, tb);
        const FlipResult f = flipRemoval(va, vb);
        const std::string first = f.a_ahead ? pa : pb, second = f.a_ahead ? pb : pa;
        std::string line = (several ? sets[s].label + ": " : "") + "over all " + std::to_string(names.size()) +
                           " problems " + first + " ranks ahead of " + second + " by median time (" +
                           fmtTime(f.a_ahead ? f.median_a : f.median_b) + " against " +
                           fmtTime(f.a_ahead ? f.median_b : f.median_a) + "). ";
        if (f.found) {
          std::string list;
          for (int k : f.removed) list += (list.empty() ? "" : ", ") + names[static_cast<std::size_t>(k)];
          line += "Leaving out " + std::to_string(f.removed.size()) + " problem" + (f.removed.size() == 1 ? "" : "s") +
                  (f.exact ? " (the fewest that do it)" : " (a greedy set; fewer may do it)") + " reverses it: " +
                  second + " " + fmtTime(f.a_ahead ? f.median_b_after : f.median_a_after) + " against " + first + " " +
                  fmtTime(f.a_ahead ? f.median_a_after : f.median_b_after) + " on the other " +
                  std::to_string(names.size() - f.removed.size()) + ". Left out: " + list + ".";
        } else {
          line += "No set of problems left out reverses it.";
        }
        flip_lines.push_back(line);
        body += "<p>" + report_detail::esc(line) + "</p>";
      }
    html.section("Adversarial problem choice (--flip)", "flip", body);
  }

  // The summary table as CSV (full precision), for papers and scripts.
  std::string csv =
      "dataset,planner,set,runs,solved,success,success_lo,success_hi,median_time,median_time_lo,median_time_hi,"
      "mean_time,mean_time_lo,mean_time_hi,p95_time,p95_time_lo,p95_time_hi,median_solution_length,"
      "median_simplified_length,median_collision_checks\r\n";
  auto field = [](const std::string& v) {
    if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
    std::string q = "\"";
    for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  auto exact = [](double v) { return std::isnan(v) ? std::string() : fmt(v, "%.17g"); };
  for (std::size_t d = 0; d < datasets.size(); ++d)
    for (std::size_t i = 0; i < series.size(); ++i) {
      const Group& g = groups[d][i];
      if (!g.runs) continue;
      const ResultsSet& set = sets[static_cast<std::size_t>(series[i].set)];
      csv += field(datasets[d]) + "," + field(set.planners[static_cast<std::size_t>(series[i].planner)]) + "," +
             field(set.label) + "," + std::to_string(g.runs) + "," + std::to_string(g.solved);
      for (const Estimate* e : {&g.success, &g.median, &g.mean, &g.p95})
        csv += "," + exact(e->value) + "," + exact(e->lo) + "," + exact(e->hi);
      csv += "," + exact(median(g.lengths)) + "," + exact(median(g.simplified)) + "," + exact(median(g.checks)) + "\r\n";
    }

  // Draw, then write the page.
  fs::create_directories(options.out);
  writeFileAtomic(options.out / "summary.csv", csv);
  for (const auto& [name, text] : profile_csvs) writeFileAtomic(options.out / name, text);
  report_detail::drawPlots(plots, options.out / "plots", options.gnuplot, options.jobs);
  std::string page = html.finish(plots, options.out / "plots");
  writeFileAtomic(options.out / "index.html", page);
  ReportOutput out;
  out.index = options.out / "index.html";
  out.plots = plots.size();
  out.runs = total_runs;
  out.flips = flip_lines;
  for (const Plot& p : plots) out.plot_files.push_back({p.title, options.out / "plots" / (p.name + ".png")});
  return out;
}

}  // namespace mbm
