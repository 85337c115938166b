#pragma once
// The order in which a sweep starts its cases. A case's result does not depend
// on when it runs, so the order serves only the run's wall time and its ETA.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace swerve {

// `cases` as (expected cost, case index) pairs, in the order to start them:
// a fixed pseudo-random order (by a hash of the case index), so that the
// cases finished at any moment are a fair sample of the run, from which the
// ETA learns its rates (eta.hpp); then the last fifth (rounded up) longest expected first,
// so that no core idles at the end while another runs a long case.
// Depends only on the pairs given, not on their order.
std::vector<std::pair<std::uint64_t, std::size_t>> run_order(std::vector<std::pair<std::uint64_t, std::size_t>> cases);

}  // namespace swerve
