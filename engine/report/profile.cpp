// Dataset profiles on a page (mbm profile, mbm report --profile): the per-problem measures, their
// distributions, difficulty from results, and two datasets compared measure by measure.
#include "format.h"

#include <mbm/error.h>
#include <mbm/paths.h>
#include <mbm/report.h>
#include <mbm/statistics.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace mbm {

namespace fs = std::filesystem;
using report_detail::fmt;
using report_detail::fmtP;
using report_detail::fmtTime;
using report_detail::Plot;
using report_detail::slug;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Spearman's rank correlation of (x, y) pairs (mid-ranks for ties); NaN under 3 pairs.
double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 3) return kNaN;
  auto ranks = [n](const std::vector<double>& v) {
    std::vector<std::size_t> idx(n);
    for (std::size_t i = 0; i < n; ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n;) {
      std::size_t j = i;
      while (j + 1 < n && v[idx[j + 1]] == v[idx[i]]) ++j;
      for (std::size_t k = i; k <= j; ++k) r[idx[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
      i = j + 1;
    }
    return r;
  };
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const double mx = mean(rx), my = mean(ry);
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : kNaN;
}

/// Per-problem values of one measure (problems with a goal state; NaN left out).
template <class F>
std::vector<double> values(const DatasetProfile& p, F&& f) {
  std::vector<double> out;
  for (const ProblemProfile& q : p.problems) {
    if (!q.has_goal) continue;
    const double v = f(q);
    if (!std::isnan(v)) out.push_back(v);
  }
  return out;
}

std::vector<double> problemMedians(const DatasetProfile& p) {
  std::vector<double> out;
  for (const ProblemProfile& q : p.problems)
    if (q.runs && !std::isnan(q.median_time)) out.push_back(q.median_time);
  return out;
}

}  // namespace

std::size_t addDifficulty(DatasetProfile& profile, const ResultsSet& results) {
  std::map<std::string, int> experiment;
  for (std::size_t i = 0; i < results.experiments.size(); ++i)
    experiment.emplace(results.experiments[i].name, static_cast<int>(i));
  std::vector<std::vector<double>> times(results.experiments.size());
  std::vector<std::size_t> solved(results.experiments.size(), 0);
  for (const ReportRun& r : results.runs) {
    times[static_cast<std::size_t>(r.experiment)].push_back(r.time);
    solved[static_cast<std::size_t>(r.experiment)] += r.solved;
  }
  std::size_t matched = 0;
  profile.run_times.clear();
  profile.runs = profile.unsolved = 0;
  for (ProblemProfile& p : profile.problems) {
    const auto it = experiment.find(p.name);
    if (it == experiment.end()) continue;
    const std::size_t e = static_cast<std::size_t>(it->second);
    p.runs = times[e].size();
    p.solved = solved[e];
    p.median_time = median(times[e]);
    profile.run_times.insert(profile.run_times.end(), times[e].begin(), times[e].end());
    profile.runs += p.runs;
    profile.unsolved += p.runs - p.solved;
    matched += p.runs > 0;
  }
  if (matched) profile.difficulty_source = results.file.string();
  return matched;
}

std::vector<ProfileMeasure> profileMeasures(const DatasetProfile& profile, const DatasetProfile* reference) {
  std::vector<ProfileMeasure> out;
  auto distribution = [&](const char* name, const char* unit, const std::vector<double>& a,
                          const std::vector<double>& b) {
    ProfileMeasure m{name, unit, median(a), reference ? median(b) : kNaN, kNaN, kNaN, a.size(), b.size()};
    if (reference && !a.empty() && !b.empty()) {
      const KsTest t = ksTwoSample(a, b);
      m.d = t.d;
      m.p = t.p;
    }
    out.push_back(m);
  };
  auto share = [&](const char* name, std::size_t k, std::size_t n, std::size_t rk, std::size_t rn) {
    const double a = n ? 100.0 * static_cast<double>(k) / static_cast<double>(n) : kNaN;
    const double b = reference && rn ? 100.0 * static_cast<double>(rk) / static_cast<double>(rn) : kNaN;
    ProfileMeasure m{name, "%", a, b, kNaN, kNaN, n, reference ? rn : 0};
    if (reference && n && rn) {
      m.d = a - b;
      m.p = fisherExact(k, n, rk, rn);
    }
    out.push_back(m);
  };
  const DatasetProfile empty;
  const DatasetProfile& ref = reference ? *reference : empty;
  auto dist = [](const ProblemProfile& q) { return q.joint_distance; };
  auto sc = [](const ProblemProfile& q) { return 1e3 * q.start_clearance; };
  auto gc = [](const ProblemProfile& q) { return 1e3 * q.goal_clearance; };
  distribution("start-goal distance", "rad", values(profile, dist), values(ref, dist));
  distribution("start clearance", "mm", values(profile, sc), values(ref, sc));
  distribution("goal clearance", "mm", values(profile, gc), values(ref, gc));
  auto straight = [](const DatasetProfile& p) {
    std::size_t k = 0, n = 0;
    for (const ProblemProfile& q : p.problems)
      if (q.has_goal) ++n, k += q.straight_valid;
    return std::pair<std::size_t, std::size_t>{k, n};
  };
  const auto [sk, sn] = straight(profile);
  const auto [rk, rn] = straight(ref);
  share("straight motion valid", sk, sn, rk, rn);
  if (profile.runs) {
    distribution("median time per problem", "s", problemMedians(profile), problemMedians(ref));
    distribution("time per run", "s", profile.run_times, ref.run_times);
    share("unsolved runs", profile.unsolved, profile.runs, ref.unsolved, ref.runs);
  }
  // The goals' joint values, joint by joint (the reference's joint of the same name): two
  // datasets whose goals lie on different branches of the arm's IK solutions differ here even
  // when their start-goal distances agree.
  auto goalValues = [](const DatasetProfile& p, std::size_t j) {
    std::vector<double> v;
    for (const ProblemProfile& q : p.problems)
      if (q.has_goal && j < q.goal_joints.size()) v.push_back(q.goal_joints[j]);
    return v;
  };
  for (std::size_t k = 0; k < profile.joint_names.size(); ++k) {
    const auto it = std::find(ref.joint_names.begin(), ref.joint_names.end(), profile.joint_names[k]);
    const std::vector<double> b =
        it == ref.joint_names.end() ? std::vector<double>{}
                                    : goalValues(ref, static_cast<std::size_t>(it - ref.joint_names.begin()));
    const std::string name = "goal " + profile.joint_names[k];
    distribution(name.c_str(), k < profile.joint_units.size() ? profile.joint_units[k].c_str() : "rad",
                 goalValues(profile, k), b);
  }
  return out;
}

std::string profileJson(const std::vector<DatasetProfile>& profiles, const DatasetProfile* reference) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  auto one = [&](const DatasetProfile& p, const DatasetProfile* ref) {
    nlohmann::json j;
    j["dataset"] = p.dataset;
    j["problems"] = p.problems.size();
    nlohmann::json measures = nlohmann::json::array();
    for (const ProfileMeasure& m : profileMeasures(p, ref)) {
      nlohmann::json e{{"name", m.name}, {"unit", m.unit}, {"median", num(m.median)}, {"n", m.n}};
      if (ref) {
        e["reference_median"] = num(m.ref_median);
        e["reference_n"] = m.ref_n;
        e["d"] = num(m.d);
        e["p"] = num(m.p);
        e["test"] = m.unit == "%" ? "Fisher exact" : "Kolmogorov-Smirnov";
      }
      measures.push_back(e);
    }
    j["measures"] = measures;
    if (p.runs) {
      j["difficulty"] = {{"source", p.difficulty_source}, {"runs", p.runs}, {"unsolved", p.unsolved},
                         {"time_p25", num(quantile(p.run_times, 0.25))}, {"time_median", num(median(p.run_times))},
                         {"time_mean", num(mean(p.run_times))}, {"time_p75", num(quantile(p.run_times, 0.75))},
                         {"time_p95", num(quantile(p.run_times, 0.95))}};
    }
    nlohmann::json rows = nlohmann::json::array();
    for (const ProblemProfile& q : p.problems) {
      nlohmann::json r{{"problem", q.name},
                       {"has_goal", q.has_goal},
                       {"start_clearance", num(q.start_clearance)},
                       {"goal_clearance", q.has_goal ? num(q.goal_clearance) : nlohmann::json(nullptr)},
                       {"joint_distance", q.has_goal ? num(q.joint_distance) : nlohmann::json(nullptr)},
                       {"straight_valid", q.straight_valid}};
      if (q.runs) {
        r["runs"] = q.runs;
        r["solved"] = q.solved;
        r["median_time"] = num(q.median_time);
      }
      rows.push_back(r);
    }
    j["per_problem"] = rows;
    return j;
  };
  nlohmann::json root;
  root["datasets"] = nlohmann::json::array();
  for (const DatasetProfile& p : profiles) root["datasets"].push_back(one(p, reference));
  if (reference) root["reference"] = one(*reference, nullptr);
  return root.dump(2) + "\n";
}

namespace report_detail {

std::string profileSection(const DatasetProfile& profile, const DatasetProfile* reference, const std::string& stem,
                           std::vector<Plot>& plots, const Html& html) {
  std::size_t straight = 0, with_goal = 0, with_runs = 0;
  std::vector<double> clear_min, times, dists;
  std::string blocks[2], blocks_t[2], blocks_d[2];
  for (const ProblemProfile& p : profile.problems) {
    if (!p.has_goal) continue;
    ++with_goal;
    straight += p.straight_valid;
    const int k = p.straight_valid ? 1 : 0;
    blocks[k] += fmt(1e3 * p.start_clearance, "%.9g") + "\t" + fmt(1e3 * p.goal_clearance, "%.9g") + "\n";
    if (p.runs && std::isfinite(p.median_time) && p.median_time > 0) {
      ++with_runs;
      const double c = 1e3 * std::min(p.start_clearance, p.goal_clearance);
      blocks_t[k] += fmt(c, "%.9g") + "\t" + fmt(p.median_time, "%.9g") + "\n";
      blocks_d[k] += fmt(p.joint_distance, "%.9g") + "\t" + fmt(p.median_time, "%.9g") + "\n";
      clear_min.push_back(c);
      times.push_back(p.median_time);
      dists.push_back(p.joint_distance);
    }
  }
  const char* const labels[2] = {"straight motion collides", "straight motion valid"};
  auto pick = [&](const std::string* b, std::string& data, std::vector<std::string>& names) {
    for (int k = 0; k < 2; ++k)
      if (!b[k].empty()) {
        data += b[k] + "\n\n";
        names.push_back(labels[k]);
      }
  };
  std::string body = "<p>" + std::to_string(profile.problems.size()) + " problems";
  if (with_goal < profile.problems.size())
    body += " (" + std::to_string(profile.problems.size() - with_goal) + " without a goal state: IK found none)";
  body += "; the straight start–goal motion is valid in " + std::to_string(straight) + " of " +
          std::to_string(with_goal) + ".";
  if (profile.runs)
    body += " Difficulty from " + esc(profile.difficulty_source) + ": " + std::to_string(profile.runs) + " runs, " +
            std::to_string(profile.unsolved) + " unsolved.";
  if (with_runs >= 3)
    body += " Over the " + std::to_string(with_runs) + " problems with runs, Spearman's ρ between the smaller clearance "
            "and the median time is " + fmt(spearman(clear_min, times), "%.2f") +
            ", between the start–goal distance and the median time " + fmt(spearman(dists, times), "%.2f") + ".";
  body += "</p>";
  // The measures, against the reference when there is one.
  body += "<table class=\"stats\"><tr><th>measure</th><th>n</th><th>median</th>";
  if (reference)
    body += "<th>" + esc(reference->dataset) + " n</th><th>" + esc(reference->dataset) +
            " median</th><th>difference (KS D / Δ share)</th><th>p</th>";
  body += "</tr>";
  for (const ProfileMeasure& m : profileMeasures(profile, reference)) {
    auto value = [&](double v) { return m.unit == "s" ? fmtTime(v) : fmt(v, "%.3g") + " " + m.unit; };
    const bool differs = reference && std::isfinite(m.p) && m.p < 0.05;
    body += std::string("<tr") + (differs ? " class=\"worse\"" : "") + "><td>" + esc(m.name) + "</td><td>" +
            std::to_string(m.n) + "</td><td>" + value(m.median) + "</td>";
    if (reference)
      body += "<td>" + std::to_string(m.ref_n) + "</td><td>" + value(m.ref_median) + "</td><td>" +
              fmt(m.d, m.unit == "%" ? "%+.1f pts" : "%.3f") + "</td><td>" + fmtP(m.p) + "</td>";
    body += "</tr>";
  }
  body += "</table>";
  if (reference)
    body += "<p>Rows in red differ from " + esc(reference->dataset) +
            " at α = 0.05 (two-sample Kolmogorov–Smirnov test of the distributions; Fisher's exact test of the "
            "shares).</p>";
  std::vector<Plot> out;
  {
    std::string data;
    std::vector<std::string> names;
    pick(blocks, data, names);
    if (!names.empty())
      out.push_back(scatter(stem + "-clearance", profile.dataset + ": start and goal clearance", "start clearance (mm)",
                            "goal clearance (mm)", data, names, false));
  }
  {
    std::string data;
    std::vector<std::string> names;
    pick(blocks_t, data, names);
    if (!names.empty())
      out.push_back(scatter(stem + "-time-clearance", profile.dataset + ": difficulty against clearance",
                            "smaller of start and goal clearance (mm)", "median time (s)", data, names, true));
  }
  {
    std::string data;
    std::vector<std::string> names;
    pick(blocks_d, data, names);
    if (!names.empty())
      out.push_back(scatter(stem + "-time-distance", profile.dataset + ": difficulty against distance",
                            "start-goal distance in joint space", "median time (s)", data, names, true));
  }
  for (const Plot& p : out) body += html.plot(p);
  plots.insert(plots.end(), out.begin(), out.end());
  body += "<div class=\"scroll tall\"><table class=\"stats\"><tr><th>problem</th><th>start clearance</th><th>goal "
          "clearance</th><th>start–goal distance</th><th>straight motion</th><th>runs</th><th>solved</th><th>median "
          "time</th></tr>";
  for (const ProblemProfile& p : profile.problems)
    body += "<tr><td>" + esc(p.name) + "</td><td>" + fmt(1e3 * p.start_clearance, "%.1f") + " mm</td><td>" +
            (p.has_goal ? fmt(1e3 * p.goal_clearance, "%.1f") + " mm" : "no goal") + "</td><td>" +
            fmt(p.joint_distance, "%.3f") + "</td><td>" + (p.has_goal ? (p.straight_valid ? "valid" : "collides") : "–") +
            "</td><td>" + std::to_string(p.runs) + "</td><td>" + std::to_string(p.solved) + "</td><td>" +
            (p.runs ? fmtTime(p.median_time) : "–") + "</td></tr>";
  body += "</table></div>";
  return body;
}

std::string profileCsv(const DatasetProfile& profile) {
  std::string csv =
      "problem,has_goal,start_clearance,goal_clearance,joint_distance,straight_valid,runs,solved,median_time\r\n";
  auto exact = [](double v) { return std::isnan(v) ? std::string() : fmt(v, "%.17g"); };
  for (const ProblemProfile& p : profile.problems)
    csv += p.name + "," + (p.has_goal ? "1" : "0") + "," + exact(p.start_clearance) + "," + exact(p.goal_clearance) +
           "," + exact(p.joint_distance) + "," + (p.straight_valid ? "1" : "0") + "," + std::to_string(p.runs) + "," +
           std::to_string(p.solved) + "," + (p.runs ? exact(p.median_time) : "") + "\r\n";
  return csv;
}

}  // namespace report_detail

ReportOutput writeProfileReport(const std::vector<DatasetProfile>& profiles, const DatasetProfile* reference,
                                const ReportOptions& options) {
  MBM_ASSERT(!profiles.empty());
  std::vector<Plot> plots;
  report_detail::Html html;
  std::string title = "mbm profile:";
  for (const DatasetProfile& p : profiles) title += " " + p.dataset;
  html.begin(title);
  // Names numbered: two folders of one dataset name (mbm's and the original's) stay apart.
  std::vector<std::pair<const DatasetProfile*, std::string>> all;  // profile, file stem
  for (std::size_t i = 0; i < profiles.size(); ++i)
    all.emplace_back(&profiles[i], "profile-" + std::to_string(i + 1) + "-" + slug(profiles[i].dataset));
  if (reference) all.emplace_back(reference, "reference-" + slug(reference->dataset));
  for (std::size_t i = 0; i < all.size(); ++i) {
    const bool is_ref = reference && i + 1 == all.size();
    html.section(is_ref ? "Reference: " + reference->dataset : all[i].first->dataset, all[i].second,
                 report_detail::profileSection(*all[i].first, is_ref ? nullptr : reference, all[i].second, plots, html));
  }
  fs::create_directories(options.out);
  for (const auto& [p, stem] : all) writeFileAtomic(options.out / (stem + ".csv"), report_detail::profileCsv(*p));
  writeFileAtomic(options.out / "profile.json", profileJson(profiles, reference));
  report_detail::drawPlots(plots, options.out / "plots", options.gnuplot, options.jobs);
  writeFileAtomic(options.out / "index.html", html.finish(plots, options.out / "plots"));
  ReportOutput out;
  out.index = options.out / "index.html";
  out.plots = plots.size();
  for (const auto& [p, stem] : all) out.runs += p->runs;
  for (const Plot& p : plots) out.plot_files.push_back({p.title, options.out / "plots" / (p.name + ".png")});
  return out;
}

}  // namespace mbm
