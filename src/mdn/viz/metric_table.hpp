// The metric tables of the report pages, in HTML and markdown, with the best value of each
// column marked and the method the report recommends.
//
// Contract. Rows before `first_ranked` (the noisy input) are shown but do not compete. A column's
// best row is the one with the lowest value, or, where the column has a `target` (grad and lap:
// the clean clip's own value), the one nearest it; rows equal as printed all count as best; NaN shows as "-" and
// never wins. `recommend` picks the competing row lowest in `primary` (ties: lowest in
// `secondary`) and says why in one sentence that quotes both columns against row 0, and names the
// row lowest in `secondary` where that is another.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace mdn {

struct MetricColumn {
  std::string heading;
  std::vector<double> values;  // one per row
  int decimals = 1;
  std::optional<double> target = std::nullopt;
};

struct MetricTable {
  std::vector<std::string> rows;
  std::vector<MetricColumn> columns;
  size_t first_ranked = 1;
};

/// Per column, the best rows.
std::vector<std::vector<size_t>> best_rows(const MetricTable& t);
std::string table_html(const MetricTable& t);
std::string table_markdown(const MetricTable& t);

struct Recommendation {
  size_t row = 0;
  std::string why;  // plain text
};
/// std::invalid_argument when no row competes.
Recommendation recommend(const MetricTable& t, size_t primary, size_t secondary);

}  // namespace mdn
