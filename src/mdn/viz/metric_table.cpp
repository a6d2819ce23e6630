#include "mdn/viz/metric_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mdn/viz/report.hpp"

namespace mdn {

namespace {

// In units of the column's last shown decimal, so that rows that print the same tie.
double badness(const MetricColumn& c, size_t r) {
  const double v = c.values.at(r);
  if (!std::isfinite(v)) return INFINITY;
  return std::round((c.target ? std::abs(v - *c.target) : v) * std::pow(10.0, c.decimals));
}

std::string cell(const MetricColumn& c, size_t r) {
  const double v = c.values.at(r);
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, c.decimals) : "-";
}

bool is_best(const std::vector<size_t>& best, size_t r) { return std::find(best.begin(), best.end(), r) != best.end(); }

}  // namespace

std::vector<std::vector<size_t>> best_rows(const MetricTable& t) {
  std::vector<std::vector<size_t>> out;
  for (const auto& c : t.columns) {
    double lo = INFINITY;
    for (size_t r = t.first_ranked; r < t.rows.size(); ++r) lo = std::min(lo, badness(c, r));
    std::vector<size_t> best;
    if (std::isfinite(lo))
      for (size_t r = t.first_ranked; r < t.rows.size(); ++r)
        if (badness(c, r) == lo) best.push_back(r);
    out.push_back(best);
  }
  return out;
}

std::string table_html(const MetricTable& t) {
  const auto best = best_rows(t);
  std::string h = "<table class=\"metrics\"><tr><th>clip</th>";
  for (const auto& c : t.columns) h += "<th>" + html_escape(c.heading) + "</th>";
  h += "</tr>";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    h += "<tr><td>" + html_escape(t.rows[r]) + "</td>";
    for (size_t k = 0; k < t.columns.size(); ++k)
      h += is_best(best[k], r) ? "<td class=\"best\"><b>" + cell(t.columns[k], r) + "</b></td>" : "<td>" + cell(t.columns[k], r) + "</td>";
    h += "</tr>";
  }
  return h + "</table>";
}

std::string table_markdown(const MetricTable& t) {
  const auto best = best_rows(t);
  std::string s = "| clip |", rule = "|---|";
  for (const auto& c : t.columns) s += " " + c.heading + " |", rule += "---|";
  s += "\n" + rule + "\n";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    s += "| " + t.rows[r] + " |";
    for (size_t k = 0; k < t.columns.size(); ++k) s += is_best(best[k], r) ? " **" + cell(t.columns[k], r) + "** |" : " " + cell(t.columns[k], r) + " |";
    s += "\n";
  }
  return s;
}

Recommendation recommend(const MetricTable& t, size_t primary, size_t secondary) {
  const MetricColumn &p = t.columns.at(primary), &s = t.columns.at(secondary);
  Recommendation rec;
  bool found = false;
  size_t smooth = 0;
  for (size_t r = t.first_ranked; r < t.rows.size(); ++r) {
    if (!std::isfinite(p.values[r])) continue;
    if (!found || p.values[r] < p.values[rec.row] || (p.values[r] == p.values[rec.row] && s.values[r] < s.values[rec.row])) rec.row = r;
    if (!found || s.values[r] < s.values[smooth]) smooth = r;
    found = true;
  }
  if (!found) throw std::invalid_argument("no method to recommend");
  rec.why = fmt::format("{}: the lowest {} of the {} methods ({} against {} for {}), {} {} ({} for {}).", t.rows[rec.row], p.heading,
                        t.rows.size() - t.first_ranked, cell(p, rec.row), cell(p, 0), t.rows[0], s.heading, cell(s, rec.row), cell(s, 0), t.rows[0]);
  if (smooth != rec.row && s.values[smooth] < s.values[rec.row])
    rec.why += fmt::format(" {} is smoother ({} {}) at {} {}.", t.rows[smooth], s.heading, cell(s, smooth), p.heading, cell(p, smooth));
  return rec;
}

}  // namespace mdn
