// Journal lines of a run, for comparing runs: every complete line, and the
// evaluation lines by index without their timing fields.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <vector>

namespace mfal::campaign::test {

std::vector<nlohmann::json> lines_of(const std::filesystem::path &journal);

// Every index at most once (a gtest failure otherwise); "status": "ok" is
// dropped, as journals written before statuses had none.
std::map<size_t, nlohmann::json> evaluations_of(const std::filesystem::path &journal);

}  // namespace mfal::campaign::test
