#include "apps/snell/report/report_pareto.hpp"

namespace snell::app::report {

void mark_pareto(std::vector<Row>& rows) {
  for (Row& r : rows) {
    r.pareto = true;
    for (const Row& o : rows) {
      const bool no_worse = o.ms <= r.ms && o.error <= r.error;
      const bool better = o.ms < r.ms || o.error < r.error;
      if (&o != &r && no_worse && better) r.pareto = false;
    }
  }
}

} // namespace snell::app::report
