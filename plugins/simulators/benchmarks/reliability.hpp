// Reliability-analysis test functions with several distinct failure
// regions (g(x) <= 0 fails) and a cheaper, biased lower level, for judging
// how many of the regions a falsification method finds. Each knows which
// region a point belongs to (Problem::region), so "regions found" is exact.
#pragma once

#include "functions.hpp"

namespace mfal::plugins::benchmarks {

// Four-branch series system (Katsuki & Frangopol 1994; Waarts 2000;
// Echard et al. 2011) with p = 7, on mu +- 5 sigma = [-5, 5]^2:
//   g = min(3 + (x1-x2)^2/10 - (x1+x2)/sqrt2, 3 + (x1-x2)^2/10 + (x1+x2)/sqrt2,
//           (x1-x2) + 7/sqrt2, (x2-x1) + 7/sqrt2).
// Low level: mfpml's mfFourBranches.lf (J. Yi, github.com/JiaxiangYi96/mfpml)
// with factor A = 0.8. Region = the branch attaining the minimum (0..3);
// the four failure regions are disjoint in the box (one per branch).
Problem four_branch_problem();

// Multimodal function of Bichon et al. (2008) as used by mfEGRA (Chaudhuri,
// Marques & Willcox 2021), on mu +- 5 sigma = [-3.5, 6.5] x [-2.5, 7.5]:
//   g = 2 + sin(5 x1 / 2) - (x1^2 + 4)(x2 - 1) / 20.
// Low level: mfpml's mfMultiModal.lf with factor A = 0.2 (its A = 0 is
// mfEGRA's low fidelity, g - sin(5/22 (x1 + x2/2) + 5/4)). The failure set
// has three components in the box, separated by the lines x1 = -3 pi / 5 and
// x1 = pi / 5, where sin(5 x1 / 2) = 1 lifts the limit state above the top
// of the box (x2 = 7.5); region = 0, 1, 2 from left to right.
Problem multimodal_problem();

}  // namespace mfal::plugins::benchmarks
