// What the top level has said about a lower level, from the points
// evaluated on both (within the campaign's distinct tolerance:
// level_trust.hpp's pairs).
//
// SignEvidence: the decisive pairs (either side fails), agreeing of total
// (level_share.hpp's cap).
//
// FailureEvidence: the level's failures the top level has answered,
// confirmed (the top level failed there too) or refuted (it did not). With
// a uniform prior on the level's precision p (the chance that one of its
// failures is the top level's), p | data ~ Beta(1 + confirmed, 1 +
// refuted), and the chance that the level's failures are more often wrong
// than right is
//
//   P(p < 1/2) = I_{1/2}(1 + c, 1 + r) = P(Binomial(c + r + 1, 1/2) >= c + 1)
//
// (the Beta-binomial identity): 1/2 with no evidence, 3/4 after one
// refutation, 7/8 after two, 11/16 after one confirmation and two
// refutations.
//
// The evidence gate's weight of one of the level's failures (config
// evidence_trust): twice the posterior mean precision, at most 1,
//
//   w = min(1, 2 (1 + c) / (2 + c + r)),
//
// 1 while the level is confirmed at least as often as refuted, 2/3 after
// one refutation, 1/2 after two, towards 0 for a level the top level
// refutes every time: a failure of a level that is wrong more often than
// right is weaker evidence that the top level fails near it.
#pragma once

#include <algorithm>
#include <cmath>

namespace mfal::plugins::failure_search {

struct SignEvidence {
  int agree = 0, total = 0;
};

struct FailureEvidence {
  int confirmed = 0, refuted = 0;
};

// P(p < 1/2) of the rule above, exactly (binomial terms in the log domain).
inline double chance_misleading(const FailureEvidence &e) {
  const int n = e.confirmed + e.refuted + 1;
  double tail = 0.0;
  for (int k = e.confirmed + 1; k <= n; ++k)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) - n * std::log(2.0));
  return std::min(1.0, tail);
}

inline double failure_evidence_weight(const FailureEvidence &e) {
  return std::min(1.0, 2.0 * (1.0 + e.confirmed) / (2.0 + e.confirmed + e.refuted));
}

}  // namespace mfal::plugins::failure_search
