#pragma once
// Shared between fit_plan.cpp and fit.cpp: the basic-data items a fit can change.
#include <string>
#include <vector>

#include "ftire/fit.h"

namespace ftire::fit_detail {

/// One changeable item of the basic data: a scalar or a table (changed by a common factor).
struct BasicDataItem {
  std::string key;
  double* scalar = nullptr;
  std::vector<double>* table = nullptr;
  Dimension dimension = Dimension::kDimensionless;
};

/// Every item of `d` a plan may name, with pointers into `d`.
std::vector<BasicDataItem> basic_data_items(TireData& d);
const BasicDataItem* find_item(const std::vector<BasicDataItem>& items, const std::string& key);
/// Up to three keys nearest to `key` (edit distance), comma separated.
std::string nearest_keys(const std::vector<BasicDataItem>& items, const std::string& key);
/// Sets p's item of `d` to `value` (a table: base_table times the factor `value`).
void set_parameter(TireData& d, const FitParameter& p, double value, const std::vector<double>* base_table);

}  // namespace ftire::fit_detail
