// A deterministic pseudo-random value in [0, 1) hashed from (the bits of x,
// the level, the prepare seed); the same seed gives the same values. Top
// level only. Its argmax over a seeded space-filling set is a uniformly
// random candidate, but next_point also polishes the best candidates with
// local searches on this noise, so a proposal is a seeded point near them,
// not a uniform draw over the box: it is a plumbing and determinism check,
// not the random-search baseline (the campaign's `random` method is).
#include <mfal/plugin.hpp>

#include <cstdint>
#include <cstring>

namespace mfal::plugins::random {

// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mix.
inline uint64_t mix(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

class RandomAcquisition : public mfal::sdk::Acquisition {
 public:
  explicit RandomAcquisition(const mfal::sdk::CreateContext &) {}
  uint32_t flags() const override { return MFAL_ACQ_TOP_LEVEL_ONLY; }
  void prepare(const mfal::sdk::ModelView &model, uint64_t seed) override {
    dim_ = model.dim();
    seed_ = seed;
  }
  double evaluate(const double *x, uint32_t level, double *) override {
    uint64_t h = mix(seed_ ^ (0x9e3779b97f4a7c15ull * (level + 1)));
    for (size_t j = 0; j < dim_; ++j) {
      uint64_t bits;
      std::memcpy(&bits, &x[j], sizeof bits);
      h = mix(h ^ bits);
    }
    return static_cast<double>(h >> 11) * 0x1.0p-53;
  }

 private:
  size_t dim_ = 0;
  uint64_t seed_ = 0;
};

}  // namespace mfal::plugins::random

MFAL_PLUGIN(mfal::plugins::random::RandomAcquisition, "random", "1.0.0",
            "Baseline: a deterministic pseudo-random value from (x, seed) on the top level")
