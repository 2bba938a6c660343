// fvss-fly CONFIG --headless --route ROUTE: a measurement flight from a cold start. The aircraft
// is held at the route's start until its view is complete (the spin-up, timed on the pager's
// clock), the statistics restart, the route is flown, and at its end the aircraft is held again
// until every tile the last view needs has loaded (or kEndSettleLimit_s passed): a tile that
// never loads shows there, and in the summary.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <optional>

#include "formats/result.h"
#include "runtime/measure/headless_flight.h"

namespace fvss::measure {

inline constexpr double kSpinUpLimit_s = 300;
inline constexpr double kEndSettleLimit_s = 120;

struct HeadlessResult {
  std::unique_ptr<HeadlessFlight> flight;
  double spin_up_s = 0;        // pager clock, start to the first complete view
  bool spin_up_complete = false;
  double end_settle_s = 0;     // pager clock, held at the end until complete
  bool end_complete = false;
  double route_s = 0;          // simulated seconds flown
  double wall_s = 0;           // the whole run
  std::string problem;         // a crash ended the route early
};

Result<HeadlessResult> run_headless(const HeadlessRoute& route, const HeadlessOptions& options);

// The summary (headless_report.h writes it): "paging" holds what the pager decided and achieved
// (identical run to run in deterministic mode), "machine" what this machine measured.
nlohmann::ordered_json headless_summary(const HeadlessResult& result);

}  // namespace fvss::measure
