#pragma once
// The Pareto front of a family: the rows no other row beats on both cost and
// error (cheaper or as cheap, and nearer or as near, one of them strictly).
#include "apps/snell/report/report.hpp"

namespace snell::app::report {

// Sets Row::pareto on each row of `rows` (one family).
void mark_pareto(std::vector<Row>& rows);

} // namespace snell::app::report
